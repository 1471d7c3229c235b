#pragma once

#include <chrono>
#include <memory>
#include <string>

#include <QObject>
#include <QTimer>

#include <opencv2/core/mat.hpp>

#include "devices/camera_source.h"
#include "devices/face_detector.h"
#include "devices/intensity_grid.h"
#include "devices/live_source.h"
#include "devices/yarp/yarp_connection.h"
#include "devices/yarp/yarp_name_client.h"

namespace eiha::devices::yarp {

/// Which image port to read and how.
struct YarpCameraConfig {
  YarpNameServerAddress nameServer{"127.0.0.1", 10000};
  std::string port = "/icub/cam/left";  ///< the robot's eye camera
  YarpDialect dialect = YarpDialect::V3;
  std::string ownName;         ///< connection name (default "/eiha/<pid>/cam:i")
  bool registerPort = true;    ///< register ownName on the name server
  int timeout_ms = 1000;       ///< name server, handshake and message read timeout
  int imageSilence_ms = 2000;  ///< no image for this long -> lost
  int pollInterval_ms = 5;
  FaceDetectorConfig face;
  IntensityMode intensity = IntensityMode::Absolute;
};

/// Decodes a YARP Image Bottle ([mat] [rgb|bgr|mono] (depth imgSize quantum width height)
/// {pixels}, rows top-down, each padded to the quantum) into an 8-bit BGR image.
/// YarpError Malformed naming `what` for another layout or sizes that do not add up.
cv::Mat decodeYarpImage(std::string_view payload, YarpDialect dialect, const std::string& what);

/// Reads the image port in the "camera" thread: a reversed tcp connection, each image
/// decoded, faces detected and the 8x8 image computed. Lives in the camera thread.
class YarpCameraWorker : public QObject {
  Q_OBJECT

 public:
  YarpCameraWorker(YarpCameraConfig config, LiveSource* sink);
  ~YarpCameraWorker() override;

 public slots:
  void open();
  void reopen();
  void close();

 signals:
  void frameProcessed(const eiha::devices::CameraFrame& frame);

 private:
  void poll();
  void lose(const std::string& reason);

  const YarpCameraConfig config_;  // immutable
  LiveSource* const sink_;         // thread safe facade
  std::unique_ptr<FaceDetector> detector_;
  std::unique_ptr<YarpNameClient> names_;
  std::unique_ptr<YarpConnection> connection_;
  bool registered_ = false;
  QTimer* timer_ = nullptr;
  int64_t index_ = 0;
  std::chrono::steady_clock::time_point lastImage_;
};

/// The robot's eye camera over YARP as a FrameSource ("camera": image_00..image_63 and
/// face_detected, face_found / face_lost events, images as "robot_camera"), replacing the
/// simulated robot camera: a CameraSource whose worker reads the image port.
/// Thread affinity: see LiveSource.
class YarpCamera : public CameraSource {
  Q_OBJECT

 public:
  explicit YarpCamera(YarpCameraConfig config, QObject* parent = nullptr);
  ~YarpCamera() override;

  const YarpCameraConfig& yarpConfig() const { return config_; }

 protected:
  QObject* createWorker() override;
  void startWorker(QObject* worker) override;
  void reconnectWorker(QObject* worker) override;
  void stopWorker(QObject* worker) override;

 private:
  const YarpCameraConfig config_;  // immutable
};

}  // namespace eiha::devices::yarp
