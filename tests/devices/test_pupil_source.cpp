// The Pupil client against an in-test Pupil Capture peer on loopback (real ZeroMQ sockets).

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgcodecs.hpp>

#include "core/sensor_layout.h"
#include "devices/device_manager.h"
#include "devices/pupil_source.h"
#include "tests/devices/support_pupil_peer.h"
#include "tests/devices/support_wait.h"

using namespace eiha::devices;
using eiha::devices::testing::PupilPeer;
using eiha::devices::testing::waitForState;
using eiha::devices::testing::waitUntil;

namespace {

PupilConfig configFor(const PupilPeer& peer) {
  PupilConfig config;
  config.remotePort = peer.remotePort();
  config.requestTimeout_ms = 300;
  config.silenceBeforePing_ms = 300;
  config.faceDetectionInterval_ms = 0;
  config.gazeEventInterval_ms = 0;
  config.gazeStaleAfter_ms = 100000;
  return config;
}

double sampleAttention(PupilSource& source, std::vector<eiha::core::TrialEvent>* events = nullptr) {
  static const auto layout = eiha::core::SensorLayout::paperDefault();
  eiha::core::SensorimotorFrame frame;
  frame.values.assign(layout.size(), 0.0);
  std::vector<eiha::core::TrialEvent> local;
  source.sample(0, layout, frame, events ? *events : local);
  return frame.values[layout.require("attention")];
}

// messi5.jpg (548x342): by eye the face spans x 222..262, y 92..130 (see test_face_detector).
const cv::Point kFaceCentre(242, 111);
double normX(int x) { return x / 548.0; }
double normY(int y) { return 1.0 - y / 342.0; }  // bottom-left origin

}  // namespace

TEST(PupilSource, ConnectsAsksPortsAndSyncsTheClock) {
  PupilPeer peer;
  const SessionClock clock;
  PupilSource source(configFor(peer));
  source.start(clock);
  ASSERT_TRUE(waitForState(source, DeviceState::Live)) << source.lastReason();
  const auto requests = peer.requests();
  EXPECT_NE(std::find(requests.begin(), requests.end(), "SUB_PORT"), requests.end());
  EXPECT_NE(std::find(requests.begin(), requests.end(), "PUB_PORT"), requests.end());
  EXPECT_NE(std::find(requests.begin(), requests.end(), "t"), requests.end());
  EXPECT_NE(std::find(requests.begin(), requests.end(), "notify.start_plugin"), requests.end());
  // Peer time = steady seconds + 1000; session time = steady seconds - origin.
  // So offset = origin (steady seconds) + 1000, up to the round trip on loopback.
  const double expected =
      std::chrono::duration<double>(clock.origin().time_since_epoch()).count() + PupilPeer::kEpochOffset_s;
  ASSERT_TRUE(source.clockOffset_s());
  EXPECT_NEAR(*source.clockOffset_s(), expected, 0.05);
  // No gaze yet: attention is missing.
  EXPECT_TRUE(std::isnan(sampleAttention(source)));
}

TEST(PupilSource, AttentionIsOneOnTheFaceAndZeroElsewhere) {
  PupilPeer peer;
  PupilSource source(configFor(peer));
  source.start(SessionClock());
  ASSERT_TRUE(waitForState(source, DeviceState::Live));
  const cv::Mat scene = cv::imread(std::string(EIHA_TEST_DATA_DIR) + "/faces/messi5.jpg");
  ASSERT_FALSE(scene.empty());
  // PUB/SUB joins asynchronously: publish until the client has seen a scene frame.
  ASSERT_TRUE(waitUntil([&] {
    peer.publishScene(scene, 1);
    return source.stats().sceneFrames > 0;
  }));
  const uint64_t gazeBefore = source.stats().gaze;
  peer.publishGaze(normX(kFaceCentre.x), normY(kFaceCentre.y), 0.95);
  ASSERT_TRUE(waitUntil([&] { return source.stats().gaze > gazeBefore; }));
  std::vector<eiha::core::TrialEvent> events;
  EXPECT_EQ(sampleAttention(source, &events), 1.0);
  bool sawGaze = false;
  for (const auto& event : events) sawGaze |= event.kind == "gaze" && std::abs(event.value - normX(242)) < 1e-6;
  EXPECT_TRUE(sawGaze) << events.size() << " events, first " << (events.empty() ? "" : events.front().detail);

  // Bottom-right corner of the scene: far from any face.
  peer.publishGaze(0.95, 0.05, 0.95);
  ASSERT_TRUE(waitUntil([&] { return source.stats().gaze > gazeBefore + 1; }));
  EXPECT_EQ(sampleAttention(source), 0.0);

  // Low confidence gaze on the face is ignored: attention stays 0.
  const uint64_t lowBefore = source.stats().lowConfidence;
  peer.publishGaze(normX(kFaceCentre.x), normY(kFaceCentre.y), 0.3);
  ASSERT_TRUE(waitUntil([&] { return source.stats().lowConfidence > lowBefore; }));
  EXPECT_EQ(sampleAttention(source), 0.0);
}

