// The simulated iCub: action definitions and action completion, timings worked out by hand
// from resources/actions_fast.json (the "fast" profile) and resources/actions.json (the
// "icub" profile, the default: the original robot's durations).
#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "devices/action_library.h"
#include "devices/sim/simulated_icub.h"

using namespace eiha::devices;
using eiha::core::ActionId;

namespace {
/// Steps the robot in 0.1 s frames until the action finishes; returns the finishing time in seconds.
double runToFinish(SimulatedICub& robot, std::vector<double>* contacts = nullptr) {
  double t = 0.0;
  for (int frame = 0; frame < 200; ++frame) {
    const RobotMotionReport r = robot.advance(0.1);
    if (contacts)
      for (double c : r.drumContactsAfter_s) contacts->push_back(t + c);
    if (r.finished) return t + r.finishedAfter_s;
    t += 0.1;
  }
  return -1.0;
}
size_t joint(const char* name) {
  const auto& limits = eiha::core::icubJointLimits();
  for (size_t i = 0; i < limits.size(); ++i)
    if (limits[i].name == name) return i;
  return 999;
}
}  // namespace

TEST(ActionLibrary, LoadsAllElevenActionsFromResources) {
  const ActionLibrary library = ActionLibrary::load();
  EXPECT_EQ(library.restPose_deg().size(), 38u);
  EXPECT_DOUBLE_EQ(library.blockTimeout_s(), 5.0);
  for (ActionId a : eiha::core::ActionRepertoire::all()) EXPECT_EQ(library.definition(a).action, a);
  EXPECT_TRUE(library.definition(ActionId::NoOp).blocks.empty());
  EXPECT_GE(library.definition(ActionId::NoOp).minDuration_s, 0.2);
  EXPECT_LE(library.definition(ActionId::NoOp).minDuration_s, 0.5);
  EXPECT_EQ(library.definition(ActionId::DrumHit).blocks.size(), 3u);  // up, strike, back
}

TEST(ActionLibrary, BadDefinitionsAreNamed) {
  auto message = [](const char* json) {
    try {
      ActionLibrary::fromJson(json, "test.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{").find("test.json: not valid JSON"), std::string::npos);
  EXPECT_NE(message(R"({"format":"other"})").find("eiha-actions"), std::string::npos);
  QFile file(":/eiha/actions.json");
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  QByteArray good = file.readAll();
  QByteArray badJoint = good;
  badJoint.replace("\"right_arm_3\": 95", "\"right_elbowz\": 95");
  EXPECT_NE(message(badJoint.constData()).find("unknown joint 'right_elbowz'"), std::string::npos);
  QByteArray outside = good;
  outside.replace("\"right_arm_3\": 95", "\"right_arm_3\": 150");
  EXPECT_NE(message(outside.constData()).find("outside"), std::string::npos);
  QByteArray missing = good;
  missing.replace("\"name\": \"start-drum\"", "\"name\": \"drum-hit\"");
  EXPECT_NE(message(missing.constData()).find("defined twice"), std::string::npos);
}

TEST(SimulatedICub, StartsAtRestAndIdle) {
  SimulatedICub robot(ActionLibrary::load());
  EXPECT_TRUE(robot.actionFinished());
  EXPECT_FALSE(robot.currentAction());
  EXPECT_DOUBLE_EQ(robot.jointAngles_deg()[joint("right_arm_0")], -10.0);
}

// Fast profile. no-op: no movement, 0.3 s.
TEST(SimulatedICub, NoOpLastsItsDuration) {
  SimulatedICub robot(ActionLibrary::loadProfile("fast"));
  robot.execute(ActionId::NoOp);
  EXPECT_EQ(robot.currentAction(), ActionId::NoOp);
  EXPECT_NEAR(runToFinish(robot), 0.3, 1e-9);
  EXPECT_TRUE(robot.actionFinished());
}

// Fast profile. home from rest: every joint is on target, so it finishes at once.
TEST(SimulatedICub, HomeAtRestFinishesImmediately) {
  SimulatedICub robot(ActionLibrary::loadProfile("fast"));
  robot.execute(ActionId::Home);
  const RobotMotionReport r = robot.advance(0.1);
  ASSERT_TRUE(r.finished);
  EXPECT_NEAR(r.finishedAfter_s, 0.0, 1e-12);
}

// Fast profile. right-arm-up from rest: shoulder pitch -10 -> -85 (75 deg), roll 20 -> 60, yaw 10 -> 20,
// elbow 25 -> 20, all at 50 deg/s: the slowest joint needs 75/50 = 1.5 s. Then
// right-arm-down brings the same 75 deg back: another 1.5 s, ending at rest.
TEST(SimulatedICub, ArmUpAndDownTakeSlowestJointTime) {
  SimulatedICub robot(ActionLibrary::loadProfile("fast"));
  const std::vector<double> rest = robot.jointAngles_deg();
  robot.execute(ActionId::RightArmUp);
  EXPECT_NEAR(runToFinish(robot), 1.5, 1e-9);
  EXPECT_DOUBLE_EQ(robot.jointAngles_deg()[joint("right_arm_0")], -85.0);
  EXPECT_DOUBLE_EQ(robot.jointAngles_deg()[joint("right_arm_1")], 60.0);
  robot.execute(ActionId::RightArmDown);
  EXPECT_NEAR(runToFinish(robot), 1.5, 1e-9);
  EXPECT_EQ(robot.jointAngles_deg(), rest);
}

// Fast profile. start-drum from rest: elbow 25 -> 75 at 40 deg/s = 1.25 s. drum-hit from there:
// lift 75 -> 90 at 60 (0.25 s), strike 90 -> 65 at 150 (0.1667 s, contact at 0.4167 s),
// back 65 -> 75 at 60 (0.1667 s): 0.5833 s.
TEST(SimulatedICub, DrumHitStrikesOnceInThreeBlocks) {
  SimulatedICub robot(ActionLibrary::loadProfile("fast"));
  robot.execute(ActionId::StartDrum);
  EXPECT_NEAR(runToFinish(robot), 1.25, 1e-9);
  robot.execute(ActionId::DrumHit);
  std::vector<double> contacts;
  EXPECT_NEAR(runToFinish(robot, &contacts), 0.25 + 25.0 / 150.0 + 10.0 / 60.0, 1e-9);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0], 0.25 + 25.0 / 150.0, 1e-9);
  EXPECT_DOUBLE_EQ(robot.jointAngles_deg()[joint("right_arm_3")], 75.0);
}

