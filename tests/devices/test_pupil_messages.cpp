// Pupil msgpack decoding/encoding and the gaze-on-face attention rule.

#include <gtest/gtest.h>

#include <msgpack.hpp>

#include "devices/gaze_attention.h"
#include "devices/pupil_messages.h"

using namespace eiha::devices;

namespace {
/// Packs a map built by `fill` with `entries` key/value pairs.
template <typename Fill>
std::string packMap(uint32_t entries, Fill fill) {
  msgpack::sbuffer buffer;
  msgpack::packer<msgpack::sbuffer> packer(buffer);
  packer.pack_map(entries);
  fill(packer);
  return std::string(buffer.data(), buffer.size());
}
}  // namespace

TEST(PupilMessages, GazeRoundTripsThroughMsgpack) {
  const GazeDatum sent{"gaze.3d.01.", 0.25, 0.75, 0.93, 12345.678};
  const std::string bytes = encodeGazeDatum(sent);
  const auto decoded = decodeGazeDatum(sent.topic, bytes.data(), bytes.size());
  ASSERT_TRUE(decoded.value) << decoded.reason;
  EXPECT_DOUBLE_EQ(decoded.value->normX, 0.25);
  EXPECT_DOUBLE_EQ(decoded.value->normY, 0.75);
  EXPECT_DOUBLE_EQ(decoded.value->confidence, 0.93);
  EXPECT_DOUBLE_EQ(decoded.value->timestamp_s, 12345.678);
}

TEST(PupilMessages, GazeWithIntegerNumbersAndExtraKeysIsAccepted) {
  // Python's msgpack packs 1 and 0 as integers; Pupil adds base_data, gaze_point_3d...
  const std::string bytes = packMap(4, [](auto& p) {
    p.pack(std::string("norm_pos"));
    p.pack_array(2);
    p.pack(1);
    p.pack(0);
    p.pack(std::string("confidence"));
    p.pack(1);
    p.pack(std::string("timestamp"));
    p.pack(99.5);
    p.pack(std::string("base_data"));
    p.pack_array(0);
  });
  const auto decoded = decodeGazeDatum("gaze.2d.0.", bytes.data(), bytes.size());
  ASSERT_TRUE(decoded.value) << decoded.reason;
  EXPECT_EQ(decoded.value->normX, 1.0);
  EXPECT_EQ(decoded.value->normY, 0.0);
}

TEST(PupilMessages, MalformedGazeIsRejectedWithItsKind) {
  const std::string good = encodeGazeDatum({"gaze.3d.01.", 0.5, 0.5, 0.9, 1.0});
  const std::string truncated = good.substr(0, good.size() / 2);
  EXPECT_EQ(decodeGazeDatum("gaze.", truncated.data(), truncated.size()).error, PupilMessageError::Truncated);
  EXPECT_EQ(decodeGazeDatum("gaze.", "", 0).error, PupilMessageError::Truncated);

  msgpack::sbuffer array;
  msgpack::pack(array, std::vector<int>{1, 2, 3});
  EXPECT_EQ(decodeGazeDatum("gaze.", array.data(), array.size()).error, PupilMessageError::NotAMap);

  const std::string noConfidence = packMap(2, [](auto& p) {
    p.pack(std::string("norm_pos"));
    p.pack(std::vector<double>{0.1, 0.2});
    p.pack(std::string("timestamp"));
    p.pack(1.0);
  });
  const auto missing = decodeGazeDatum("gaze.", noConfidence.data(), noConfidence.size());
  EXPECT_EQ(missing.error, PupilMessageError::MissingKey);
  EXPECT_NE(missing.reason.find("confidence"), std::string::npos);

  const std::string normPosString = packMap(3, [](auto& p) {
    p.pack(std::string("norm_pos"));
    p.pack(std::string("left"));
    p.pack(std::string("confidence"));
    p.pack(0.9);
    p.pack(std::string("timestamp"));
    p.pack(1.0);
  });
  EXPECT_EQ(decodeGazeDatum("gaze.", normPosString.data(), normPosString.size()).error, PupilMessageError::WrongType);

  const std::string confidenceString = packMap(3, [](auto& p) {
    p.pack(std::string("norm_pos"));
    p.pack(std::vector<double>{0.1, 0.2});
    p.pack(std::string("confidence"));
    p.pack(std::string("high"));
    p.pack(std::string("timestamp"));
    p.pack(1.0);
  });
  EXPECT_EQ(decodeGazeDatum("gaze.", confidenceString.data(), confidenceString.size()).error,
            PupilMessageError::WrongType);
}