TEST(PupilSource, SendsTrialMarkersAsAnnotations) {
  PupilPeer peer;
  PupilSource source(configFor(peer));
  source.start(SessionClock());
  ASSERT_TRUE(waitForState(source, DeviceState::Live));
  // The annotation PUB joins asynchronously too: resend until one arrives.
  ASSERT_TRUE(waitUntil([&] {
    source.sendAnnotation("trial_start");
    return !peer.annotations().empty();
  }));
  const auto annotation = peer.annotations().front();
  EXPECT_EQ(annotation.label, "trial_start");
  // Stamped in Pupil time: close to the peer's own clock now.
  EXPECT_NEAR(annotation.timestamp_s, PupilPeer::pupilTime(), 0.5);
}

TEST(PupilSource, MalformedTrafficIsCountedAndDropped) {
  PupilPeer peer;
  PupilConfig config = configFor(peer);
  config.maxPayloadBytes = 64 * 1024;
  PupilSource source(config);
  source.start(SessionClock());
  ASSERT_TRUE(waitForState(source, DeviceState::Live));
  ASSERT_TRUE(waitUntil([&] {
    peer.publishGaze(0.5, 0.5, 0.9);
    return source.stats().gaze > 0;
  }));
  const std::string good = encodeGazeDatum({"gaze.3d.01.", 0.5, 0.5, 0.9, PupilPeer::pupilTime()});
  peer.publish({"gaze.3d.01.", good.substr(0, good.size() - 5)});                                // truncated
  peer.publish({"gaze.3d.01.", std::string("\x93\x01\x02\x03", 4)});                             // an array, not a map
  peer.publish({"gaze.3d.01.", encodeSceneFrameDatum({1, 1, 0, 0, "bgr"})});                     // no norm_pos
  peer.publish({"gaze.3d.01.", std::string(100 * 1024, '\x01')});                                // oversized
  peer.publish({"gaze.3d.01."});                                                                 // no payload
  peer.publish({"frame.world", encodeSceneFrameDatum({640, 480, 1, 0, "jpeg"}), "not a jpeg"});  // bad image
  peer.publish({"frame.world", std::string("\xc1", 1), "x"});  // 0xc1 is never used in msgpack
  ASSERT_TRUE(waitUntil([&] { return source.stats().rejectedTotal() >= 7; }));
  const auto stats = source.stats();
  EXPECT_EQ(stats.rejected[static_cast<int>(PupilMessageError::Truncated)], 2u);
  EXPECT_EQ(stats.rejected[static_cast<int>(PupilMessageError::NotAMap)], 1u);
  EXPECT_EQ(stats.rejected[static_cast<int>(PupilMessageError::MissingKey)], 2u);
  EXPECT_EQ(stats.rejected[static_cast<int>(PupilMessageError::Oversized)], 1u);
  EXPECT_EQ(stats.rejected[static_cast<int>(PupilMessageError::BadImage)], 1u);
  // Still live, still reading good data afterwards.
  EXPECT_EQ(source.state(), DeviceState::Live);
  const uint64_t gazeBefore = stats.gaze;
  peer.publishGaze(0.5, 0.5, 0.9);
  EXPECT_TRUE(waitUntil([&] { return source.stats().gaze > gazeBefore; }));
}

TEST(PupilSource, VanishingPeerIsLostThenBackThroughTheManager) {
  auto peer = std::make_unique<PupilPeer>();
  DeviceManagerConfig managerConfig;
  managerConfig.checkInterval_ms = 50;
  managerConfig.firstRetryDelay_ms = 100;
  managerConfig.maxRetryDelay_ms = 400;
  DeviceManager manager(managerConfig);
  auto owned = std::make_unique<PupilSource>(configFor(*peer));
  PupilSource& source = *owned;
  manager.add(std::move(owned));
  manager.start(SessionClock());
  ASSERT_TRUE(waitForState(source, DeviceState::Live));
  ASSERT_TRUE(waitUntil([&] {
    peer->publishGaze(0.5, 0.5, 0.9);
    return source.stats().gaze > 0;
  }));
  std::vector<eiha::core::TrialEvent> events;
  sampleAttention(source, &events);

  peer->shutdown();
  // Silence 300 ms + a 300 ms unanswered 't' -> lost; the manager keeps retrying meanwhile.
  ASSERT_TRUE(waitUntil([&] { return manager.reconnectAttempts("eye-tracker") >= 2; }, 15000));
  events.clear();
  EXPECT_TRUE(std::isnan(sampleAttention(source, &events)));
  bool lost = false;
  for (const auto& event : events) lost |= event.kind == "device_lost";
  EXPECT_TRUE(lost);

  peer->restart();
  ASSERT_TRUE(waitForState(source, DeviceState::Live, 15000)) << source.lastReason();
  events.clear();
  sampleAttention(source, &events);
  bool back = false;
  for (const auto& event : events) back |= event.kind == "device_back";
  EXPECT_TRUE(back);
  manager.stop();
}
