#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QTimer>

#include "devices/camera_source.h"
#include "devices/face_detector.h"
#include "devices/live_source.h"
#include "devices/pupil_messages.h"

namespace zmq {
class context_t;
class socket_t;
}  // namespace zmq

namespace eiha::devices {

/// How to reach Pupil Capture and how to read its data.
struct PupilConfig {
  std::string host = "127.0.0.1";
  int remotePort = 50020;              ///< Pupil Remote (REQ/REP)
  double confidenceThreshold = 0.6;    ///< gaze with confidence below this is ignored
  int requestTimeout_ms = 1000;        ///< Pupil Remote reply timeout
  int silenceBeforePing_ms = 2000;     ///< no traffic for this long -> ask Remote for 't'; no answer -> lost
  int gazeStaleAfter_ms = 500;         ///< attention is NaN when the last accepted gaze is older
  int faceDetectionInterval_ms = 100;  ///< at most one scene-frame face detection per interval
  int gazeEventInterval_ms = 100;      ///< at most one "gaze" event per interval (0 = every datum)
  size_t maxPayloadBytes = 1 << 20;    ///< msgpack frames larger than this are rejected (oversized)
  size_t maxImageBytes = 32u << 20;    ///< scene image frames larger than this are rejected (oversized)
  int pollInterval_ms = 5;             ///< how often the subscriber is drained
  bool startAnnotationPlugin = true;   ///< send notify.start_plugin Annotation_Capture on connect
  bool startFramePublisher = true;     ///< send notify.start_plugin Frame_Publisher on connect
  FaceDetectorConfig face;             ///< detector for the robot's face in the scene image
};

/// Counters of the eye tracker's traffic (rejected messages by kind).
struct PupilTrafficStats {
  uint64_t messages = 0;       ///< multipart messages received on the subscriber
  uint64_t gaze = 0;           ///< gaze data accepted (confidence >= threshold)
  uint64_t lowConfidence = 0;  ///< gaze data ignored for low confidence
  uint64_t sceneFrames = 0;    ///< scene images decoded
  uint64_t unknownTopic = 0;   ///< messages on topics the client does not read
  uint64_t annotationsSent = 0;
  uint64_t rejected[8] = {};  ///< by PupilMessageError (index 0 unused)
  uint64_t rejectedTotal() const;
};

/// The Pupil Labs Core client, in the "eye-tracker" thread: Pupil Remote for
/// ports and clock, SUB on the IPC backbone for gaze.* and frame.world, PUB
/// for annotations. Every socket has timeouts; a bad message is counted,
/// logged and dropped. No error leaves the slots: anything thrown while
/// connecting or reading (ZeroMQ, OpenCV, allocation) makes the device lost
/// with the reason, and the device manager retries. Lives in the eye-tracker
/// thread; control through queued slots.
class PupilWorker : public QObject {
  Q_OBJECT

 public:
  PupilWorker(PupilConfig config, LiveSource* sink);
  ~PupilWorker() override;

  /// Traffic counters. Thread safe.
  PupilTrafficStats stats() const;
  /// Pupil time minus session time (seconds) from the last clock sync; nullopt before.
  std::optional<double> clockOffset_s() const;

 public slots:
  void open();
  void reopen();
  void close();
  /// Publishes an annotation `label` at session time `sessionTime_s` (duration 0).
  void sendAnnotation(const QString& label, double sessionTime_s);

 signals:
  /// A decoded scene image with the face boxes found in it (emitted from the eye-tracker thread).
  void sceneFrameProcessed(const eiha::devices::CameraFrame& frame);
  /// An accepted gaze datum: session ms, normalised position, attention 0/1.
  void gazeAccepted(qint64 t_ms, double normX, double normY, double confidence, bool attention);

 private:
  /// Runs a slot's body; an exception makes the device lost ("<step> failed: <what>").
  void guarded(const char* step, const std::function<void()>& body);
  void connectToCapture();
  void drainSubscriber();
  void publishAnnotation(const QString& label, double sessionTime_s);
  std::optional<std::string> request(const std::string& command);
  std::optional<std::string> notify(const std::string& topic, const std::string& payload);
  bool syncClock();
  void poll();
  void handleMessage(std::vector<std::string>& parts);
  void handleGaze(const std::string& topic, const std::string& payload);
  void handleSceneFrame(const std::vector<std::string>& parts);
  void reject(PupilMessageError error, const std::string& topic, const std::string& reason);
  void lose(const std::string& reason);
  void openRemote();

  const PupilConfig config_;  // immutable
  LiveSource* const sink_;    // thread safe facade
  std::unique_ptr<zmq::context_t> context_;
  std::unique_ptr<zmq::socket_t> remote_;
  std::unique_ptr<zmq::socket_t> subscriber_;
  std::unique_ptr<zmq::socket_t> publisher_;
  std::unique_ptr<FaceDetector> detector_;
  QTimer* pollTimer_ = nullptr;
  int64_t lastTraffic_ms_ = 0;
  int64_t lastGaze_ms_ = -1;
  int64_t lastGazeEvent_ms_ = -1000000;
  int64_t lastFaceDetection_ms_ = -1000000;
  cv::Size sceneSize_;
  std::vector<cv::Rect> sceneFaces_;
  bool haveScene_ = false;
  mutable std::mutex statsMutex_;  // guards stats_ and clockOffset_s_
  PupilTrafficStats stats_;
  std::optional<double> clockOffset_s_;
};

/// The eye tracker as a FrameSource ("eye-tracker": attention), with gaze
/// events and trial markers sent to Pupil Capture as annotations.
/// Thread affinity: see LiveSource; sendAnnotation() is thread safe.
class PupilSource : public LiveSource {
  Q_OBJECT

 public:
  explicit PupilSource(PupilConfig config, QObject* parent = nullptr);
  ~PupilSource() override;

  /// Sends an annotation `label` to Pupil Capture at the current session time. Thread safe, non-blocking.
  void sendAnnotation(const std::string& label);
  /// Traffic counters (zero before start). Thread safe.
  PupilTrafficStats stats() const;
  /// Pupil time minus session time (s) from the last clock sync, nullopt when not connected. Thread safe.
  std::optional<double> clockOffset_s() const;
  const PupilConfig& config() const { return config_; }
  std::vector<std::string> replacesImageKinds() const override { return {"scene_camera"}; }
  /// The newest scene image as "scene_camera", once per image. Thread safe.
  void takeImages(std::vector<SourceImage>& out) override;

 signals:
  /// Scene images with face boxes (from the eye-tracker thread), for video recording and views.
  void sceneFrameProcessed(const eiha::devices::CameraFrame& frame);

 protected:
  QObject* createWorker() override;
  void startWorker(QObject* worker) override;
  void reconnectWorker(QObject* worker) override;
  void stopWorker(QObject* worker) override;

 private:
  const PupilConfig config_;                   // immutable
  std::atomic<PupilWorker*> worker_{nullptr};  // set on start, cleared on stop
  mutable std::mutex statsMutex_;
  PupilTrafficStats finalStats_;  // kept after stop
  std::mutex sceneMutex_;
  SourceImage latestScene_;   // guarded by sceneMutex_
  bool sceneTaken_ = true;    // guarded by sceneMutex_
};

}  // namespace eiha::devices
