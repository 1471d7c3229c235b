// The YARP eye camera: the Image layout (shared/reference/YARP.md §6) worked out by hand,
// row padding, and the image port streamed by the in-test peer on 127.0.0.1.

#include <gtest/gtest.h>

#include "core/sensor_layout.h"
#include "devices/yarp/yarp_camera.h"
#include "tests/devices/support_wait.h"
#include "tests/devices/support_yarp_peer.h"

using namespace eiha::devices;
using namespace eiha::devices::yarp;
using namespace eiha::devices::testing;

namespace {

std::string bytes(std::initializer_list<int> values) {
  std::string out;
  for (int v : values) out += static_cast<char>(v);
  return out;
}

// A 5 x 2 RGB image, quantum 8: a row is 5 * 3 = 15 bytes, padded to 16; imgSize 32.
// Pixel (x, y) = R x, G y, B x + y; the padding byte is EE.
const std::string kImage5x2 = bytes({
    0x00, 0x01, 0x00, 0x00, 0x04, 0x00, 0x00, 0x00,  // 0: list (256), 4 items
    0x09, 0x00, 0x00, 0x00, 0x6D, 0x61, 0x74, 0x00,  // 8: vocab [mat]
    0x09, 0x00, 0x00, 0x00, 0x72, 0x67, 0x62, 0x00,  // 16: vocab rgb = 0x626772
    0x01, 0x01, 0x00, 0x00, 0x05, 0x00, 0x00, 0x00,  // 24: int32 list (257), 5 items
    0x03, 0x00, 0x00, 0x00, 0x20, 0x00, 0x00, 0x00,  // 32: depth 3, 36: imgSize 32
    0x08, 0x00, 0x01, 0x00,                          // 40: quantum 8, 3.x flag 1 in the high 16 bits
    0x05, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00,  // 44: width 5, 48: height 2
    0x0C, 0x00, 0x00, 0x00, 0x20, 0x00, 0x00, 0x00,  // 52: blob, 32 bytes
    0,    0,    0,    1,    0,    1,    2,    0,    2, 3, 0, 3, 4, 0, 4, 0xEE,  // row 0
    0,    1,    1,    1,    1,    2,    2,    1,    3, 3, 1, 4, 4, 1, 5, 0xEE,  // row 1
});

}  // namespace

TEST(YarpImage, ThePeersImageIsTheLayoutWorkedOutByHand) {
  EXPECT_EQ(PeerCamera::imageBytes(5, 2, 8, false), kImage5x2);
}

TEST(YarpImage, DecodesRgbRowsWithPaddingIntoBgr) {
  const cv::Mat image = decodeYarpImage(kImage5x2, YarpDialect::V3, "test image");
  ASSERT_EQ(image.cols, 5);
  ASSERT_EQ(image.rows, 2);
  ASSERT_EQ(image.type(), CV_8UC3);
  EXPECT_EQ(image.at<cv::Vec3b>(1, 4), cv::Vec3b(5, 1, 4));  // (x 4, y 1): B = 5, G = 1, R = 4
  EXPECT_EQ(image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(image.at<cv::Vec3b>(1, 0), cv::Vec3b(1, 1, 0));  // the padding byte was skipped
}

TEST(YarpImage, A321PixelRowIsPaddedTo968Bytes) {
  const std::string image = PeerCamera::imageBytes(321, 2, 8, false);
  EXPECT_EQ(image.size(), 60u + 968u * 2u);
  const cv::Mat decoded = decodeYarpImage(image, YarpDialect::V3, "321 px");
  EXPECT_EQ(decoded.at<cv::Vec3b>(1, 320), cv::Vec3b((320 + 1) & 255, 1, 320 & 255));
}

TEST(YarpImage, SizesThatDoNotAddUpAreMalformed) {
  std::string wrong = kImage5x2;
  wrong[44] = 0x06;  // width 6 would need 18 -> 24 bytes per row
  try {
    decodeYarpImage(wrong, YarpDialect::V3, "image from /icub/cam/left");
    FAIL() << "no error";
  } catch (const YarpError& error) {
    EXPECT_EQ(error.kind(), YarpError::Kind::Malformed);
    EXPECT_NE(std::string(error.what()).find("/icub/cam/left"), std::string::npos) << error.what();
  }
  EXPECT_THROW(decodeYarpImage(std::string_view(kImage5x2).substr(0, 70), YarpDialect::V3, "cut"), YarpError);
}

TEST(YarpCamera, StreamsThePortIntoTheEightByEightImage) {
  PeerNameServer names;
  PeerCamera peer(names, 321, 240, 8);
  YarpCameraConfig config;
  config.nameServer = {"127.0.0.1", names.port()};
  config.ownName = "/eiha/test/cam:i";
  const SessionClock clock;
  YarpCamera camera(config);
  camera.start(clock);
  ASSERT_TRUE(waitForState(camera, DeviceState::Live)) << camera.lastReason();
  ASSERT_TRUE(waitUntil([&] { return !camera.latestFrame().image.empty(); }, 5000));
  const CameraFrame frame = camera.latestFrame();
  EXPECT_EQ(frame.image.cols, 321);
  EXPECT_EQ(frame.image.rows, 240);
  EXPECT_EQ(frame.image.at<cv::Vec3b>(100, 200), cv::Vec3b(static_cast<uchar>(300 & 255), 100, 200));
  EXPECT_EQ(names.registered(), std::vector<std::string>{"/eiha/test/cam:i"});
  const auto layout = eiha::core::SensorLayout::paperDefault();
  eiha::core::SensorimotorFrame values;
  values.values.assign(layout.size(), -1.0);
  std::vector<eiha::core::TrialEvent> events;
  camera.sample(0, layout, values, events);
  EXPECT_EQ(values.values[layout.require("face_detected")], 0.0);  // a colour gradient has no face
  // The 8x8 image is published from the decoded frame (intensity_grid has its own tests).
  EXPECT_DOUBLE_EQ(values.values[layout.require("image_63")], frame.grid[63]);
  EXPECT_GT(frame.grid[63], frame.grid[0]);  // the gradient is darkest at the top left
  EXPECT_TRUE(std::any_of(events.begin(), events.end(), [](const auto& e) { return e.kind == "face_lost"; }));
  std::vector<SourceImage> images;
  camera.takeImages(images);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images[0].kind, "robot_camera");
}

TEST(YarpCamera, AnUnknownPortOrAVanishedPeerIsLost) {
  PeerNameServer names;
  YarpCameraConfig config;
  config.nameServer = {"127.0.0.1", names.port()};
  config.port = "/icub/cam/right";
  const SessionClock clock;
  {
    YarpCamera camera(config);
    camera.start(clock);
    ASSERT_TRUE(waitForState(camera, DeviceState::Lost, 5000));
    EXPECT_NE(camera.lastReason().find("/icub/cam/right"), std::string::npos) << camera.lastReason();
  }
  PeerCamera peer(names, 32, 24, 8, false, "/icub/cam/right");
  YarpCamera camera(config);
  camera.start(clock);
  ASSERT_TRUE(waitForState(camera, DeviceState::Live)) << camera.lastReason();
  peer.shutdown();
  ASSERT_TRUE(waitForState(camera, DeviceState::Lost, 5000));
}
