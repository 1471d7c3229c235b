#include <gtest/gtest.h>

#include "core/agent.h"
#include "core/engine_parameters.h"
#include "core/short_term_memory.h"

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
  EXPECT_EQ(p.layout.bins, 8);  // the paper's 8 bins
  // Where the paper is silent: as the original ran.
  EXPECT_EQ(p.experience.valueDecayClock, DecayClock::Experience);
  EXPECT_TRUE(p.selector.behaviourSets);
  EXPECT_EQ(p.selector.behaviourSetRule, BehaviourSetRule::AsRun);
  EXPECT_TRUE(p.selector.noOpTransparent);
  EXPECT_EQ(p.motivation.faceResponse, FaceResponse::Presence);
  EXPECT_DOUBLE_EQ(p.motivation.faceWeight, 0.0);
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
  EXPECT_EQ(EngineParameters::presetNames(),
            (std::vector<std::string>{"stm", "truncated", "none", "original-stm", "original-truncated", "original-none"}));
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

// "original-<condition>": everything as the original ran (IHA_ORIGINAL.md): 5 bins,
// action and reward as experience variables, the original reward (gaze 0.5 smoothed
// by 0.5, drum 0.33, hide 0.33, habituating face 0.25, clipped to [0, 1]), the
// STM at resolution 20 on a 10 Hz input, and merging with the max rule, forgetting first.
TEST(EngineParameters, OriginalPresets) {
  for (const std::string condition : {"stm", "truncated", "none"}) {
    SCOPED_TRACE(condition);
    const auto original = EngineParameters::preset("original-" + condition);
    const auto paper = EngineParameters::preset(condition);
    ASSERT_TRUE(original && paper);
    EXPECT_EQ(original->layout.bins, 5);
    EXPECT_TRUE(original->layout.actionAndRewardVariables);
    const MotivationParameters& m = original->motivation;
    EXPECT_DOUBLE_EQ(m.attentionWeight, 0.5);
    EXPECT_DOUBLE_EQ(m.hideWeight, 0.33);
    EXPECT_DOUBLE_EQ(m.drumWeight, 0.33);
    EXPECT_DOUBLE_EQ(m.faceWeight, 0.25);
    EXPECT_EQ(m.faceResponse, FaceResponse::Habituating);
    EXPECT_DOUBLE_EQ(m.attentionSmoothing, 0.5);
    EXPECT_TRUE(m.clip);
    EXPECT_DOUBLE_EQ(m.clipMin, 0.0);
    EXPECT_DOUBLE_EQ(m.clipMax, 1.0);
    EXPECT_EQ(m, MotivationParameters::original());
    EXPECT_DOUBLE_EQ(original->stm.resolution_hz, 20.0);
    // Merging as run: the larger value is kept, a poor settling experience is forgotten first.
    EXPECT_EQ(original->experience.mergeValue, MergeValue::Max);
    EXPECT_TRUE(original->experience.forgetBeforeMerge);
    EXPECT_EQ(paper->experience.mergeValue, MergeValue::Mean);
    EXPECT_FALSE(paper->experience.forgetBeforeMerge);
    EXPECT_EQ(original->stm.enabled, paper->stm.enabled);
    EXPECT_DOUBLE_EQ(original->stm.memLength_s, paper->stm.memLength_s);
    EXPECT_TRUE(original->validate().empty());
    EXPECT_EQ(EngineParameters::asRun(condition), *original);
    // Nothing else differs from the paper's condition.
    EngineParameters back = *original;
    back.layout = LayoutParameters{};
    back.motivation = MotivationParameters{};
    back.stm.resolution_hz = 10.0;
    back.experience.mergeValue = MergeValue::Mean;
    back.experience.forgetBeforeMerge = false;
    EXPECT_EQ(back, *paper);
  }
  // Memory length in samples: resolution * mem_length = 20 * 4 = 80 (STM), 20 * 1 = 20 (truncated);
  // the paper's 10 Hz: 40 and 10.
  EXPECT_EQ(EngineParameters::preset("original-stm")->stm.windowSamples(), 80);
  EXPECT_EQ(EngineParameters::preset("original-truncated")->stm.windowSamples(), 20);
  EXPECT_EQ(EngineParameters::preset("stm")->stm.windowSamples(), 40);
  EXPECT_EQ(EngineParameters::preset("truncated")->stm.windowSamples(), 10);
  EXPECT_FALSE(EngineParameters::preset("original-long").has_value());
  EXPECT_FALSE(EngineParameters::preset("original-").has_value());
  EXPECT_FALSE(EngineParameters::preset("original").has_value());
}