// Fast profile. right-arm-wave from rest: raise (elbow 25 -> 90 at 60 = 1.0833 s), then the elbow
// swings 90 -> 50 -> 95 -> 50 -> 95 at 90 deg/s: 40/90 + 3 * 45/90 s.
TEST(SimulatedICub, WaveSwingsTheElbowTwice) {
  SimulatedICub robot(ActionLibrary::loadProfile("fast"));
  robot.execute(ActionId::RightArmWave);
  EXPECT_NEAR(runToFinish(robot), 65.0 / 60.0 + 40.0 / 90.0 + 3 * 45.0 / 90.0, 1e-9);
}

// The iCub profile (resources/actions.json, the default), worked out block by block as the
// slowest joint's travel / speed (rest pose: shoulder pitch -10, roll 20, yaw 10, elbow 25;
// hands open):
//  no-op: 0.2 s.
//  home at rest: no joint moves, but home lasts at least 2.7 s.
//  right-arm-up: shoulder pitch -10 -> -85 = 75 deg at 18.75 deg/s = 4 s; right-arm-down 4 s back.
//  start-drum: arm block at 10 deg/s, elbow 25 -> 75 = 50 deg: 5 s; hand block at 22 deg/s,
//    fingers 0 -> 40 = 40 deg: 40/22 s; 5 + 1.818 = 6.818 s.
//  drum-hit from the drum pose (-40, 15, 30, 75): lift at 8 deg/s, 15 deg: 1.875 s; strike at
//    20 deg/s, 25 deg: 1.25 s (contact at 3.125 s); back at 7 deg/s, 10 deg: 10/7 s; 4.554 s.
//  home from the drum pose: arms at 16.5 deg/s, elbow 75 -> 25 = 50 deg: 50/16.5 s; hand at
//    22 deg/s, 40 deg: 40/22 s; 3.030 + 1.818 = 4.848 s.
//  right-arm-wave: raise at 25 deg/s, elbow 25 -> 90 = 65 deg: 2.6 s; swings at 34 deg/s:
//    40 + 45 + 45 + 45 = 175 deg: 175/34 s; 2.6 + 5.147 = 7.747 s.
//  hide-face: arms at 21 deg/s, shoulder pitch -10 -> -90 = 80 deg: 80/21 s; head nod at
//    4 deg/s, -10 -> -14: 1 s; 3.810 + 1 = 4.810 s.
//  home from the hide pose: shoulder pitch -90 -> -10 = 80 deg at 16.5 deg/s: 80/16.5 = 4.848 s
//    (under the 5 s block timeout); the hand is already open: 0 s.
TEST(SimulatedICub, ICubProfileTakesTheOriginalDurations) {
  {
    SimulatedICub robot(ActionLibrary::loadProfile("icub"));
    robot.execute(ActionId::NoOp);
    EXPECT_NEAR(runToFinish(robot), 0.2, 1e-9);
    robot.execute(ActionId::Home);
    EXPECT_NEAR(runToFinish(robot), 2.7, 1e-9);
    robot.execute(ActionId::RightArmUp);
    EXPECT_NEAR(runToFinish(robot), 4.0, 1e-9);
    EXPECT_DOUBLE_EQ(robot.jointAngles_deg()[joint("right_arm_0")], -85.0);
    robot.execute(ActionId::RightArmDown);
    EXPECT_NEAR(runToFinish(robot), 4.0, 1e-9);
  }
  {
    SimulatedICub robot(ActionLibrary::loadProfile("icub"));
    robot.execute(ActionId::StartDrum);
    EXPECT_NEAR(runToFinish(robot), 5.0 + 40.0 / 22.0, 1e-9);
    EXPECT_DOUBLE_EQ(robot.jointAngles_deg()[joint("right_arm_3")], 75.0);
    robot.execute(ActionId::DrumHit);
    std::vector<double> contacts;
    EXPECT_NEAR(runToFinish(robot, &contacts), 15.0 / 8.0 + 25.0 / 20.0 + 10.0 / 7.0, 1e-9);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_NEAR(contacts[0], 3.125, 1e-9);
    robot.execute(ActionId::Home);
    EXPECT_NEAR(runToFinish(robot), 50.0 / 16.5 + 40.0 / 22.0, 1e-9);
    EXPECT_EQ(robot.jointAngles_deg(), ActionLibrary::loadProfile("icub").restPose_deg());
  }
  {
    SimulatedICub robot(ActionLibrary::loadProfile("icub"));
    robot.execute(ActionId::RightArmWave);
    EXPECT_NEAR(runToFinish(robot), 2.6 + 175.0 / 34.0, 1e-9);
  }
  {
    SimulatedICub robot(ActionLibrary::loadProfile("icub"));
    robot.execute(ActionId::HideFace);
    EXPECT_NEAR(runToFinish(robot), 80.0 / 21.0 + 1.0, 1e-9);
    robot.execute(ActionId::Home);
    EXPECT_NEAR(runToFinish(robot), 80.0 / 16.5, 1e-9);
  }
  // An unknown profile is refused.
  EXPECT_THROW(ActionLibrary::loadProfile("slow"), std::runtime_error);
}