TEST(PupilMessages, SceneFrameHeaderAndRawImagesDecode) {
  const std::string header = encodeSceneFrameDatum({4, 2, 7, 3.5, "bgr"});
  const auto datum = decodeSceneFrameDatum(header.data(), header.size());
  ASSERT_TRUE(datum.value) << datum.reason;
  EXPECT_EQ(datum.value->width, 4);
  EXPECT_EQ(datum.value->height, 2);
  EXPECT_EQ(datum.value->index, 7);
  EXPECT_EQ(datum.value->format, "bgr");
  const std::string pixels(4 * 2 * 3, '\x10');
  const auto image = decodeSceneImage(*datum.value, pixels.data(), pixels.size());
  ASSERT_TRUE(image.value);
  EXPECT_EQ(image.value->cols, 4);
  EXPECT_EQ(image.value->at<cv::Vec3b>(1, 3)[2], 0x10);
  // Size mismatch and unknown formats are rejected.
  EXPECT_EQ(decodeSceneImage(*datum.value, pixels.data(), pixels.size() - 1).error, PupilMessageError::BadImage);
  SceneFrameDatum yuv = *datum.value;
  yuv.format = "yuv";
  EXPECT_EQ(decodeSceneImage(yuv, pixels.data(), pixels.size()).error, PupilMessageError::Unsupported);
  SceneFrameDatum jpeg = *datum.value;
  jpeg.format = "jpeg";
  EXPECT_EQ(decodeSceneImage(jpeg, pixels.data(), pixels.size()).error, PupilMessageError::BadImage);
}

TEST(PupilMessages, AnnotationCarriesLabelAndPupilTime) {
  const std::string bytes = encodeAnnotation("trial_start", 4321.25, 0.0);
  const auto annotation = decodeAnnotation(bytes.data(), bytes.size());
  ASSERT_TRUE(annotation);
  EXPECT_EQ(annotation->label, "trial_start");
  EXPECT_DOUBLE_EQ(annotation->timestamp_s, 4321.25);
  // And it is the map Pupil expects: topic "annotation" among 4 keys.
  const auto handle = msgpack::unpack(bytes.data(), bytes.size());
  const auto map = handle.get().as<std::map<std::string, msgpack::object>>();
  EXPECT_EQ(map.at("topic").as<std::string>(), "annotation");
  EXPECT_EQ(map.size(), 4u);
}

TEST(GazeAttention, NormPosHasItsOriginAtTheBottomLeft) {
  // 320x240 scene: norm (0.25, 0.75) -> x = 80, y = (1 - 0.75) * 240 = 60.
  const cv::Point2d pixel = gazeToPixel(0.25, 0.75, {320, 240});
  EXPECT_DOUBLE_EQ(pixel.x, 80.0);
  EXPECT_DOUBLE_EQ(pixel.y, 60.0);
}

TEST(GazeAttention, InsideTheFaceBoxIsAttention) {
  const std::vector<cv::Rect> faces{{100, 50, 40, 60}};  // x 100..139, y 50..109
  // (0.4, 0.6) -> (128, 96): inside.
  EXPECT_TRUE(gazeOnFace(0.4, 0.6, {320, 240}, faces));
  // (0.4, 0.3) -> (128, 168): below the box. With a top-left origin it would be
  // y = 72, inside: this catches a flipped axis.
  EXPECT_FALSE(gazeOnFace(0.4, 0.3, {320, 240}, faces));
  // (0.2, 0.6) -> (64, 96): left of the box.
  EXPECT_FALSE(gazeOnFace(0.2, 0.6, {320, 240}, faces));
  // No face: no attention.
  EXPECT_FALSE(gazeOnFace(0.4, 0.6, {320, 240}, {}));
  // Edges: x = 100 is inside, x = 140 is outside (0.4375 * 320 = 140).
  EXPECT_TRUE(gazeOnFace(100.0 / 320.0, 0.6, {320, 240}, faces));
  EXPECT_FALSE(gazeOnFace(0.4375, 0.6, {320, 240}, faces));
}
