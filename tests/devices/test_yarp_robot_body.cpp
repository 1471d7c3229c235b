// The YARP robot body against the in-test control boards (head, torso, arms) on 127.0.0.1.

#include <gtest/gtest.h>

#include <QFile>
#include <sstream>

#include "core/action_repertoire.h"
#include "core/sensor_layout.h"
#include "devices/yarp/yarp_robot_body.h"
#include "tests/devices/support_wait.h"
#include "tests/devices/support_yarp_peer.h"

using namespace eiha::devices;
using namespace eiha::devices::yarp;
using namespace eiha::devices::testing;
using eiha::core::ActionId;
using eiha::core::ActionRepertoire;

namespace {

YarpRobotConfig configFor(const PeerNameServer& names, YarpDialect dialect = YarpDialect::V3) {
  YarpRobotConfig config;
  config.nameServer = {"127.0.0.1", names.port()};
  config.dialect = dialect;
  config.ownPrefix = "/eiha/test";
  config.rpcTimeout_ms = 500;
  config.pollInterval_ms = 10;
  return config;
}

ActionId action(const char* name) { return *ActionRepertoire::parse(name); }

// The actions with the block timeout shortened to `timeout_s` (everything else as shipped).
ActionLibrary libraryWithTimeout(double timeout_s) {
  QFile file(":/eiha/actions.json");
  EXPECT_TRUE(file.open(QIODevice::ReadOnly));
  QByteArray json = file.readAll();
  json.replace("\"block_timeout_s\": 5.0", ("\"block_timeout_s\": " + std::to_string(timeout_s)).c_str());
  return ActionLibrary::fromJson(json, "actions.json (short timeout)");
}

// "left_arm: set pos 3 50": the peer's text of a request (numbers as std::ostream prints them).
std::string command(const PartJoint& pj, const char* what, double value) {
  std::ostringstream text;
  text << pj.part << ": set " << what << ' ' << pj.joint << ' ' << value;
  return text.str();
}

std::vector<std::string> moves(const std::vector<std::string>& requests, size_t from) {
  std::vector<std::string> out;
  for (size_t i = from; i < requests.size(); ++i)
    if (requests[i].find(": set vel ") != std::string::npos || requests[i].find(": set pos ") != std::string::npos)
      out.push_back(requests[i]);
  return out;
}

std::vector<eiha::core::TrialEvent> sampleEvents(YarpRobotBody& body) {
  static const auto layout = eiha::core::SensorLayout::paperDefault();
  eiha::core::SensorimotorFrame frame;
  frame.values.assign(layout.size(), 0.0);
  std::vector<eiha::core::TrialEvent> events;
  body.sample(0, layout, frame, events);
  return events;
}

bool hasEvent(const std::vector<eiha::core::TrialEvent>& events, const std::string& kind) {
  return std::any_of(events.begin(), events.end(), [&](const auto& e) { return e.kind == kind; });
}

// Starts `body` and waits until it is live.
::testing::AssertionResult startedLive(YarpRobotBody& body, const SessionClock& clock) {
  body.start(clock);
  if (waitForState(body, DeviceState::Live)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << body.lastReason();
}

}  // namespace

TEST(YarpBody, MapsTheLayoutJointsToPartsLikeTheReference) {
  EXPECT_EQ(partJointOf(2).part, "head");      // neck yaw = head 2
  EXPECT_EQ(partJointOf(5).joint, 5);          // vergence = head 5
  EXPECT_EQ(partJointOf(6).part, "left_arm");  // left shoulder pitch = left_arm 0
  EXPECT_EQ(partJointOf(13).joint, 7);         // left hand's first variable = left_arm 7
  EXPECT_EQ(partJointOf(37).part, "right_arm");
  EXPECT_EQ(partJointOf(37).joint, 15);
}

TEST(YarpBody, RefusesTargetsOutsideTheIcubLimits) {
  ActionBlock block;
  block.targets.push_back({22 + 3, 150.0, 20.0});  // right elbow: outside its limits
  const std::string problem = checkJointLimits(block);
  EXPECT_NE(problem.find("right_arm_3"), std::string::npos) << problem;
  block.targets[0].target_deg = 50.0;
  EXPECT_EQ(checkJointLimits(block), "");
}

TEST(YarpBody, ConnectsRegistersAndReadsTheEncoderStreams) {
  PeerNameServer names;
  PeerControlBoard board(names);
  const SessionClock clock;
  YarpRobotBody body(configFor(names), ActionLibrary::load());
  EXPECT_DOUBLE_EQ(body.jointAngles_deg()[6], -10.0);  // the rest pose until encoders come in
  ASSERT_TRUE(startedLive(body, clock));
  const std::vector<std::pair<std::string, int>> axes = {
      {"head", 6}, {"torso", 3}, {"left_arm", 16}, {"right_arm", 16}};
  EXPECT_EQ(body.partAxes(), axes);
  const auto registered = names.registered();
  for (const char* port : {"/eiha/test/head/rpc", "/eiha/test/head/state:i", "/eiha/test/right_arm/state:i"})
    EXPECT_NE(std::find(registered.begin(), registered.end(), port), registered.end()) << port;
  // The peer's encoders are all 0.
  EXPECT_TRUE(waitUntil([&] { return body.jointAngles_deg()[6] == 0.0; }, 3000));
  body.stop();
  EXPECT_TRUE(names.registered().empty());
}

TEST(YarpBody, RunsExactlyTheBlocksOfAnAction) {
  PeerNameServer names;
  PeerControlBoard board(names);
  const SessionClock clock;
  const ActionLibrary library = ActionLibrary::load();
  YarpRobotBody body(configFor(names), library);
  ASSERT_TRUE(startedLive(body, clock));
  const size_t before = board.requests().size();
  body.execute(action("hide-face"));
  EXPECT_FALSE(body.actionFinished());
  EXPECT_EQ(body.currentAction(), action("hide-face"));
  ASSERT_TRUE(waitUntil([&] { return body.actionFinished(); }, 5000));
  std::vector<std::string> expected;
  for (const ActionBlock& block : library.definition(action("hide-face")).blocks)
    for (const JointTarget& t : block.targets) {
      expected.push_back(command(partJointOf(t.joint), "vel", t.speed_deg_s));
      expected.push_back(command(partJointOf(t.joint), "pos", t.target_deg));
    }
  EXPECT_EQ(moves(board.requests(), before), expected);
  // Motion done was polled for every target of each block before the next block was sent.
  const auto requests = board.requests();
  const auto firstDone = std::find_if(requests.begin() + static_cast<long>(before), requests.end(),
                                      [](const std::string& r) { return r.find("get don") != std::string::npos; });
  const auto lastMove = std::find(requests.begin(), requests.end(), expected.back());
  EXPECT_LT(firstDone, lastMove);
  EXPECT_TRUE(hasEvent(sampleEvents(body), "robot_motion_end"));
}

TEST(YarpBody, ABlockThatNeverReportsMotionDoneTimesOut) {
  PeerNameServer names;
  PeerControlBoard board(names);
  board.setMode(BoardMode::NeverDone);  // like YARP's fakeMotionControl
  const SessionClock clock;
  YarpRobotBody body(configFor(names), libraryWithTimeout(0.3));
  ASSERT_TRUE(startedLive(body, clock));
  body.execute(action("hide-face"));  // 2 blocks: about 0.6 s
  ASSERT_TRUE(waitUntil([&] { return body.actionFinished(); }, 5000));
  const auto events = sampleEvents(body);
  EXPECT_EQ(std::count_if(events.begin(), events.end(), [](const auto& e) { return e.kind == "robot_block_timeout"; }),
            2);
  EXPECT_EQ(body.state(), DeviceState::Live);
}

TEST(YarpBody, TheEmergencyStopStopsAndHoldsEveryPart) {
  PeerNameServer names;
  PeerControlBoard board(names);
  board.setMode(BoardMode::NeverDone);
  const SessionClock clock;
  YarpRobotBody body(configFor(names), ActionLibrary::load());
  ASSERT_TRUE(startedLive(body, clock));
  body.execute(action("right-arm-wave"));
  ASSERT_TRUE(waitUntil([&] { return moves(board.requests(), 0).size() >= 2; }, 3000));
  const size_t before = board.requests().size();
  body.emergencyStop();
  ASSERT_TRUE(waitUntil([&] { return body.actionFinished(); }, 3000));
  const auto requests = board.requests();
  for (const char* part : {"head", "torso", "left_arm", "right_arm"})
    EXPECT_NE(std::find(requests.begin() + static_cast<long>(before), requests.end(), std::string(part) + ": set stos"),
              requests.end())
        << part;
  EXPECT_TRUE(hasEvent(sampleEvents(body), "robot_stop"));
}

TEST(YarpBody, MovesToTheRestPoseAtTheLowSpeed) {
  PeerNameServer names;
  PeerControlBoard board(names);
  const SessionClock clock;
  const ActionLibrary library = ActionLibrary::load();
  YarpRobotBody body(configFor(names), library);
  body.moveToRest();  // asked before the robot is live: runs once it is
  ASSERT_TRUE(startedLive(body, clock));
  ASSERT_TRUE(waitUntil([&] { return body.actionFinished(); }, 5000));
  const auto sent = moves(board.requests(), 0);
  ASSERT_EQ(sent.size(), 2u * 38u);
  EXPECT_EQ(sent[0], "head: set vel 0 10");
  EXPECT_EQ(sent[2 * 6 + 1], "left_arm: set pos 0 -10");  // left shoulder pitch rests at -10 deg
  EXPECT_DOUBLE_EQ(board.position("left_arm", 0), library.restPose_deg()[6]);
}

TEST(YarpBody, APeerThatDisappearsMidActionLosesTheBodyAndTheTrialGoesOn) {
  PeerNameServer names;
  auto board = std::make_unique<PeerControlBoard>(names);
  board->setMode(BoardMode::NeverDone);
  const SessionClock clock;
  YarpRobotBody body(configFor(names), ActionLibrary::load());
  ASSERT_TRUE(startedLive(body, clock));
  body.execute(action("left-arm-wave"));
  ASSERT_TRUE(waitUntil([&] { return moves(board->requests(), 0).size() >= 2; }, 3000));
  board->shutdown();
  ASSERT_TRUE(waitForState(body, DeviceState::Lost, 5000));
  EXPECT_TRUE(body.actionFinished());  // the agent may choose again; nothing moves
  EXPECT_FALSE(body.currentAction().has_value());
  const auto events = sampleEvents(body);
  EXPECT_TRUE(hasEvent(events, "device_lost"));
  body.execute(action("home"));  // ignored while lost
  EXPECT_TRUE(body.actionFinished());
}

TEST(YarpBody, TheNameServerUnreachableIsALostBodyNamingIt) {
  int port = 0;
  {
    PeerNameServer gone;
    port = gone.port();
  }
  YarpRobotConfig config;
  config.nameServer = {"127.0.0.1", port};
  config.rpcTimeout_ms = 300;
  const SessionClock clock;
  YarpRobotBody body(config, ActionLibrary::load());
  body.start(clock);
  ASSERT_TRUE(waitForState(body, DeviceState::Lost, 5000));
  EXPECT_NE(body.lastReason().find("127.0.0.1:" + std::to_string(port)), std::string::npos) << body.lastReason();
}

TEST(YarpBody, AWrongDialectIsNamedInTheReason) {
  PeerNameServer names;
  PeerControlBoard board(names, /*v4=*/true);
  const SessionClock clock;
  YarpRobotBody body(configFor(names, YarpDialect::V3), ActionLibrary::load());
  body.start(clock);
  ASSERT_TRUE(waitForState(body, DeviceState::Lost, 5000));
  EXPECT_NE(body.lastReason().find("--yarp-dialect 4"), std::string::npos) << body.lastReason();
}

TEST(YarpBody, Drives4xControlBoardsWithTheNwsMethods) {
  PeerNameServer names;
  PeerControlBoard board(names, /*v4=*/true);
  const SessionClock clock;
  const ActionLibrary library = ActionLibrary::load();
  YarpRobotBody body(configFor(names, YarpDialect::V4), library);
  ASSERT_TRUE(startedLive(body, clock));
  body.execute(action("right-arm-up"));
  ASSERT_TRUE(waitUntil([&] { return body.actionFinished(); }, 5000));
  const JointTarget& t = library.definition(action("right-arm-up")).blocks[0].targets[0];
  const PartJoint pj = partJointOf(t.joint);
  EXPECT_DOUBLE_EQ(board.position(pj.part, pj.joint), t.target_deg);
  const auto requests = board.requests();
  std::ostringstream move;
  move << pj.part << ": positionMoveOneRPC " << pj.joint << ' ' << t.target_deg;
  EXPECT_NE(std::find(requests.begin(), requests.end(), move.str()), requests.end()) << move.str();
  // The encoder stream's 4.x float tag (20) was read: the commanded joint shows up.
  EXPECT_TRUE(waitUntil([&] { return body.jointAngles_deg()[static_cast<size_t>(t.joint)] == t.target_deg; }, 3000));
}