// A joint that cannot arrive in time: 100 deg at 1 deg/s stops at the 5 s block timeout.
TEST(SimulatedICub, BlockTimesOutAfterFiveSeconds) {
  QFile file(":/eiha/actions.json");
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
  QJsonArray actions = root["actions"].toArray();
  QJsonObject up = actions[3].toObject();  // right-arm-up
  ASSERT_EQ(up["name"].toString(), "right-arm-up");
  QJsonArray blocks = up["blocks"].toArray();
  QJsonObject block = blocks[0].toObject();
  block["speed_deg_s"] = 1.0;
  blocks[0] = block;
  up["blocks"] = blocks;
  actions[3] = up;
  root["actions"] = actions;
  const QByteArray json = QJsonDocument(root).toJson();
  SimulatedICub robot(ActionLibrary::fromJson(json, "slow"));
  robot.execute(ActionId::RightArmUp);
  double t = 0.0;
  RobotMotionReport r;
  for (int i = 0; i < 100 && !r.finished; ++i) {
    r = robot.advance(0.1);
    if (!r.finished) t += 0.1;
  }
  ASSERT_TRUE(r.finished);
  EXPECT_TRUE(r.timedOut);
  EXPECT_NEAR(t + r.finishedAfter_s, 5.0, 1e-9);
  EXPECT_NEAR(robot.jointAngles_deg()[joint("right_arm_0")], -15.0, 1e-9);  // -10 - 5 s * 1 deg/s
}
