#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <QObject>
#include <QTimer>

#include <opencv2/core/mat.hpp>
#include <opencv2/videoio.hpp>

#include "devices/face_detector.h"
#include "devices/intensity_grid.h"
#include "devices/live_source.h"

namespace eiha::devices {

/// Where and how the camera reads images.
struct CameraConfig {
  /// A device index ("0"), a video or image file, or a stream URL (rtsp://, http://...).
  std::string source = "0";
  /// Files only: true = play at the file's own frame rate, false = as fast as possible (batch).
  bool realTime = true;
  /// Files only: start again at the end instead of stopping (state Stopped).
  bool loopFile = false;
  /// Face detector: by default the measured fast settings (scale factor 1.2); FaceDetectorConfig{}
  /// is the paper's Haar detector (docs/devices.md, "Face detector options").
  FaceDetectorConfig face = fastFaceDetectorConfig();
  /// Region-of-interest tracking around the last face: on by default (whole image at least
  /// every 10 images and whenever the face is lost); enabled = false searches every image whole.
  FaceTrackingConfig faceTracking = FaceTrackingConfig{.enabled = true};
  IntensityMode intensity = IntensityMode::Absolute;
  /// Consecutive failed reads of a device or stream after which it is lost.
  int failedReadsBeforeLost = 15;
};

/// One processed camera image.
struct CameraFrame {
  int64_t t_ms = 0;               ///< session clock when the image was read
  int64_t index = 0;              ///< frame number since the source was opened, from 0
  std::vector<cv::Rect> faces;    ///< face boxes in pixels, largest first
  std::array<double, 64> grid{};  ///< 8x8 intensity image, 0..255, row-major
  cv::Mat image;                  ///< the BGR image (shared, do not modify)
};

/// True when `source` names a camera by index ("0", "1"...).
bool isCameraIndex(const std::string& source);

/// Reads images in the "camera" thread: opens the VideoCapture, then one image
/// per timer tick (the file's frame period in real time, 0 ms otherwise;
/// a live device paces itself), detects faces and computes the 8x8 image.
/// Lives in the camera thread; control through queued slots.
class CameraWorker : public QObject {
  Q_OBJECT

 public:
  CameraWorker(CameraConfig config, LiveSource* sink);

 public slots:
  /// Opens the source (state Connecting -> Live, or Lost naming the source).
  void open();
  /// Closes and opens again.
  void reopen();
  /// Closes the source and stops reading.
  void close();

 signals:
  /// A processed image (emitted from the camera thread).
  void frameProcessed(const eiha::devices::CameraFrame& frame);

 private:
  void readOne();

  const CameraConfig config_;  // immutable
  LiveSource* const sink_;     // thread safe facade
  std::unique_ptr<FaceTracker> detector_;
  cv::VideoCapture capture_;
  QTimer* timer_ = nullptr;
  bool isFile_ = false;
  int failedReads_ = 0;
  int64_t index_ = 0;
  bool hadFrame_ = false;
};

/// The camera as a FrameSource ("camera": image_00..image_63 and
/// face_detected); emits face_found / face_lost events on changes and
/// forwards every processed image (frameProcessed) for video recording and views.
/// Thread affinity: see LiveSource.
class CameraSource : public LiveSource {
  Q_OBJECT

 public:
  explicit CameraSource(CameraConfig config, QObject* parent = nullptr);
  ~CameraSource() override;

  const CameraConfig& config() const { return config_; }
  /// The latest processed image (empty before the first). Thread safe.
  CameraFrame latestFrame() const;
  /// Images processed since start. Thread safe.
  int64_t framesProcessed() const { return framesProcessed_.load(); }
  std::vector<std::string> replacesImageKinds() const override { return {"robot_camera"}; }
  /// The newest image as "robot_camera", once per image. Thread safe.
  void takeImages(std::vector<SourceImage>& out) override;

 signals:
  /// Every processed image, emitted from the camera thread (queued to receivers elsewhere).
  void frameProcessed(const eiha::devices::CameraFrame& frame);

 protected:
  QObject* createWorker() override;
  void startWorker(QObject* worker) override;
  void reconnectWorker(QObject* worker) override;
  void stopWorker(QObject* worker) override;
  /// Publishes a processed image: the 64 cells, face_detected, face events (camera thread;
  /// also used by cameras with their own worker, e.g. YARP's).
  void onFrame(const CameraFrame& frame);

 private:

  const CameraConfig config_;  // immutable
  mutable std::mutex frameMutex_;
  CameraFrame latest_;  // guarded by frameMutex_
  bool latestTaken_ = true;  // guarded by frameMutex_
  std::atomic<int64_t> framesProcessed_{0};
};

}  // namespace eiha::devices

Q_DECLARE_METATYPE(eiha::devices::CameraFrame)
