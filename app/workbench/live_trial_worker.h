#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include "app/workbench/experience_projector.h"
#include "app/workbench/live_batch.h"
#include "app/workbench/trial_setup_panel.h"

class QTimer;

namespace eiha::app {

class SimulatedTrial;
class TrialObserver;
class TrialRecording;

/// Runs one simulated trial on its own thread (the "trial" thread; the
/// object is moved there by LiveTrialController): steps the
/// SimulatedTrial from a timer at 1x, 2x, 5x, 10x real time or as fast as
/// possible, records it through the trial recorder, projects new experiences
/// onto the map and collects what the views need into a LiveBatch that the
/// GUI thread takes (takeBatch) at most ~30 times per second. Slots are
/// invoked queued from the GUI thread; takeBatch() and the counters are
/// thread safe and never block for long (one mutex swap).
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
  /// Builds the trial from the request and starts stepping. Emits started() or failed().
  void start(const eiha::app::TrialRequest& request, double speed, int timeLimitMinutes);
  /// 1, 2, 5, 10 = times real time; 0 = as fast as possible.
  void setSpeed(double speed);
  void setPaused(bool paused);
  /// Ends the trial now (status "aborted"), writes everything and emits finished().
  void stop();

 signals:
  void started(qint64 trialId);
  /// The trial ended (limit, both behaviours learned, or stop) and its record is complete.
  void finished(const QString& status, const QString& outcomeJson, qint64 trialId);
  void failed(const QString& message);

 private:
  class Feed;
  void tick();
  void publish(bool force);
  void finishTrial();
  void scheduleNext();

  std::unique_ptr<SimulatedTrial> trial_;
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

  mutable std::mutex batchMutex_;
  LiveBatch pending_;   // guarded by batchMutex_
  LiveBatch building_;  // trial thread only
  std::atomic<int64_t> steps_{0};
};

}  // namespace eiha::app

Q_DECLARE_METATYPE(eiha::app::TrialRequest)
