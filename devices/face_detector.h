#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <opencv2/objdetect.hpp>

namespace eiha::devices {

/// Parameters of the Haar frontal-face detector (OpenCV CascadeClassifier::detectMultiScale).
struct FaceDetectorConfig {
  double scaleFactor = 1.1;  ///< image pyramid step between scales (> 1)
  int minNeighbours = 3;     ///< overlapping candidate windows needed to accept a face
  int minSize_px = 30;       ///< smallest face side in pixels
  /// Histogram-equalise the gray image before detection. Off by default: on
  /// Megamind.avi it lowers the frames with a face from 269 to 252 of 270.
  bool equalizeHistogram = false;
  /// Cascade XML file; empty = haarcascade_frontalface_default.xml from Debian's
  /// opencv-data (/usr/share/opencv4/haarcascades/).
  std::string cascadePath;
};

/// The cascade file used when FaceDetectorConfig::cascadePath is empty.
std::string defaultFaceCascadePath();

/// Haar-cascade frontal-face detector, the detector the paper used.
///
/// Thread affinity: an instance may be used from one thread at a time
/// (detect() is const but OpenCV's cascade keeps internal scratch state);
/// give each worker its own detector.
class FaceDetector {
 public:
  /// Loads the cascade; throws std::runtime_error naming the cascade file if it cannot be loaded,
  /// std::invalid_argument for a scale factor <= 1, negative neighbours or size.
  explicit FaceDetector(FaceDetectorConfig config = {});

  /// Faces in `image` (BGR 8-bit, or already gray), boxes in pixels of `image`,
  /// largest first. An empty image gives no faces.
  std::vector<cv::Rect> detect(const cv::Mat& image) const;

  const FaceDetectorConfig& config() const { return config_; }

 private:
  FaceDetectorConfig config_;              // immutable after construction
  mutable cv::CascadeClassifier cascade_;  // detectMultiScale is non-const in OpenCV
};

}  // namespace eiha::devices
