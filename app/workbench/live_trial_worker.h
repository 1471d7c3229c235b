#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

#include <QElapsedTimer>
#include <QObject>
#include <QPointF>
#include <QString>

#include "devices/camera_source.h"

#include "app/workbench/experience_projector.h"
#include "app/workbench/live_batch.h"
#include "app/workbench/trial_request.h"

class QTimer;

namespace eiha::devices {
class PupilSource;
}

namespace eiha::app {

class DeviceSources;
class TrialRunner;
class TrialObserver;
class TrialRecording;

/// Runs one simulated trial on its own thread (the "trial" thread; the
/// object is moved there by LiveTrialController): steps the
/// TrialRunner from a timer at 1x, 2x, 5x, 10x real time or as fast as
/// possible, records it through the trial recorder, projects new experiences
/// onto the map and collects what the views need into a LiveBatch that the
/// GUI thread takes (takeBatch) at most ~30 times per second. Slots are
/// invoked queued from the GUI thread; takeBatch() and the counters are
/// thread safe and never block for long (one mutex swap).
///
/// Real devices of the request (DeviceSources, built and destroyed on the
/// trial thread) become the trial's extra sources; the trial then runs at 1x
/// (real time). Their images replace the simulated ones in the views and in
/// the recorded video (robot camera: the camera's images and face box; scene:
/// Pupil Capture's scene frames with the gaze point), and their state changes
/// go out as deviceStateChanged.
class LiveTrialWorker : public QObject {
  Q_OBJECT
 public:
  LiveTrialWorker();
  ~LiveTrialWorker() override;

  /// The views' data since the last call. Thread safe.
  LiveBatch takeBatch();
  /// Engine steps so far. Thread safe.
  int64_t steps() const { return steps_.load(); }

 public slots:
  /// Builds the trial from the request and starts stepping. Emits started() or startFailed().
  void start(const eiha::app::TrialRequest& request, double speed, int timeLimitMinutes);
  /// 1, 2, 5, 10 = times real time; 0 = as fast as possible.
  void setSpeed(double speed);
  void setPaused(bool paused);
  /// The researcher's stop: ends the trial now as "complete" (outcome as
  /// usual), writes everything and emits finished().
  void stop();
  /// Ends the trial now as "aborted" (window closed mid-trial, error), writes everything and emits finished().
  void abort();
  /// Stops every part of the real robot and holds them (no-op without one); the trial goes on.
  void emergencyStop();

 signals:
  void started(qint64 trialId);
  /// The trial ended (limit, both behaviours learned, or stop) and its record is complete.
  void finished(const QString& status, const QString& outcomeJson, qint64 trialId);
  void failed(const QString& message);
  /// The trial could not be started (devices, database); nothing runs.
  void startFailed(const QString& message);
  /// A real device changed state (name "camera", "eye-tracker", "drum"; state "connecting", "live"...).
  /// Emitted from the device threads; connect queued.
  void deviceStateChanged(const QString& device, const QString& state, const QString& reason);

 private:
  class Feed;
  void tick();
  void publish(bool force);
  void publishDeviceViews(LiveBatch& batch);
  void finishTrial();
  void endTrial(bool complete);
  void scheduleNext();
  void startDevices(const TrialRequest& request);
  void stopDevices();

  std::unique_ptr<TrialRunner> trial_;
  std::unique_ptr<Feed> feed_;
  std::unique_ptr<TrialObserver> recorder_;
  TrialRecording* recording_ = nullptr;  // recorder_ as its concrete type
  ExperienceProjector projector_;
  QTimer* timer_ = nullptr;
  QElapsedTimer runningClock_;  // wall time while not paused
  int64_t runningBefore_ms_ = 0;
  int64_t framesAtSpeedChange_ = 0;
  double speed_ = 1.0;
  bool paused_ = false;
  QElapsedTimer sincePublish_;
  QElapsedTimer sinceMap_;
  size_t turnsSeen_ = 0;
  int learnedSeen_ = 0;
  bool mapDirty_ = false;

  // Real devices (trial thread; null when all simulated).
  std::unique_ptr<DeviceSources> devices_;
  eiha::devices::CameraSource* camera_ = nullptr;  // owned by devices_
  eiha::devices::PupilSource* pupil_ = nullptr;    // owned by devices_
  bool gazeReplay_ = false;                        // eye tracker replayed from a gaze CSV
  bool realDrum_ = false;
  int64_t cameraShown_ = -1;              // index of the camera frame last put in a batch
  int64_t sceneShown_ = -1;               // sceneCount_ of the scene frame last put in a batch
  std::optional<QPointF> realGaze_norm_;  // latest Pupil gaze, normalised, bottom-left origin (trial thread)
  mutable std::mutex sceneMutex_;         // guards the two below (written on the eye-tracker thread)
  eiha::devices::CameraFrame sceneLatest_;
  int64_t sceneCount_ = 0;

  mutable std::mutex batchMutex_;
  LiveBatch pending_;   // guarded by batchMutex_
  LiveBatch building_;  // trial thread only
  std::atomic<int64_t> steps_{0};
};

}  // namespace eiha::app
