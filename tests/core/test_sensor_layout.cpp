#include <gtest/gtest.h>

#include "core/sensor_layout.h"

using namespace eiha::core;

// The paper's Table 1: 64 + 3 + 3 + 7 + 9 + 7 + 9 + 1 + 1 + 1 + 1 + 1 = 107.
TEST(SensorLayout, PaperTableOneHas107VariablesInOrder) {
  const SensorLayout layout = SensorLayout::paperDefault();
  ASSERT_EQ(layout.size(), 107u);
  EXPECT_EQ(layout[0].name, "image_00");
  EXPECT_EQ(layout[63].name, "image_63");
  EXPECT_EQ(layout[64].name, "head_0");
  EXPECT_EQ(layout[66].name, "head_2");
  EXPECT_EQ(layout[67].name, "eyes_0");
  EXPECT_EQ(layout[70].name, "left_arm_0");
  EXPECT_EQ(layout[77].name, "left_hand_0");
  EXPECT_EQ(layout[85].name, "left_hand_8");
  EXPECT_EQ(layout[86].name, "right_arm_0");
  EXPECT_EQ(layout[93].name, "right_hand_0");
  EXPECT_EQ(layout[101].name, "right_hand_8");
  EXPECT_EQ(layout[102].name, "face_detected");
  EXPECT_EQ(layout[103].name, "beat_detected");
  EXPECT_EQ(layout[104].name, "attention");
  EXPECT_EQ(layout[105].name, "drum_score");
  EXPECT_EQ(layout[106].name, "hide_score");
}

TEST(SensorLayout, RangesAndGroups) {
  const SensorLayout layout = SensorLayout::paperDefault();
  EXPECT_EQ(layout[0].group, "image");
  EXPECT_DOUBLE_EQ(layout[0].lo, 0.0);
  EXPECT_DOUBLE_EQ(layout[0].hi, 255.0);
  const auto& drum = layout[layout.require("drum_score")];
  EXPECT_DOUBLE_EQ(drum.lo, -1.0);
  EXPECT_DOUBLE_EQ(drum.hi, 1.0);
  const auto& hide = layout[layout.require("hide_score")];
  EXPECT_DOUBLE_EQ(hide.lo, 0.0);
  EXPECT_DOUBLE_EQ(hide.hi, 1.0);
  // iCub elbow (arm joint 3) limits 15.5..106 degrees.
  const auto& elbow = layout[layout.require("right_arm_3")];
  EXPECT_EQ(elbow.group, "right_arm");
  EXPECT_DOUBLE_EQ(elbow.lo, 15.5);
  EXPECT_DOUBLE_EQ(elbow.hi, 106.0);
  for (const auto& v : layout.variables()) {
    EXPECT_EQ(v.bins, 8) << v.name;
    EXPECT_LT(v.lo, v.hi) << v.name;
  }
  EXPECT_EQ(layout.firstJoint(), 64u);
  EXPECT_EQ(icubJointLimits().size(), 38u);
}

TEST(SensorLayout, OriginalLayoutAddsActionAndReward) {
  const SensorLayout layout = SensorLayout::paperDefault(true);
  ASSERT_EQ(layout.size(), 109u);
  EXPECT_EQ(layout[107].name, "action");
  EXPECT_EQ(layout[108].name, "reward");
}

TEST(SensorLayout, UnknownNameIsNamedInTheError) {
  const SensorLayout layout = SensorLayout::paperDefault();
  EXPECT_FALSE(layout.indexOf("gaze").has_value());
  try {
    layout.require("gaze");
    FAIL() << "expected an exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("'gaze'"), std::string::npos);
  }
}
