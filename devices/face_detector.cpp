#include "devices/face_detector.h"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#ifndef EIHA_HAAR_DIR
#define EIHA_HAAR_DIR "/usr/share/opencv4/haarcascades"
#endif

namespace eiha::devices {

std::string defaultFaceCascadePath() { return std::string(EIHA_HAAR_DIR) + "/haarcascade_frontalface_default.xml"; }

FaceDetector::FaceDetector(FaceDetectorConfig config) : config_(std::move(config)) {
  if (config_.cascadePath.empty()) config_.cascadePath = defaultFaceCascadePath();
  if (!(config_.scaleFactor > 1.0)) {
    throw std::invalid_argument("face detector: scale factor must be > 1, got " + std::to_string(config_.scaleFactor));
  }
  if (config_.minNeighbours < 0 || config_.minSize_px < 0) {
    throw std::invalid_argument("face detector: min neighbours and min size must be >= 0");
  }
  bool loaded = false;
  try {
    loaded = cascade_.load(config_.cascadePath);
  } catch (const cv::Exception&) {
    loaded = false;
  }
  if (!loaded || cascade_.empty()) {
    throw std::runtime_error("cannot load face cascade '" + config_.cascadePath +
                             "' (install Debian package opencv-data or give a cascade file)");
  }
}

std::vector<cv::Rect> FaceDetector::detect(const cv::Mat& image) const {
  std::vector<cv::Rect> faces;
  if (image.empty()) return faces;
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  } else {
    gray = image;
  }
  cv::Mat input = gray;
  if (config_.equalizeHistogram) cv::equalizeHist(gray, input);
  cascade_.detectMultiScale(input, faces, config_.scaleFactor, config_.minNeighbours, 0,
                            cv::Size(config_.minSize_px, config_.minSize_px));
  std::sort(faces.begin(), faces.end(), [](const cv::Rect& a, const cv::Rect& b) { return a.area() > b.area(); });
  return faces;
}

}  // namespace eiha::devices
