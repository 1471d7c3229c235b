#include <gtest/gtest.h>

#include <cmath>

#include "core/agent.h"
#include "core/random.h"

using namespace eiha::core;

namespace {

/// A scripted partner stand-in for engine tests: the face disappears and beats come on a fixed pattern.
SensorimotorFrame frameAt(const SensorLayout& layout, int64_t step, bool face, bool beat, double attention) {
  SensorimotorFrame f;
  f.t_ms = step * 100;
  f.values.assign(layout.size(), 0.0);
  for (int i = 0; i < 64; ++i) f.values[i] = face ? 140.0 + (i % 8) * 10.0 : 40.0;
  for (size_t j = 0; j < 38; ++j) {
    const auto& v = layout[layout.firstJoint() + j];
    f.values[layout.firstJoint() + j] = v.lo + (v.hi - v.lo) * (0.5 + 0.4 * std::sin(0.1 * step + j));
  }
  f.values[layout.require("face_detected")] = face ? 1.0 : 0.0;
  f.values[layout.require("beat_detected")] = beat ? 1.0 : 0.0;
  f.values[layout.require("attention")] = attention;
  return f;
}

std::vector<ActionId> runActions(const EngineParameters& p, uint64_t seed, int steps) {
  Agent agent(p, seed);
  std::vector<ActionId> actions;
  for (int64_t s = 0; s < steps; ++s) {
    const bool face = (s / 15) % 3 != 0;
    const bool beat = s % 7 == 0;
    auto chosen = agent.step(frameAt(agent.layout(), s, face, beat, face ? 1.0 : 0.0), s % 5 == 0);
    if (chosen) actions.push_back(*chosen);
  }
  return actions;
}

}  // namespace

TEST(Agent, SameSeedGivesTheSameActions) {
  const auto p = *EngineParameters::preset("stm");
  const auto a = runActions(p, 2024, 600);
  EXPECT_EQ(a, runActions(p, 2024, 600));
  EXPECT_NE(a, runActions(p, 2025, 600));
  EXPECT_EQ(a.size(), 120u);  // idle every 5th frame
}

// The agent writes the STM scores into the frame before quantising it, and the reward is
// attention + hide + drum (paper weights 1).
TEST(Agent, SnapshotCarriesScoresRewardAndBins) {
  Agent agent(*EngineParameters::preset("stm"), 1);
  const SensorLayout& layout = agent.layout();
  // 3 beats at steps 0, 2, 4 with the face seen and attention on.
  for (int64_t s = 0; s < 5; ++s) agent.step(frameAt(layout, s, true, s % 2 == 0, 1.0), false);
  const AgentSnapshot& snap = agent.snapshot();
  EXPECT_EQ(snap.step, 4);
  EXPECT_EQ(snap.t_ms, 400);
  // Robot at home (not drumming): drum = 0.5 * 3 / 40 = 0.0375; hide = 0.
  EXPECT_DOUBLE_EQ(snap.drumScore, 0.0375);
  EXPECT_DOUBLE_EQ(snap.hideScore, 0.0);
  EXPECT_DOUBLE_EQ(snap.reward, 1.0 + 0.0375);
  EXPECT_DOUBLE_EQ(snap.raw[layout.require("drum_score")], 0.0375);
  ASSERT_EQ(snap.quantised.size(), 107u);
  // drum_score 0.0375 on [-1, 1]: n = 0.51875 -> ceil(4.15) - 1 = 4.
  EXPECT_EQ(snap.quantised[layout.require("drum_score")], 4);
  EXPECT_EQ(snap.quantised[layout.require("face_detected")], 7);
  EXPECT_FALSE(snap.chosen.has_value());
  EXPECT_FALSE(snap.current.has_value());  // fewer than 20 frames so far
}

TEST(Agent, FirstExperienceAfterTwentyFramesThenEveryTwo) {
  Agent agent(*EngineParameters::preset("stm"), 1);
  std::vector<int64_t> createdAt;
  for (int64_t s = 0; s < 26; ++s) {
    agent.step(frameAt(agent.layout(), s, true, false, 1.0), false);
    if (agent.snapshot().created) createdAt.push_back(s);
  }
  EXPECT_EQ(createdAt, (std::vector<int64_t>{19, 21, 23, 25}));
}

TEST(Agent, NoStmConditionHasOnlyAttentionReward) {
  Agent agent(*EngineParameters::preset("none"), 1);
  for (int64_t s = 0; s < 30; ++s) {
    agent.step(frameAt(agent.layout(), s, s % 10 < 6, s % 2 == 0, 0.0), false);
    EXPECT_DOUBLE_EQ(agent.snapshot().hideScore, 0.0);
    EXPECT_DOUBLE_EQ(agent.snapshot().drumScore, 0.0);
    EXPECT_DOUBLE_EQ(agent.snapshot().reward, 0.0);
  }
}

TEST(Agent, ChosenActionBecomesTheExecutingOne) {
  Agent agent(*EngineParameters::preset("stm"), 9);
  auto chosen = agent.step(frameAt(agent.layout(), 0, true, false, 1.0), true);
  ASSERT_TRUE(chosen.has_value());
  EXPECT_EQ(agent.executing(), *chosen);
  agent.step(frameAt(agent.layout(), 1, true, false, 1.0), false);
  EXPECT_EQ(agent.snapshot().executing, *chosen);
  EXPECT_NEAR(agent.snapshot().temperature, 2.999, 1e-12);
}

TEST(Agent, OriginalLayoutFeedsActionAndRewardBack) {
  EngineParameters p = *EngineParameters::preset("stm");
  p.layout.actionAndRewardVariables = true;
  Agent agent(p, 1);
  ASSERT_EQ(agent.layout().size(), 109u);
  SensorimotorFrame f = frameAt(agent.layout(), 0, true, false, 1.0);
  agent.step(f, false);
  EXPECT_DOUBLE_EQ(agent.snapshot().raw[agent.layout().require("reward")], 1.0);
  EXPECT_DOUBLE_EQ(agent.snapshot().raw[agent.layout().require("action")], 0.0);  // home
}

TEST(Agent, RejectsBadParametersAndFrames) {
  EngineParameters p;
  p.stm.memLength_s = -1;
  EXPECT_THROW(Agent(p, 1), std::invalid_argument);
  Agent agent(EngineParameters{}, 1);
  SensorimotorFrame f;
  f.values.assign(10, 0.0);
  EXPECT_THROW(agent.step(f, false), std::invalid_argument);
}

TEST(Agent, MissingFaceIsNotTakenAsHiding) {
  Agent agent(*EngineParameters::preset("stm"), 1);
  for (int64_t s = 0; s < 10; ++s) {
    SensorimotorFrame f = frameAt(agent.layout(), s, true, false, 0.0);
    f.values[agent.layout().require("face_detected")] = SensorimotorFrame::missing();
    agent.step(f, false);
  }
  EXPECT_DOUBLE_EQ(agent.snapshot().hideScore, 0.0);
}

TEST(Random, SameSeedSameSequenceAndBounds) {
  Random a(5), b(5);
  for (int i = 0; i < 1000; ++i) {
    const double u = a.uniform();
    EXPECT_EQ(u, b.uniform());
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_LT(a.below(7), 7u);
    b.below(7);
  }
  EXPECT_NE(deriveSeed(1, 0), deriveSeed(1, 1));
  EXPECT_EQ(deriveSeed(1, 3), deriveSeed(1, 3));
}
