#include "devices/yarp/yarp_camera.h"

#include <QMetaObject>

#include <opencv2/imgproc.hpp>

#include "devices/yarp/yarp_robot_body.h"

namespace eiha::devices::yarp {

namespace {

constexpr uint32_t kPixelRgb = 0x626772;     // 'r' 'g' 'b'
constexpr uint32_t kPixelBgr = 0x726762;     // 'b' 'g' 'r'
constexpr uint32_t kPixelMono = 0x6F6E6F6D;  // 'm' 'o' 'n' 'o'

// What CameraSource shows of this camera: the port as its source, the detector and the grid mode.
CameraConfig cameraConfigOf(const YarpCameraConfig& yarp) {
  CameraConfig config;
  config.source = "yarp:" + yarp.port;
  config.face = yarp.face;
  config.intensity = yarp.intensity;
  return config;
}

YarpCameraConfig withOwnName(YarpCameraConfig config) {
  if (config.ownName.empty()) config.ownName = defaultOwnPrefix() + "/cam:i";
  return config;
}

}  // namespace

cv::Mat decodeYarpImage(std::string_view payload, YarpDialect dialect, const std::string& what) {
  const Bottle image = decodeBottle(payload, dialect, what);
  auto bad = [&](const std::string& problem) { return YarpError(YarpError::Kind::Malformed, what + ": " + problem); };
  if (image.size() != 4 || !image[0].isVocab("mat") || image[1].type != BottleValue::Type::Vocab ||
      image[2].type != BottleValue::Type::List || image[2].list.size() != 5 || image[3].type != BottleValue::Type::Blob)
    throw bad("not an image ([mat] [code] (depth size quantum width height) {pixels}): " +
              bottleText(image).substr(0, 80));
  const auto code = static_cast<uint32_t>(image[1].integer);
  const auto& f = image[2].list;
  const int depth = static_cast<int>(f[0].integer), size = static_cast<int>(f[1].integer);
  int quantum = static_cast<int>(f[2].integer & 0xFFFF);  // the high 16 bits carry a 3.x flag
  const int width = static_cast<int>(f[3].integer), height = static_cast<int>(f[4].integer);
  if (quantum == 0) quantum = 1;
  const int wantDepth = code == kPixelMono ? 1 : 3;
  if (code != kPixelRgb && code != kPixelBgr && code != kPixelMono)
    throw bad("pixel code [" + vocabText(code) + "] is not rgb, bgr or mono");
  if (depth != wantDepth) throw bad("depth " + std::to_string(depth) + " for [" + vocabText(code) + "]");
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw bad("image size " + std::to_string(width) + " x " + std::to_string(height));
  const int row = (width * depth + quantum - 1) / quantum * quantum;
  if (size != row * height || static_cast<int64_t>(image[3].bytes.size()) != static_cast<int64_t>(size))
    throw bad("image size field " + std::to_string(size) + " and " + std::to_string(image[3].bytes.size()) +
              " pixel bytes, expected " + std::to_string(row) + " bytes per row x " + std::to_string(height) + " rows");
  // A view on the padded rows (step = row bytes), then a copy in BGR.
  const cv::Mat rows(height, width, depth == 3 ? CV_8UC3 : CV_8UC1, const_cast<char*>(image[3].bytes.data()),
                     static_cast<size_t>(row));
  cv::Mat bgr;
  if (code == kPixelRgb)
    cv::cvtColor(rows, bgr, cv::COLOR_RGB2BGR);
  else if (code == kPixelMono)
    cv::cvtColor(rows, bgr, cv::COLOR_GRAY2BGR);
  else
    bgr = rows.clone();
  return bgr;
}

YarpCameraWorker::YarpCameraWorker(YarpCameraConfig config, LiveSource* sink)
    : config_(std::move(config)), sink_(sink) {}

YarpCameraWorker::~YarpCameraWorker() { close(); }

void YarpCameraWorker::open() {
  if (!timer_) {
    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &YarpCameraWorker::poll);
  }
  try {
    if (!detector_) detector_ = std::make_unique<FaceDetector>(config_.face);
  } catch (const std::exception& error) {
    return lose(error.what());
  }
  try {
    names_ = std::make_unique<YarpNameClient>(config_.nameServer, config_.timeout_ms);
    connection_ = std::make_unique<YarpConnection>(names_->query(config_.port), config_.ownName, config_.dialect,
                                                   config_.timeout_ms);
    connection_->reverse();
    if (config_.registerPort && !registered_) {
      names_->registerPort(config_.ownName);
      registered_ = true;
    }
  } catch (const YarpError& error) {
    return lose(error.what());
  }
  lastImage_ = std::chrono::steady_clock::now();
  sink_->setState(DeviceState::Live, "reading " + config_.port + " via " + config_.nameServer.text());
  timer_->start(config_.pollInterval_ms);
}

void YarpCameraWorker::reopen() {
  close();
  open();
}

void YarpCameraWorker::close() {
  if (timer_) timer_->stop();
  connection_.reset();
  if (registered_ && names_) {
    try {
      names_->unregisterPort(config_.ownName);
    } catch (const YarpError&) {
      // the name server is gone
    }
  }
  registered_ = false;
}

void YarpCameraWorker::lose(const std::string& reason) {
  if (timer_) timer_->stop();
  if (connection_) connection_->abort();
  connection_.reset();
  sink_->setState(DeviceState::Lost, reason);
}

void YarpCameraWorker::poll() {
  try {
    std::optional<YarpMessage> newest;
    while (connection_->hasData())
      newest = connection_->readStreamed(config_.timeout_ms);  // keep only the newest image
    const auto now = std::chrono::steady_clock::now();
    if (!newest) {
      const auto silent_ms = std::chrono::duration_cast<std::chrono::milliseconds>(now - lastImage_).count();
      if (silent_ms > config_.imageSilence_ms)
        lose("no image on " + config_.port + " for " + std::to_string(silent_ms) + " ms");
      return;
    }
    lastImage_ = now;
    CameraFrame frame;
    frame.image = decodeYarpImage(newest->payload, config_.dialect, "image from " + config_.port);
    frame.t_ms = sink_->clock().nowMs();
    frame.index = index_++;
    frame.faces = detector_->detect(frame.image);
    frame.grid = intensityGrid8x8(frame.image, config_.intensity);
    emit frameProcessed(frame);
  } catch (const YarpError& error) {
    lose(error.what());
  }
}

YarpCamera::YarpCamera(YarpCameraConfig config, QObject* parent)
    : CameraSource(cameraConfigOf(config), parent), config_(withOwnName(std::move(config))) {}

YarpCamera::~YarpCamera() { stop(); }

QObject* YarpCamera::createWorker() {
  auto* worker = new YarpCameraWorker(config_, this);
  connect(
      worker, &YarpCameraWorker::frameProcessed, this, [this](const CameraFrame& frame) { onFrame(frame); },
      Qt::DirectConnection);
  return worker;
}

void YarpCamera::startWorker(QObject* worker) {
  QMetaObject::invokeMethod(static_cast<YarpCameraWorker*>(worker), &YarpCameraWorker::open, Qt::QueuedConnection);
}

void YarpCamera::reconnectWorker(QObject* worker) {
  QMetaObject::invokeMethod(static_cast<YarpCameraWorker*>(worker), &YarpCameraWorker::reopen, Qt::QueuedConnection);
}

void YarpCamera::stopWorker(QObject* worker) { static_cast<YarpCameraWorker*>(worker)->close(); }

}  // namespace eiha::devices::yarp
