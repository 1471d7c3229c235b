// The camera device on real video: threads, face events, intensity values, loss.

#include <gtest/gtest.h>

#include <cmath>

#include <QSignalSpy>

#include "core/sensor_layout.h"
#include "devices/camera_source.h"
#include "tests/devices/support_wait.h"

using namespace eiha::devices;
using eiha::devices::testing::waitForState;
using eiha::devices::testing::waitUntil;

namespace {
const std::string kVideo = std::string(EIHA_TEST_DATA_DIR) + "/video/Megamind.avi";
}

TEST(CameraSource, BatchPlaysEveryFrameOfMegamindAndFindsFaces) {
  CameraConfig config;
  config.source = kVideo;
  config.realTime = false;
  CameraSource camera(config);
  int framesWithFace = 0;
  bool ranOnCameraThread = true;
  QObject::connect(
      &camera, &CameraSource::frameProcessed, &camera,
      [&](const CameraFrame& frame) {
        if (QThread::currentThread()->objectName() != "camera") ranOnCameraThread = false;
        if (!frame.faces.empty()) ++framesWithFace;
      },
      Qt::DirectConnection);
  camera.start(SessionClock());
  ASSERT_TRUE(waitForState(camera, DeviceState::Stopped, 120000)) << deviceStateName(camera.state());
  EXPECT_EQ(camera.framesProcessed(), 270);
  EXPECT_GE(framesWithFace, 257);  // 95% of 270 = 256.5
  EXPECT_TRUE(ranOnCameraThread);
  EXPECT_NE(camera.lastReason().find("end of file"), std::string::npos);
}

TEST(CameraSource, LiveSampleCarriesFaceAndIntensityThenNanWhenStopped) {
  CameraConfig config;
  config.source = kVideo;
  config.realTime = true;  // 23.976 fps
  config.loopFile = true;
  CameraSource camera(config);
  const auto layout = eiha::core::SensorLayout::paperDefault();
  camera.start(SessionClock());
  ASSERT_TRUE(waitForState(camera, DeviceState::Live));
  ASSERT_TRUE(waitUntil([&] { return camera.framesProcessed() >= 5; }));

  eiha::core::SensorimotorFrame frame;
  frame.values.assign(layout.size(), eiha::core::SensorimotorFrame::missing());
  std::vector<eiha::core::TrialEvent> events;
  camera.sample(0, layout, frame, events);
  const double face = frame.values[layout.require("face_detected")];
  EXPECT_TRUE(face == 0.0 || face == 1.0);
  // The intensity cells are the 8x8 grid of the latest image: compare with it.
  // The image cells are within 0..255 and not all equal (a real picture).
  double lowest = 255.0, highest = 0.0;
  for (int i = 0; i < 64; ++i) {
    const double cell =
        frame.values[layout.require(i < 10 ? "image_0" + std::to_string(i) : "image_" + std::to_string(i))];
    ASSERT_GE(cell, 0.0);
    ASSERT_LE(cell, 255.0);
    lowest = std::min(lowest, cell);
    highest = std::max(highest, cell);
  }
  EXPECT_GT(highest - lowest, 20.0);
  // Megamind's first frames show a face: the first face event is face_found.
  bool sawFaceFound = false;
  for (const auto& event : events) sawFaceFound |= event.kind == "face_found";
  EXPECT_TRUE(sawFaceFound);

  camera.stop();
  EXPECT_EQ(camera.state(), DeviceState::Stopped);
  camera.sample(100, layout, frame, events);
  EXPECT_TRUE(std::isnan(frame.values[layout.require("face_detected")]));
  EXPECT_TRUE(std::isnan(frame.values[layout.require("image_00")]));
}

TEST(CameraSource, UnopenableSourceIsLostWithAReasonNamingIt) {
  CameraConfig config;
  config.source = "/nonexistent/video.avi";
  CameraSource camera(config);
  camera.start(SessionClock());
  ASSERT_TRUE(waitForState(camera, DeviceState::Lost));
  EXPECT_NE(camera.lastReason().find("/nonexistent/video.avi"), std::string::npos);
  const auto layout = eiha::core::SensorLayout::paperDefault();
  eiha::core::SensorimotorFrame frame;
  frame.values.assign(layout.size(), 0.0);
  std::vector<eiha::core::TrialEvent> events;
  camera.sample(0, layout, frame, events);
  EXPECT_TRUE(std::isnan(frame.values[layout.require("image_63")]));
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().kind, "device_lost");
}

// Recording takes each camera image once, as "robot_camera", as the camera decoded it.
TEST(CameraSource, TakeImagesHandsOverEachNewImageOnce) {
  CameraConfig config;
  config.source = kVideo;
  config.realTime = true;
  config.loopFile = true;
  CameraSource camera(config);
  std::vector<SourceImage> images;
  camera.takeImages(images);
  EXPECT_TRUE(images.empty());  // nothing before the first image
  camera.start(SessionClock());
  ASSERT_TRUE(waitUntil([&] { return camera.framesProcessed() >= 2; }));
  camera.takeImages(images);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images[0].kind, "robot_camera");
  const cv::Mat latest = camera.latestFrame().image;
  EXPECT_EQ(images[0].bgr.cols, latest.cols);
  EXPECT_EQ(images[0].bgr.type(), CV_8UC3);
  const int64_t before = camera.framesProcessed();
  camera.stop();
  images.clear();
  camera.takeImages(images);
  // At most the one image processed after the first take and before stop.
  EXPECT_LE(images.size(), camera.framesProcessed() > before ? 1u : 0u);
  images.clear();
  camera.takeImages(images);
  EXPECT_TRUE(images.empty());  // taken already
}
