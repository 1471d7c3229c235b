// Haar frontal-face detection on real images and video (OpenCV sample data).

#include <gtest/gtest.h>

#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "devices/face_detector.h"

using eiha::devices::FaceDetector;
using eiha::devices::FaceDetectorConfig;

namespace {
const std::string kDataDir = EIHA_TEST_DATA_DIR;
}

TEST(FaceDetector, FindsMessisFaceInMessi5) {
  const cv::Mat image = cv::imread(kDataDir + "/faces/messi5.jpg");
  ASSERT_FALSE(image.empty());
  ASSERT_EQ(image.cols, 548);
  FaceDetector detector;
  const auto faces = detector.detect(image);
  // By eye (image viewed with a pixel grid), Messi's face spans roughly
  // x = 222..262, y = 92..130: centre about (242, 111), side about 40 px.
  const cv::Point faceCentre(242, 111);
  bool found = false;
  for (const auto& box : faces) {
    if (box.contains(faceCentre) && box.width >= 25 && box.width <= 70) found = true;
  }
  EXPECT_TRUE(found) << faces.size() << " boxes, none on the face";
}

TEST(FaceDetector, FindsNoFaceInAUniformImage) {
  FaceDetector detector;
  EXPECT_TRUE(detector.detect(cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 120, 200))).empty());
  EXPECT_TRUE(detector.detect(cv::Mat()).empty());
}

TEST(FaceDetector, FindsAFaceInAtLeast95PercentOfMegamindFrames) {
  cv::VideoCapture capture(kDataDir + "/video/Megamind.avi");
  ASSERT_TRUE(capture.isOpened());
  FaceDetector detector;
  int frames = 0;
  int framesWithFace = 0;
  cv::Mat frame;
  while (capture.read(frame)) {
    ++frames;
    if (!detector.detect(frame).empty()) ++framesWithFace;
  }
  EXPECT_EQ(frames, 270);  // the clip's frame count (data README)
  EXPECT_GE(framesWithFace, static_cast<int>(0.95 * frames)) << framesWithFace << " of " << frames;
}

TEST(FaceDetector, MissingCascadeThrowsNamingTheFile) {
  FaceDetectorConfig config;
  config.cascadePath = "/nonexistent/cascade.xml";
  try {
    FaceDetector detector(config);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/cascade.xml"), std::string::npos);
  }
}

TEST(FaceDetector, RejectsAScaleFactorOfOne) {
  FaceDetectorConfig config;
  config.scaleFactor = 1.0;
  EXPECT_THROW(FaceDetector{config}, std::invalid_argument);
}

TEST(FaceDetector, MinSizeAboveTheFaceSizeSuppressesIt) {
  // Messi's face is about 40 px wide; with min size 150 px nothing that small may be returned.
  const cv::Mat image = cv::imread(kDataDir + "/faces/messi5.jpg");
  FaceDetectorConfig config;
  config.minSize_px = 150;
  FaceDetector detector(config);
  for (const auto& box : detector.detect(image)) EXPECT_GE(box.width, 150);
}
