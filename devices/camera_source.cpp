#include "devices/camera_source.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <QLoggingCategory>
#include <QMetaObject>
#include <QThread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

Q_LOGGING_CATEGORY(lc_camera, "eiha.devices.camera")

namespace eiha::devices {

namespace {

std::string imageVariable(int cell) {
  char name[16];
  std::snprintf(name, sizeof name, "image_%02d", cell);
  return name;
}

std::vector<std::string> cameraVariables() {
  std::vector<std::string> names;
  for (int i = 0; i < 64; ++i) names.push_back(imageVariable(i));
  names.push_back("face_detected");
  return names;
}

std::string boxJson(const cv::Rect& box) {
  return "{\"x\":" + std::to_string(box.x) + ",\"y\":" + std::to_string(box.y) +
         ",\"width\":" + std::to_string(box.width) + ",\"height\":" + std::to_string(box.height) + "}";
}

}  // namespace

bool isCameraIndex(const std::string& source) {
  return !source.empty() && source.size() <= 3 && std::all_of(source.begin(), source.end(), ::isdigit);
}

CameraWorker::CameraWorker(CameraConfig config, LiveSource* sink) : config_(std::move(config)), sink_(sink) {}

void CameraWorker::open() {
  if (!timer_) {
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &CameraWorker::readOne);
  }
  try {
    if (!detector_) detector_ = std::make_unique<FaceTracker>(config_.face, config_.faceTracking);
  } catch (const std::exception& error) {
    sink_->setState(DeviceState::Lost, error.what());
    return;
  }
  failedReads_ = 0;
  index_ = 0;
  detector_->reset();  // a reopened source starts with a whole-image search
  isFile_ = !isCameraIndex(config_.source) && std::filesystem::exists(config_.source);
  bool opened = false;
  try {
    opened = isCameraIndex(config_.source) ? capture_.open(std::stoi(config_.source)) : capture_.open(config_.source);
  } catch (const cv::Exception& error) {
    qCWarning(lc_camera) << "cannot open" << config_.source.c_str() << error.what();
  }
  if (!opened || !capture_.isOpened()) {
    sink_->setState(DeviceState::Lost, "cannot open camera source '" + config_.source + "'");
    return;
  }
  double period_ms = 0.0;
  if (isFile_ && config_.realTime) {
    const double fps = capture_.get(cv::CAP_PROP_FPS);
    period_ms = fps > 0.5 && fps < 500.0 ? 1000.0 / fps : 40.0;
  }
  sink_->setState(DeviceState::Live, "opened '" + config_.source + "'");
  timer_->start(static_cast<int>(period_ms + 0.5));
}

void CameraWorker::reopen() {
  close();
  open();
}

void CameraWorker::close() {
  if (timer_) timer_->stop();
  if (capture_.isOpened()) capture_.release();
}

void CameraWorker::readOne() {
  cv::Mat image;
  bool ok = false;
  try {
    ok = capture_.read(image) && !image.empty();
  } catch (const cv::Exception& error) {
    qCWarning(lc_camera) << "read failed:" << error.what();
  }
  if (!ok) {
    if (isFile_ && hadFrame_) {
      if (config_.loopFile) {
        capture_.set(cv::CAP_PROP_POS_FRAMES, 0);
        if (capture_.read(image) && !image.empty()) ok = true;
      }
      if (!ok) {
        close();
        sink_->setState(DeviceState::Stopped, "end of file '" + config_.source + "'");
        return;
      }
    } else if (++failedReads_ >= config_.failedReadsBeforeLost || isFile_) {
      close();
      sink_->setState(DeviceState::Lost,
                      "no image from '" + config_.source + "' after " + std::to_string(failedReads_) + " reads");
      return;
    } else {
      return;
    }
  }
  failedReads_ = 0;
  hadFrame_ = true;
  if (image.channels() == 1) cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
  CameraFrame frame;
  frame.t_ms = sink_->clock().nowMs();
  frame.index = index_++;
  frame.faces = detector_->detect(image);
  frame.grid = intensityGrid8x8(image, config_.intensity);
  frame.image = image;
  if (sink_->state() != DeviceState::Live) sink_->setState(DeviceState::Live, "images again");
  emit frameProcessed(frame);
}

CameraSource::CameraSource(CameraConfig config, QObject* parent)
    : LiveSource("camera", cameraVariables(), parent), config_(std::move(config)) {
  qRegisterMetaType<eiha::devices::CameraFrame>("eiha::devices::CameraFrame");
}

CameraSource::~CameraSource() { stop(); }

CameraFrame CameraSource::latestFrame() const {
  std::lock_guard lock(frameMutex_);
  return latest_;
}

void CameraSource::takeImages(std::vector<SourceImage>& out) {
  std::lock_guard lock(frameMutex_);
  if (latestTaken_ || latest_.image.empty()) return;
  out.push_back({"robot_camera", latest_.t_ms, latest_.image});
  latestTaken_ = true;
}

QObject* CameraSource::createWorker() {
  auto* worker = new CameraWorker(config_, this);
  connect(
      worker, &CameraWorker::frameProcessed, this, [this](const CameraFrame& frame) { onFrame(frame); },
      Qt::DirectConnection);
  return worker;
}

void CameraSource::startWorker(QObject* worker) {
  QMetaObject::invokeMethod(static_cast<CameraWorker*>(worker), &CameraWorker::open, Qt::QueuedConnection);
}

void CameraSource::reconnectWorker(QObject* worker) {
  QMetaObject::invokeMethod(static_cast<CameraWorker*>(worker), &CameraWorker::reopen, Qt::QueuedConnection);
}

void CameraSource::stopWorker(QObject* worker) { static_cast<CameraWorker*>(worker)->close(); }

void CameraSource::onFrame(const CameraFrame& frame) {
  for (int i = 0; i < 64; ++i) publishValue(imageVariable(i), frame.grid[i]);
  const bool face = !frame.faces.empty();
  publishValue("face_detected", face ? 1.0 : 0.0);
  bool previousFace = false;
  {
    std::lock_guard lock(frameMutex_);
    previousFace = latest_.image.empty() ? !face : !latest_.faces.empty();  // the first frame announces its state
  }
  // The event is published before the frame becomes the latest, so that whoever sees the
  // frame also gets its event (only this worker thread writes latest_).
  if (face != previousFace) {
    publishEvent({frame.t_ms, face ? "face_found" : "face_lost", face ? 1.0 : 0.0,
                  face ? boxJson(frame.faces.front()) : std::string()});
  }
  {
    std::lock_guard lock(frameMutex_);
    latest_ = frame;
    latestTaken_ = false;
  }
  framesProcessed_.fetch_add(1);
  emit frameProcessed(frame);
}

}  // namespace eiha::devices
