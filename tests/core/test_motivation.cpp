#include <gtest/gtest.h>

#include "core/motivation.h"

using namespace eiha::core;

TEST(Motivation, PaperRewardIsTheSumOfTheScores) {
  Motivation m;
  EXPECT_DOUBLE_EQ(m.reward(1.0, 0.45, 0.0875), 1.5375);
  EXPECT_DOUBLE_EQ(m.reward(0.0, 0.0, -0.5), -0.5);
  EXPECT_DOUBLE_EQ(m.reward(0.0, 0.0, 0.0, 1.0), 0.0);  // face has weight 0 in the paper
}

// Original weighting: r_gaze <- 0.5 g + 0.5 r_gaze; reward = 0.5 r_gaze + 0.33 hide + 0.33 drum
// + 0.25 face, clipped to [0, 1].
TEST(Motivation, OriginalWeightingWithSmoothingAndClip) {
  Motivation m(MotivationParameters::original());
  EXPECT_DOUBLE_EQ(m.reward(1.0, 0.0, 0.0, 1.0), 0.5 * 0.5 + 0.25);   // gaze 0.5 -> 0.5
  EXPECT_DOUBLE_EQ(m.reward(1.0, 0.0, 0.0, 1.0), 0.5 * 0.75 + 0.25);  // gaze 0.75 -> 0.625
  EXPECT_DOUBLE_EQ(m.reward(1.0, 1.0, 1.0, 1.0), 1.0);                // 0.4375 + 0.66 + 0.25 clipped
  // gaze 0 -> r_gaze 0.4375: 0.21875 - 0.33 * 0.5 = 0.05375.
  EXPECT_NEAR(m.reward(0.0, 0.0, -0.5, 0.0), 0.05375, 1e-12);
  Motivation fresh(MotivationParameters::original());
  EXPECT_DOUBLE_EQ(fresh.reward(0.0, 0.0, -0.5, 0.0), 0.0);  // -0.165 clipped to 0
}

TEST(Motivation, CustomWeights) {
  MotivationParameters p;
  p.attentionWeight = 2.0;
  p.hideWeight = 0.5;
  p.drumWeight = 3.0;
  Motivation m(p);
  EXPECT_DOUBLE_EQ(m.reward(1.0, 0.4, 0.1), 2.0 + 0.2 + 0.3);
}
