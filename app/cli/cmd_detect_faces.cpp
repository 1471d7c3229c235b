// eiha detect-faces FILE: Haar frontal faces per frame of an image or video.

#include <filesystem>
#include <iostream>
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
    "Usage: eiha detect-faces FILE [--scale-factor F] [--min-neighbours N] [--min-size PX] [--cascade XML]";

void printFaces(int64_t frame, const std::vector<cv::Rect>& faces) {
  std::cout << "frame " << frame << ": " << faces.size() << " face" << (faces.size() == 1 ? "" : "s");
  for (const auto& box : faces) std::cout << " " << box.x << "," << box.y << "," << box.width << "," << box.height;
  std::cout << "\n";
}

int detectFaces(const std::vector<std::string>& args) {
  Options options;
  options.value("scale-factor", "image pyramid step (> 1)", "1.1")
      .value("min-neighbours", "overlapping detections needed for a face", "3")
      .value("min-size", "smallest face side in pixels", "30")
      .value("cascade", "Haar cascade XML (default: opencv-data's haarcascade_frontalface_default.xml)");
  if (!options.parse(args, kUsage)) return 0;
  if (options.positional().size() != 1) throw UsageError(std::string("give one image or video file\n") + kUsage);
  const std::string path = options.positional().front();
  if (!std::filesystem::exists(path)) {
    std::cerr << "eiha detect-faces: no such file '" << path << "'\n";
    return 1;
  }
  eiha::devices::FaceDetectorConfig config;
  config.scaleFactor = options.getDouble("scale-factor");
  config.minNeighbours = options.getInt("min-neighbours");
  config.minSize_px = options.getInt("min-size");
  config.cascadePath = options.optional("cascade").value_or("");
  const eiha::devices::FaceDetector detector(config);

  int64_t frames = 0, framesWithFace = 0, faces = 0;
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  if (!image.empty()) {
    const auto found = detector.detect(image);
    printFaces(0, found);
    frames = 1;
    framesWithFace = found.empty() ? 0 : 1;
    faces = static_cast<int64_t>(found.size());
  } else {
    cv::VideoCapture capture(path);
    if (!capture.isOpened()) {
      std::cerr << "eiha detect-faces: cannot read '" << path << "' as an image or a video\n";
      return 1;
    }
    cv::Mat frame;
    while (capture.read(frame)) {
      const auto found = detector.detect(frame);
      printFaces(frames++, found);
      framesWithFace += found.empty() ? 0 : 1;
      faces += static_cast<int64_t>(found.size());
    }
    if (frames == 0) {
      std::cerr << "eiha detect-faces: no frame could be read from '" << path << "'\n";
      return 1;
    }
  }
  std::cout << "summary: " << frames << " frame" << (frames == 1 ? "" : "s") << ", " << framesWithFace
            << " with a face (" << (100.0 * framesWithFace / frames) << "%), " << faces << " faces\n";
  return 0;
}

const CommandRegistration kRegistration{
    {"detect-faces", "faces per frame of an image or video (Haar cascade): x,y,width,height boxes", detectFaces}};

}  // namespace
}  // namespace eiha::cli
