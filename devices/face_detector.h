#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <opencv2/objdetect.hpp>

namespace eiha::devices {

/// Parameters of the frontal-face cascade detector (OpenCV CascadeClassifier::detectMultiScale).
/// The defaults are the paper's Haar detector; docs/performance.md ("Perception") measures
/// the faster settings.
struct FaceDetectorConfig {
  double scaleFactor = 1.1;  ///< image pyramid step between scales (> 1); 1.2 visits about half the scales
  int minNeighbours = 3;     ///< overlapping candidate windows needed to accept a face
  int minSize_px = 30;       ///< smallest face side in pixels
  int maxSize_px = 0;        ///< largest face side in pixels; 0 = no limit
  /// Histogram-equalise the gray image before detection. Off by default: on
  /// Megamind.avi it lowers the frames with a face from 269 to 252 of 270.
  bool equalizeHistogram = false;
  /// Cascade XML file (Haar or LBP); empty = haarcascade_frontalface_default.xml from
  /// Debian's opencv-data (/usr/share/opencv4/haarcascades/). faceCascadePath("lbp")
  /// names OpenCV's LBP frontal-face cascade.
  std::string cascadePath;
};

/// The cascade file used when FaceDetectorConfig::cascadePath is empty.
std::string defaultFaceCascadePath();
/// A cascade by short name: "haar" = defaultFaceCascadePath(), "lbp" =
/// lbpcascade_frontalface_improved.xml from opencv-data (/usr/share/opencv4/lbpcascades/);
/// any other text is returned unchanged (a file path).
std::string faceCascadePath(const std::string& nameOrPath);

/// The measured fast settings (docs/performance.md, "Perception"): the Haar cascade with
/// scale factor 1.2 (other fields as FaceDetectorConfig). With FaceTracker's region search
/// (FaceTrackingConfig{.enabled = true}) it is the camera's default.
FaceDetectorConfig fastFaceDetectorConfig();

/// Haar-cascade frontal-face detector, the detector the paper used (or any cascade file).
///
/// Thread affinity: an instance may be used from one thread at a time
/// (detect() is const but OpenCV's cascade keeps internal scratch state);
/// give each worker its own detector.
class FaceDetector {
 public:
  /// Loads the cascade; throws std::runtime_error naming the cascade file if it cannot be loaded,
  /// std::invalid_argument for a scale factor <= 1, negative neighbours or sizes, or a
  /// maximum size below the minimum.
  explicit FaceDetector(FaceDetectorConfig config = {});

  /// Faces in `image` (BGR 8-bit, or already gray), boxes in pixels of `image`,
  /// largest first. An empty image gives no faces.
  std::vector<cv::Rect> detect(const cv::Mat& image) const;

  /// Faces inside `region` of `image` (clipped to the image) with sides in
  /// [minSide_px, maxSide_px] (0 = no upper limit), boxes in pixels of the whole image,
  /// largest first. Only the region is converted and searched.
  std::vector<cv::Rect> detectIn(const cv::Mat& image, cv::Rect region, int minSide_px, int maxSide_px) const;

  const FaceDetectorConfig& config() const { return config_; }

 private:
  FaceDetectorConfig config_;              // immutable after construction
  mutable cv::CascadeClassifier cascade_;  // detectMultiScale is non-const in OpenCV
};

/// Region-of-interest tracking around the last face (FaceTracker).
struct FaceTrackingConfig {
  bool enabled = false;  ///< off = every image is searched whole (the paper's behaviour)
  /// The search region is the last face box grown by this fraction of its side on every side.
  double margin = 0.5;
  /// Faces searched in the region may be this factor smaller or larger than the last face (> 1).
  double sizeRatio = 1.5;
  /// At least every this many images the whole image is searched (new or larger faces
  /// are found); 0 = only when the face is lost.
  int fullSearchEvery_frames = 10;
};

/// Face detection over a stream of images that searches only a region around the
/// last face found, falling back to a whole-image search in the same image when the
/// region holds no face, and searching the whole image periodically
/// (FaceTrackingConfig). With tracking disabled every image is searched whole,
/// exactly as FaceDetector::detect.
///
/// Thread affinity: one thread at a time (keeps the last face).
class FaceTracker {
 public:
  /// Which search produced the latest result.
  enum class Search { None, Region, WholeImage };

  /// Throws as FaceDetector does, and std::invalid_argument for a negative margin,
  /// a size ratio <= 1 or a negative full-search period.
  explicit FaceTracker(FaceDetectorConfig detector = {}, FaceTrackingConfig tracking = {});

  /// Faces in the next image of the stream, boxes in pixels, largest first.
  std::vector<cv::Rect> detect(const cv::Mat& image);
  /// Forgets the last face (the next image is searched whole).
  void reset();

  /// The search that produced the latest result (None before the first image).
  Search lastSearch() const { return lastSearch_; }
  /// Searches so far: regions tried (found or not) and whole images.
  int64_t regionSearches() const { return regionSearches_; }
  int64_t wholeImageSearches() const { return wholeSearches_; }
  const FaceTrackingConfig& tracking() const { return tracking_; }
  const FaceDetector& detector() const { return detector_; }

 private:
  std::vector<cv::Rect> searchWhole(const cv::Mat& image);

  FaceDetector detector_;
  FaceTrackingConfig tracking_;  // immutable
  std::optional<cv::Rect> last_;
  int regionRun_ = 0;  // images since the last whole-image search
  Search lastSearch_ = Search::None;
  int64_t regionSearches_ = 0, wholeSearches_ = 0;
};

}  // namespace eiha::devices
