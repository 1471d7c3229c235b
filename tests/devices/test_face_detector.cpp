// Haar and LBP frontal-face detection and region-of-interest tracking on real images
// and video (OpenCV sample data).

#include <gtest/gtest.h>

#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "devices/face_detector.h"

using eiha::devices::FaceDetector;
using eiha::devices::FaceDetectorConfig;
using eiha::devices::FaceTracker;
using eiha::devices::FaceTrackingConfig;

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

TEST(FaceDetector, MaxSizeDropsTheLargerFalsePositiveInMessi5) {
  // With the defaults messi5.jpg gives the face (about 40 px) and a false positive of about
  // 80 px above it (docs/devices.md); a 60 px ceiling keeps the face only.
  const cv::Mat image = cv::imread(kDataDir + "/faces/messi5.jpg");
  FaceDetectorConfig config;
  config.maxSize_px = 60;
  const auto faces = FaceDetector(config).detect(image);
  ASSERT_FALSE(faces.empty());
  for (const auto& box : faces) EXPECT_LE(box.width, 60);
  EXPECT_TRUE(faces.front().contains({242, 111}));
}

TEST(FaceDetector, RejectsAMaxSizeBelowTheMinSize) {
  FaceDetectorConfig config;
  config.minSize_px = 40;
  config.maxSize_px = 20;
  EXPECT_THROW(FaceDetector{config}, std::invalid_argument);
}

TEST(FaceDetector, LbpCascadeFindsTheFaceTheHaarCascadeFindsInAMegamindFrame) {
  // The two cascades were trained independently; in frame 1 of Megamind.avi the Haar
  // cascade finds Megamind's face (about 160 px); the LBP cascade must box the same face.
  // Its boxes are tighter (eyes to mouth), so the criterion is containment, not equal size.
  cv::VideoCapture capture(kDataDir + "/video/Megamind.avi");
  cv::Mat frame;
  ASSERT_TRUE(capture.read(frame) && capture.read(frame));
  FaceDetectorConfig config;
  config.cascadePath = eiha::devices::faceCascadePath("lbp");
  EXPECT_NE(config.cascadePath.find("lbpcascades/lbpcascade_frontalface"), std::string::npos);
  const auto lbp = FaceDetector(config).detect(frame);
  const auto haar = FaceDetector().detect(frame);
  ASSERT_FALSE(haar.empty());
  ASSERT_GE(haar.front().width, 120);
  ASSERT_FALSE(lbp.empty());
  const cv::Rect& box = lbp.front();
  EXPECT_TRUE(haar.front().contains({box.x + box.width / 2, box.y + box.height / 2})) << box << " vs " << haar.front();
  EXPECT_GE(double((box & haar.front()).area()) / box.area(), 0.9) << box << " vs " << haar.front();
  EXPECT_GE(box.width, haar.front().width / 2);
}

namespace {
/// The tracking tests use 4 neighbours: messi5.jpg then gives the face alone (226,94,38,38).
FaceDetectorConfig messiConfig() {
  FaceDetectorConfig config;
  config.minNeighbours = 4;
  return config;
}
FaceTrackingConfig trackingEvery(int frames) {
  FaceTrackingConfig tracking;
  tracking.enabled = true;
  tracking.fullSearchEvery_frames = frames;
  return tracking;
}
const cv::Point kMessiFace(242, 111);  // by eye, see FindsMessisFaceInMessi5
}  // namespace

TEST(FaceTracker, SearchesTheWholeImageFirstThenTheRegionAroundTheFace) {
  const cv::Mat image = cv::imread(kDataDir + "/faces/messi5.jpg");
  FaceTracker tracker(messiConfig(), trackingEvery(10));
  EXPECT_EQ(tracker.lastSearch(), FaceTracker::Search::None);
  const auto first = tracker.detect(image);
  EXPECT_EQ(tracker.lastSearch(), FaceTracker::Search::WholeImage);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_TRUE(first.front().contains(kMessiFace));
  const auto second = tracker.detect(image);
  EXPECT_EQ(tracker.lastSearch(), FaceTracker::Search::Region);
  ASSERT_EQ(second.size(), 1u);
  // Found in the region, reported in whole-image pixels: the same face as the whole-image search.
  EXPECT_TRUE(second.front().contains(kMessiFace));
  const double overlap = (first.front() & second.front()).area();
  EXPECT_GE(overlap / (first.front() | second.front()).area(), 0.7) << first.front() << " vs " << second.front();
  EXPECT_EQ(tracker.regionSearches(), 1);
  EXPECT_EQ(tracker.wholeImageSearches(), 1);
}

