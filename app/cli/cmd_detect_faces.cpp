// eiha detect-faces FILE: frontal faces per frame of an image or video (Haar or LBP
// cascade, optionally tracked in a region around the last face).

#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "devices/face_detector.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha detect-faces FILE [--scale-factor F] [--min-neighbours N] [--min-size PX] [--max-size PX]\n"
    "                          [--cascade haar|lbp|XML] [--track] [--full-search-every N] [--roi-margin F]";

std::string number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

void printFaces(int64_t frame, const std::vector<cv::Rect>& faces) {
  std::cout << "frame " << frame << ": " << faces.size() << " face" << (faces.size() == 1 ? "" : "s");
  for (const auto& box : faces) std::cout << " " << box.x << "," << box.y << "," << box.width << "," << box.height;
  std::cout << "\n";
}

eiha::devices::FaceTracker trackerFromOptions(const Options& options) {
  eiha::devices::FaceDetectorConfig config;
  config.scaleFactor = options.getDouble("scale-factor");
  config.minNeighbours = options.getInt("min-neighbours");
  config.minSize_px = options.getInt("min-size");
  config.maxSize_px = options.getInt("max-size");
  config.cascadePath = eiha::devices::faceCascadePath(options.optional("cascade").value_or(""));
  eiha::devices::FaceTrackingConfig tracking;
  tracking.enabled = options.has("track");
  tracking.fullSearchEvery_frames = options.getInt("full-search-every");
  tracking.margin = options.getDouble("roi-margin");
  return eiha::devices::FaceTracker(config, tracking);
}

int detectFaces(const std::vector<std::string>& args) {
  const eiha::devices::FaceDetectorConfig detectorDefaults;
  const eiha::devices::FaceTrackingConfig trackingDefaults;
  Options options;
  options.value("scale-factor", "image pyramid step (> 1)", number(detectorDefaults.scaleFactor))
      .value("min-neighbours", "overlapping detections needed for a face",
             std::to_string(detectorDefaults.minNeighbours))
      .value("min-size", "smallest face side in pixels", std::to_string(detectorDefaults.minSize_px))
      .value("max-size", "largest face side in pixels (0 = no limit)", std::to_string(detectorDefaults.maxSize_px))
      .value("cascade",
             "haar (opencv-data's haarcascade_frontalface_default.xml, default), lbp "
             "(lbpcascade_frontalface_improved.xml) or a cascade XML file")
      .flag("track", "video: search a region around the last face, the whole frame when it is lost")
      .value("full-search-every", "with --track: search the whole frame at least every N frames (0 = on loss only)",
             std::to_string(trackingDefaults.fullSearchEvery_frames))
      .value("roi-margin", "with --track: region = last face grown by this fraction of its side on every side",
             number(trackingDefaults.margin));
  if (!options.parse(args, kUsage)) return 0;
  if (options.positional().size() != 1) throw UsageError(std::string("give one image or video file\n") + kUsage);
  const std::string path = options.positional().front();
  if (!std::filesystem::exists(path)) {
    std::cerr << "eiha detect-faces: no such file '" << path << "'\n";
    return 1;
  }
  eiha::devices::FaceTracker tracker = trackerFromOptions(options);

  using Clock = std::chrono::steady_clock;
  Clock::duration detecting{};
  int64_t frames = 0, framesWithFace = 0, faces = 0;
  auto detect = [&](const cv::Mat& image) {
    const auto start = Clock::now();
    auto found = tracker.detect(image);
    detecting += Clock::now() - start;
    printFaces(frames++, found);
    framesWithFace += found.empty() ? 0 : 1;
    faces += static_cast<int64_t>(found.size());
  };
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  if (!image.empty()) {
    detect(image);
  } else {
    cv::VideoCapture capture(path);
    if (!capture.isOpened()) {
      std::cerr << "eiha detect-faces: cannot read '" << path << "' as an image or a video\n";
      return 1;
    }
    cv::Mat frame;
    while (capture.read(frame)) detect(frame);
    if (frames == 0) {
      std::cerr << "eiha detect-faces: no frame could be read from '" << path << "'\n";
      return 1;
    }
  }
  const double detecting_ms = std::chrono::duration<double, std::milli>(detecting).count();
  std::cout << "summary: " << frames << " frame" << (frames == 1 ? "" : "s") << ", " << framesWithFace
            << " with a face (" << (100.0 * framesWithFace / frames) << "%), " << faces << " faces; detection "
            << detecting_ms / frames << " ms per frame (wall)";
  if (tracker.tracking().enabled) {
    std::cout << "; " << tracker.regionSearches() << " region searches, " << tracker.wholeImageSearches()
              << " whole-frame searches";
  }
  std::cout << "\n";
  return 0;
}

const CommandRegistration kRegistration{
    {"detect-faces", "faces per frame of an image or video (Haar or LBP cascade): x,y,width,height boxes",
     detectFaces}};

}  // namespace
}  // namespace eiha::cli