// The hide thresholds of the original STM, in samples: resolution * min_time = 20 * 0.5 = 10
// and resolution * max_time = 20 * 2.5 = 50. A human hiding for k samples (face not seen,
// robot not hiding) scores (k + 0) / L only when 10 < k < 50: k = 10 -> 0, k = 11 ->
// 11/80 = 0.1375, k = 49 -> 49/80 = 0.6125, k = 50 -> 0 (STM, L = 80). Truncated (L = 20):
// k = 11 -> 11/20 = 0.55, and from k = 20 on the window holds 20 hidden samples: 20/20 = 1.
TEST(EngineParameters, OriginalStmThresholdsAreTenAndFiftySamples) {
  auto hideAfter = [](const std::string& preset, int k) {
    ShortTermMemory stm(EngineParameters::preset(preset)->stm);
    EngagementScores scores;
    StmInput hidden;
    hidden.faceDetected = false;
    for (int i = 0; i < k; ++i) scores = stm.update(hidden);
    return scores.hide;
  };
  EXPECT_DOUBLE_EQ(hideAfter("original-stm", 10), 0.0);
  EXPECT_DOUBLE_EQ(hideAfter("original-stm", 11), 0.1375);
  EXPECT_DOUBLE_EQ(hideAfter("original-stm", 49), 0.6125);
  EXPECT_DOUBLE_EQ(hideAfter("original-stm", 50), 0.0);
  EXPECT_DOUBLE_EQ(hideAfter("original-truncated", 10), 0.0);
  EXPECT_DOUBLE_EQ(hideAfter("original-truncated", 11), 0.55);
  EXPECT_DOUBLE_EQ(hideAfter("original-truncated", 20), 1.0);
  EXPECT_DOUBLE_EQ(hideAfter("original-truncated", 30), 1.0);
  EXPECT_DOUBLE_EQ(hideAfter("original-none", 20), 0.0);  // module off
  // The paper's STM at 10 Hz: thresholds 5 and 25 samples, L = 40: k = 6 -> 6/40 = 0.15.
  EXPECT_DOUBLE_EQ(hideAfter("stm", 5), 0.0);
  EXPECT_DOUBLE_EQ(hideAfter("stm", 6), 0.15);
  EXPECT_DOUBLE_EQ(hideAfter("stm", 25), 0.0);
}

TEST(EngineParameters, BinsAreValidated) {
  for (int bins : {2, 5, 8, 16}) {
    EngineParameters p;
    p.layout.bins = bins;
    EXPECT_TRUE(p.validate().empty()) << bins;
  }
  EngineParameters p;
  p.layout.bins = 1;
  EXPECT_EQ(p.validate(), (std::vector<std::string>{"layout.bins must be 2..16 (got 1)"}));
  p.layout.bins = 17;
  EXPECT_EQ(p.validate(), (std::vector<std::string>{"layout.bins must be 2..16 (got 17)"}));
  p.layout.bins = 0;
  p.stm.memLength_s = -1;
  const auto problems = p.validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], "layout.bins must be 2..16 (got 0)");
  EXPECT_EQ(problems[1], "stm.mem_length_s must be > 0 s (got -1)");
}

// The agent of an original preset quantises its 107 + 2 variables (action, reward) into
// 5 bins each; the paper's conditions use 107 variables with 8 bins.
TEST(EngineParameters, OriginalPresetAgentHasFiveBinsAndActionAndReward) {
  const Agent original(*EngineParameters::preset("original-stm"), 1);
  ASSERT_EQ(original.layout().size(), 109u);
  EXPECT_TRUE(original.layout().indexOf("action").has_value());
  EXPECT_TRUE(original.layout().indexOf("reward").has_value());
  for (const SensorVariable& v : original.layout().variables()) EXPECT_EQ(v.bins, 5) << v.name;
  const Agent paper(*EngineParameters::preset("stm"), 1);
  ASSERT_EQ(paper.layout().size(), 107u);
  for (const SensorVariable& v : paper.layout().variables()) EXPECT_EQ(v.bins, 8) << v.name;
}
