#include "devices/face_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#ifndef EIHA_HAAR_DIR
#define EIHA_HAAR_DIR "/usr/share/opencv4/haarcascades"
#endif
#ifndef EIHA_LBP_DIR
#define EIHA_LBP_DIR "/usr/share/opencv4/lbpcascades"
#endif

namespace eiha::devices {

std::string defaultFaceCascadePath() { return std::string(EIHA_HAAR_DIR) + "/haarcascade_frontalface_default.xml"; }

std::string faceCascadePath(const std::string& nameOrPath) {
  if (nameOrPath == "haar") return defaultFaceCascadePath();
  if (nameOrPath == "lbp") return std::string(EIHA_LBP_DIR) + "/lbpcascade_frontalface_improved.xml";
  return nameOrPath;
}

FaceDetectorConfig fastFaceDetectorConfig() {
  FaceDetectorConfig config;
  config.scaleFactor = 1.2;
  return config;
}

FaceDetector::FaceDetector(FaceDetectorConfig config) : config_(std::move(config)) {
  if (config_.cascadePath.empty()) config_.cascadePath = defaultFaceCascadePath();
  if (!(config_.scaleFactor > 1.0)) {
    throw std::invalid_argument("face detector: scale factor must be > 1, got " + std::to_string(config_.scaleFactor));
  }
  if (config_.minNeighbours < 0 || config_.minSize_px < 0 || config_.maxSize_px < 0) {
    throw std::invalid_argument("face detector: min neighbours, min size and max size must be >= 0");
  }
  if (config_.maxSize_px > 0 && config_.maxSize_px < config_.minSize_px) {
    throw std::invalid_argument("face detector: max size " + std::to_string(config_.maxSize_px) +
                                " px is below min size " + std::to_string(config_.minSize_px) + " px");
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
  return detectIn(image, cv::Rect(0, 0, image.cols, image.rows), config_.minSize_px, config_.maxSize_px);
}

std::vector<cv::Rect> FaceDetector::detectIn(const cv::Mat& image, cv::Rect region, int minSide_px,
                                             int maxSide_px) const {
  std::vector<cv::Rect> faces;
  region &= cv::Rect(0, 0, image.cols, image.rows);
  if (image.empty() || region.empty()) return faces;
  const cv::Mat part = image(region);
  cv::Mat gray;
  if (part.channels() == 3) {
    cv::cvtColor(part, gray, cv::COLOR_BGR2GRAY);
  } else if (part.channels() == 4) {
    cv::cvtColor(part, gray, cv::COLOR_BGRA2GRAY);
  } else {
    gray = part;
  }
  cv::Mat input = gray;
  if (config_.equalizeHistogram) cv::equalizeHist(gray, input);
  cascade_.detectMultiScale(input, faces, config_.scaleFactor, config_.minNeighbours, 0,
                            cv::Size(minSide_px, minSide_px), cv::Size(maxSide_px, maxSide_px));
  for (auto& box : faces) box += region.tl();
  std::sort(faces.begin(), faces.end(), [](const cv::Rect& a, const cv::Rect& b) { return a.area() > b.area(); });
  return faces;
}

FaceTracker::FaceTracker(FaceDetectorConfig detector, FaceTrackingConfig tracking)
    : detector_(std::move(detector)), tracking_(tracking) {
  if (!(tracking_.margin >= 0.0)) throw std::invalid_argument("face tracking: margin must be >= 0");
  if (!(tracking_.sizeRatio > 1.0)) throw std::invalid_argument("face tracking: size ratio must be > 1");
  if (tracking_.fullSearchEvery_frames < 0) {
    throw std::invalid_argument("face tracking: full-search period must be >= 0 frames");
  }
}

void FaceTracker::reset() {
  last_.reset();
  regionRun_ = 0;
}

std::vector<cv::Rect> FaceTracker::detect(const cv::Mat& image) {
  const int period = tracking_.fullSearchEvery_frames;
  const bool wholeDue = period > 0 && regionRun_ + 1 >= period;
  if (tracking_.enabled && last_ && !wholeDue && !image.empty()) {
    const cv::Rect& face = *last_;
    const int grow = static_cast<int>(std::lround(tracking_.margin * std::max(face.width, face.height)));
    const cv::Rect region(face.x - grow, face.y - grow, face.width + 2 * grow, face.height + 2 * grow);
    const int side = std::max(face.width, face.height);
    const int minSide = std::max(detector_.config().minSize_px, static_cast<int>(side / tracking_.sizeRatio));
    int maxSide = static_cast<int>(std::ceil(side * tracking_.sizeRatio));
    if (detector_.config().maxSize_px > 0) maxSide = std::min(maxSide, detector_.config().maxSize_px);
    ++regionSearches_;
    auto faces = maxSide >= minSide ? detector_.detectIn(image, region, minSide, maxSide) : std::vector<cv::Rect>{};
    if (!faces.empty()) {
      ++regionRun_;
      last_ = faces.front();
      lastSearch_ = Search::Region;
      return faces;
    }
  }
  return searchWhole(image);  // no face yet, lost in the region, or the periodic search
}

std::vector<cv::Rect> FaceTracker::searchWhole(const cv::Mat& image) {
  auto faces = detector_.detect(image);
  ++wholeSearches_;
  regionRun_ = 0;
  lastSearch_ = Search::WholeImage;
  if (faces.empty()) {
    last_.reset();
  } else {
    last_ = faces.front();
  }
  return faces;
}

}  // namespace eiha::devices
