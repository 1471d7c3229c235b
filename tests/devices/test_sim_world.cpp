// The simulated world: kinematics, rendering and perception (truth and the real Haar detector).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "devices/face_detector.h"
#include "devices/sim/sim_geometry.h"
#include "devices/sim/sim_robot_camera.h"
#include "devices/sim/sim_scene_camera.h"
#include "devices/sim/sim_world.h"

using namespace eiha::devices;
using eiha::core::ActionId;

namespace {
std::vector<double> restPose() { return ActionLibrary::load().restPose_deg(); }
std::vector<double> hidePose() {
  std::vector<double> q = restPose();
  for (size_t base : {size_t{6}, size_t{22}}) {  // left_arm_0, right_arm_0: pitch -90, roll 10, yaw 40, elbow 100
    q[base] = -90;
    q[base + 1] = 10;
    q[base + 2] = 40;
    q[base + 3] = 100;
  }
  return q;
}
}  // namespace

// Hide pose, by hand (side-local frame, x outward): upper arm = R_pitch(-90) R_roll(10) (0,-1,0)
// = (0.174, 0, 0.985); forearm (elbow 100, yaw 40) = (-0.654, 0.755, -0.061). Hand = shoulder
// (0.11, 0, 0) + 0.15 * upper + 0.137 * forearm = (0.047, 0.103, 0.139): in front of the face.
TEST(SimGeometry, HidePosePutsTheHandsInFrontOfTheFace) {
  const ArmPoints left = robotArm(hidePose(), true);
  EXPECT_NEAR(left.hand.x, 0.047, 0.003);
  EXPECT_NEAR(left.hand.y, 0.103, 0.003);
  EXPECT_NEAR(left.hand.z, 0.139, 0.003);
  const ArmPoints right = robotArm(hidePose(), false);
  EXPECT_NEAR(right.hand.x, -0.047, 0.003);  // mirrored
  // At rest the hand hangs below the shoulder.
  EXPECT_LT(robotArm(restPose(), true).hand.y, -0.2);
}

TEST(SimRobotCamera, RobotHideFaceOccludesThePartnersFace) {
  SimRobotCamera camera;
  const PartnerState watching;
  const RobotCameraFrame rest = camera.render(restPose(), watching, 320, 240, 1);
  ASSERT_TRUE(rest.faceBox);
  EXPECT_DOUBLE_EQ(rest.faceOcclusion, 0.0);
  EXPECT_GT(camera.render(hidePose(), watching, 320, 240, 1).faceOcclusion, 0.5);
  PartnerState hiding;
  hiding.hiding = true;
  EXPECT_GT(camera.render(restPose(), hiding, 320, 240, 1).faceOcclusion, 0.5);
}

// The composited photograph is a face for OpenCV's Haar detector (as messi5.jpg itself is),
// and it is not when the partner covers it with the hands or the robot hides behind its forearms.
TEST(SimRobotCamera, RealHaarDetectorFindsTheRenderedFace) {
  SimRobotCamera camera;
  FaceDetector detector;
  int found = 0, foundHiding = 0, foundRobotHiding = 0;
  PartnerState hiding;
  hiding.hiding = true;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    found += !detector.detect(camera.render(restPose(), PartnerState{}, 320, 240, seed).bgr).empty();
    foundHiding += !detector.detect(camera.render(restPose(), hiding, 320, 240, seed).bgr).empty();
    foundRobotHiding += !detector.detect(camera.render(hidePose(), PartnerState{}, 320, 240, seed).bgr).empty();
  }
  EXPECT_GE(found, 18);
  EXPECT_LE(foundHiding, 2);
  EXPECT_LE(foundRobotHiding, 2);
}

TEST(SimSceneCamera, GazeOnTheRobotsFaceFallsInTheFaceBox) {
  PartnerState watching;
  const SceneGeometry g = SimSceneCamera::geometry(watching, {0, 0}, true);
  ASSERT_TRUE(g.robotFaceBox && g.gaze);
  EXPECT_TRUE(g.robotFaceBox->contains(cv::Point(cvRound(g.gaze->x), cvRound(g.gaze->y))));
  // The robot's head, 0.14 m wide at 0.98 m with a 554 px focal length: ~79 px.
  EXPECT_NEAR(g.robotFaceBox->width, 554.0 * 0.14 / 0.98, 2.0);
  PartnerState atDrum;
  atDrum.gaze = GazeTarget::EDrum;
  const SceneGeometry d = SimSceneCamera::geometry(atDrum, {0, 0}, true);
  ASSERT_TRUE(d.gaze);
  EXPECT_FALSE(d.robotFaceBox && d.robotFaceBox->contains(cv::Point(cvRound(d.gaze->x), cvRound(d.gaze->y))));
  PartnerState closed;
  closed.gaze = GazeTarget::Closed;
  EXPECT_FALSE(SimSceneCamera::geometry(closed, {0, 0}, true).gaze);
  const cv::Mat view = SimSceneCamera::render(restPose(), watching, g);
  EXPECT_EQ(view.size(), cv::Size(640, 480));
}

// Truth perception over 300 frames of a partner watching a robot at rest: the face is
// found with the documented probability 0.95 (3 SE of a binomial(300, 0.95) = 0.038).
TEST(SimulatedWorld, TruthFaceDetectionRateAndFrameContents) {
  SimulatedPartnerParameters partner;
  partner.glanceRate_hz = 1e-9;
  partner.boredAfter_s = 1e9;
  partner.offerAfter_s = 1e9;
  SimulatedWorld world(ActionLibrary::load(), SimulatedPartnerConfig::naiveWith(partner), SimSensorParameters{}, 3);
  const auto layout = eiha::core::SensorLayout::paperDefault();
  eiha::core::SensorimotorFrame frame;
  frame.values.assign(layout.size(), eiha::core::SensorimotorFrame::missing());
  std::vector<eiha::core::TrialEvent> events;
  int faces = 0, attention = 0;
  for (int k = 0; k < 300; ++k) {
    world.sample(k * 100, layout, frame, events);
    faces += frame.values[layout.require("face_detected")] > 0.5;
    attention += frame.values[layout.require("attention")] > 0.5;
  }
  EXPECT_NEAR(faces / 300.0, 0.95, 0.04);
  EXPECT_GT(attention / 300.0, 0.9);  // 2% tracker dropout, 1 deg jitter inside a ~80 px box
  EXPECT_DOUBLE_EQ(frame.values[layout.require("left_arm_0")], -10.0);
  for (int i = 0; i < 64; ++i) {
    const double v = frame.values[static_cast<size_t>(i)];
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 255.0);
  }
  EXPECT_TRUE(std::isnan(frame.values[layout.require("drum_score")]));  // not ours
}