TEST(FaceTracker, FallsBackToTheWholeImageWhenTheFaceLeavesTheRegion) {
  const cv::Mat image = cv::imread(kDataDir + "/faces/messi5.jpg");
  cv::Mat mirrored;
  cv::flip(image, mirrored, 1);  // the face moves to x = 547 - 242 = 305, outside the region (207..283)
  FaceTracker tracker(messiConfig(), trackingEvery(10));
  tracker.detect(image);
  tracker.detect(image);
  ASSERT_EQ(tracker.lastSearch(), FaceTracker::Search::Region);
  const auto moved = tracker.detect(mirrored);
  EXPECT_EQ(tracker.lastSearch(), FaceTracker::Search::WholeImage);
  EXPECT_EQ(tracker.regionSearches(), 2);  // the region was tried and held no face
  EXPECT_EQ(tracker.wholeImageSearches(), 2);
  ASSERT_FALSE(moved.empty());
  EXPECT_TRUE(moved.front().contains({547 - kMessiFace.x, kMessiFace.y})) << moved.front();
  // Tracking goes on at the new place.
  EXPECT_FALSE(tracker.detect(mirrored).empty());
  EXPECT_EQ(tracker.lastSearch(), FaceTracker::Search::Region);
}

TEST(FaceTracker, AFaceGoneForAnImageIsSearchedWholeAgain) {
  const cv::Mat image = cv::imread(kDataDir + "/faces/messi5.jpg");
  const cv::Mat blank(image.size(), image.type(), cv::Scalar(90, 120, 200));
  FaceTracker tracker(messiConfig(), trackingEvery(0));  // whole image on loss only
  tracker.detect(image);
  EXPECT_TRUE(tracker.detect(blank).empty());
  EXPECT_EQ(tracker.lastSearch(), FaceTracker::Search::WholeImage);
  EXPECT_TRUE(tracker.detect(blank).empty());
  EXPECT_EQ(tracker.lastSearch(), FaceTracker::Search::WholeImage);  // no last face: no region
  EXPECT_EQ(tracker.regionSearches(), 1);
  EXPECT_FALSE(tracker.detect(image).empty());
  EXPECT_EQ(tracker.wholeImageSearches(), 4);
}

TEST(FaceTracker, SearchesTheWholeImageEveryNthImage) {
  const cv::Mat image = cv::imread(kDataDir + "/faces/messi5.jpg");
  FaceTracker tracker(messiConfig(), trackingEvery(3));
  std::string searches;
  for (int i = 0; i < 7; ++i) {
    tracker.detect(image);
    searches += tracker.lastSearch() == FaceTracker::Search::WholeImage ? 'W' : 'R';
  }
  EXPECT_EQ(searches, "WRRWRRW");
}

TEST(FaceTracker, DisabledTrackingSearchesEveryImageWholeLikeTheDetector) {
  const cv::Mat image = cv::imread(kDataDir + "/faces/messi5.jpg");
  FaceTracker tracker;  // tracking off by default
  const FaceDetector detector;
  for (int i = 0; i < 3; ++i) {
    const auto tracked = tracker.detect(image);
    EXPECT_EQ(tracker.lastSearch(), FaceTracker::Search::WholeImage);
    EXPECT_EQ(tracked, detector.detect(image));
  }
  EXPECT_EQ(tracker.regionSearches(), 0);
}

TEST(FaceTracker, RejectsBadTrackingSettings) {
  FaceTrackingConfig tracking = trackingEvery(10);
  tracking.sizeRatio = 1.0;
  EXPECT_THROW(FaceTracker({}, tracking), std::invalid_argument);
  tracking = trackingEvery(-1);
  EXPECT_THROW(FaceTracker({}, tracking), std::invalid_argument);
  tracking = trackingEvery(10);
  tracking.margin = -0.1;
  EXPECT_THROW(FaceTracker({}, tracking), std::invalid_argument);
}

TEST(FaceTracker, FastSettingsFindAFaceInAtLeast95PercentOfMegamindFramesAt320x240) {
  cv::VideoCapture capture(kDataDir + "/video/Megamind.avi");
  ASSERT_TRUE(capture.isOpened());
  FaceTracker tracker(eiha::devices::fastFaceDetectorConfig(), trackingEvery(10));
  int frames = 0, framesWithFace = 0;
  cv::Mat frame, small;
  while (capture.read(frame)) {
    cv::resize(frame, small, {320, 240}, 0, 0, cv::INTER_AREA);
    ++frames;
    if (!tracker.detect(small).empty()) ++framesWithFace;
  }
  ASSERT_EQ(frames, 270);
  EXPECT_GE(framesWithFace, static_cast<int>(0.95 * frames)) << framesWithFace << " of " << frames;
  // The region replaced most whole-frame searches: at most one in 10 periodic, plus losses.
  EXPECT_LT(tracker.wholeImageSearches(), frames / 4);
}
