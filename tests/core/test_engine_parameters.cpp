#include <gtest/gtest.h>

#include "core/engine_parameters.h"

using namespace eiha::core;

TEST(EngineParameters, PaperDefaults) {
  const EngineParameters p;
  EXPECT_EQ(p.experience.horizon, 20);
  EXPECT_EQ(p.experience.granularity, 2);
  EXPECT_EQ(p.experience.actionGap, 2);
  EXPECT_EQ(p.experience.futureHorizon, 40);
  EXPECT_DOUBLE_EQ(p.experience.valueDecay, 0.001);
  EXPECT_DOUBLE_EQ(p.experience.mergeThreshold, 0.20);
  EXPECT_DOUBLE_EQ(p.experience.forgetThreshold, 0.4);
  EXPECT_EQ(p.experience.maxNeighbours, 6);
  EXPECT_DOUBLE_EQ(p.experience.neighbourRadius, 3.0);
  EXPECT_DOUBLE_EQ(p.stm.minTime_s, 0.5);
  EXPECT_DOUBLE_EQ(p.stm.maxTime_s, 2.5);
  EXPECT_DOUBLE_EQ(p.stm.resolution_hz, 10.0);
  EXPECT_DOUBLE_EQ(p.selector.initialTemperature, 3.0);
  EXPECT_DOUBLE_EQ(p.selector.temperatureStep, 0.001);
  EXPECT_DOUBLE_EQ(p.motivation.attentionWeight, 1.0);
  EXPECT_DOUBLE_EQ(p.motivation.hideWeight, 1.0);
  EXPECT_DOUBLE_EQ(p.motivation.drumWeight, 1.0);
  EXPECT_FALSE(p.layout.actionAndRewardVariables);
  EXPECT_TRUE(p.validate().empty());
}

TEST(EngineParameters, ConditionPresets) {
  const auto stm = EngineParameters::preset("stm");
  const auto truncated = EngineParameters::preset("truncated");
  const auto none = EngineParameters::preset("none");
  ASSERT_TRUE(stm && truncated && none);
  EXPECT_TRUE(stm->stm.enabled);
  EXPECT_DOUBLE_EQ(stm->stm.memLength_s, 4.0);
  EXPECT_TRUE(truncated->stm.enabled);
  EXPECT_DOUBLE_EQ(truncated->stm.memLength_s, 1.0);
  EXPECT_FALSE(none->stm.enabled);
  EXPECT_FALSE(EngineParameters::preset("STM-long").has_value());
  EXPECT_EQ(EngineParameters::presetNames(), (std::vector<std::string>{"stm", "truncated", "none"}));
  // Conditions differ in the memory only.
  EngineParameters t = *truncated;
  t.stm.memLength_s = 4.0;
  EXPECT_EQ(t, *stm);
}

TEST(EngineParameters, ValidationNamesTheParameter) {
  EngineParameters p;
  p.stm.memLength_s = -1;
  p.experience.horizon = 0;
  const auto problems = p.validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], "experience.horizon must be 2..255 frames (got 0)");
  EXPECT_EQ(problems[1], "stm.mem_length_s must be > 0 s (got -1)");
}
