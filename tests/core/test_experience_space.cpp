#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "core/experience_space.h"

using namespace eiha::core;

namespace {

ExperienceParameters small() {
  ExperienceParameters p;
  p.horizon = 2;
  p.granularity = 1;
  p.actionGap = 0;
  p.futureHorizon = 4;
  p.valueDecay = 0.0;
  p.mergeEnabled = false;
  p.forgetEnabled = false;
  return p;
}

const std::vector<uint8_t> kFrame{0};

}  // namespace

// h = 20, G = 2: the first experience needs 20 frames (steps 0..19), then one every 2 frames.
TEST(ExperienceSpace, CreatesAnExperienceEveryGFramesOnceHFramesExist) {
  ExperienceParameters p;
  p.forgetEnabled = false;
  p.mergeEnabled = false;
  ExperienceSpace space(p, 1);
  std::vector<int64_t> createdAt;
  for (int64_t step = 0; step < 26; ++step) {
    auto r = space.addFrame(step, {static_cast<uint8_t>(step % 8)}, 1.0, ActionId::Home);
    if (r.created) createdAt.push_back(step);
  }
  EXPECT_EQ(createdAt, (std::vector<int64_t>{19, 21, 23, 25}));
  EXPECT_EQ(space.size(), 4u);
  const Experience* first = space.find(1);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->createdStep, 19);
  EXPECT_EQ(first->window.horizon(), 20u);
  EXPECT_EQ(first->window.at(0, 0), 0);   // step 0 -> 0 % 8
  EXPECT_EQ(first->window.at(0, 19), 3);  // step 19 -> 19 % 8
}

// MAX rule, FH = 4: value = reward of largest magnitude (sign kept) among the rewards of
// steps c .. c+3. Rewards by step: 0.1, 0.2, -0.9, 0.5, 0.3, 1.0, 0.0.
// e1 (c = 1): {0.2, -0.9, 0.5, 0.3} -> -0.9; e2 (c = 2): {-0.9, 0.5, 0.3, 1.0} -> 1.0;
// e3 (c = 3): {0.5, 0.3, 1.0, 0.0} -> 1.0.
TEST(ExperienceSpace, FutureValueTakesTheLargestMagnitudeRewardOverTheFutureHorizon) {
  ExperienceSpace space(small(), 1);
  const double rewards[] = {0.1, 0.2, -0.9, 0.5, 0.3, 1.0, 0.0, 0.0};
  for (int64_t step = 0; step < 8; ++step) space.addFrame(step, kFrame, rewards[step], ActionId::Home);
  EXPECT_DOUBLE_EQ(space.find(1)->value, -0.9);
  EXPECT_DOUBLE_EQ(space.find(2)->value, 1.0);
  EXPECT_DOUBLE_EQ(space.find(3)->value, 1.0);
}

// Decay 0.01 per frame: an experience created with value 0.5 and later rewards 0 is at
// 0.5 - 5 * 0.01 = 0.45 five frames later.
TEST(ExperienceSpace, ValuesDecayEveryFrame) {
  ExperienceParameters p = small();
  p.valueDecay = 0.01;
  p.valueDecayClock = DecayClock::Frame;
  ExperienceSpace space(p, 1);
  space.addFrame(0, kFrame, 0.0, ActionId::Home);
  space.addFrame(1, kFrame, 0.5, ActionId::Home);  // e1 created, value 0.5
  for (int64_t step = 2; step <= 6; ++step) space.addFrame(step, kFrame, 0.0, ActionId::Home);
  EXPECT_NEAR(space.find(1)->value, 0.45, 1e-12);
}

// The original's clock: values decay by 0.001 each time an experience is created, i.e. every
// G frames, not every frame. h = 2, G = 3: experiences are made when 2, 5, 8, 11, 14 frames
// have been seen, i.e. at steps 1, 4, 7, 10, 13. e1 (step 1) starts at 0.5 (its reward); the
// later rewards are 0, which never beat 0.5 in magnitude (MAX rule).
//   per experience: decays at steps 4, 7, 10 -> after step 10: 0.5 - 3 * 0.001 = 0.497, the
//                   same after steps 11 and 12 (no experience made), 0.496 after step 13;
//   per frame:      decays at steps 2..10 (9 frames) -> 0.5 - 9 * 0.001 = 0.491, 0.488 after 13.
// An experience does not decay at the step it is made: e2 (step 4, reward 0.3) is 0.3 then.
TEST(ExperienceSpace, ValuesDecayOncePerCreatedExperience) {
  for (DecayClock clock : {DecayClock::Experience, DecayClock::Frame}) {
    const bool perExperience = clock == DecayClock::Experience;
    SCOPED_TRACE(perExperience ? "per experience" : "per frame");
    ExperienceParameters p = small();
    p.horizon = 2;
    p.granularity = 3;
    p.futureHorizon = 100;
    p.valueDecay = 0.001;
    p.valueDecayClock = clock;
    ExperienceSpace space(p, 1);
    std::vector<int64_t> createdAt;
    std::map<int64_t, double> e1After;
    for (int64_t step = 0; step <= 13; ++step) {
      const double reward = step == 1 ? 0.5 : step == 4 ? 0.3 : 0.0;
      if (space.addFrame(step, kFrame, reward, ActionId::Home).created) createdAt.push_back(step);
      e1After[step] = space.find(1) ? space.find(1)->value : -99.0;
      if (step == 4) EXPECT_DOUBLE_EQ(space.find(2)->value, 0.3);
    }
    EXPECT_EQ(createdAt, (std::vector<int64_t>{1, 4, 7, 10, 13}));
    EXPECT_DOUBLE_EQ(e1After[1], 0.5);
    if (perExperience) {
      EXPECT_NEAR(e1After[3], 0.5, 1e-12);
      EXPECT_NEAR(e1After[4], 0.499, 1e-12);
      EXPECT_NEAR(e1After[10], 0.497, 1e-12);
      EXPECT_NEAR(e1After[12], 0.497, 1e-12);
      EXPECT_NEAR(e1After[13], 0.496, 1e-12);
      EXPECT_NEAR(space.find(2)->value, 0.3 - 3 * 0.001, 1e-12);  // steps 7, 10, 13
    } else {
      EXPECT_NEAR(e1After[3], 0.498, 1e-12);
      EXPECT_NEAR(e1After[10], 0.491, 1e-12);
      EXPECT_NEAR(e1After[13], 0.488, 1e-12);
      EXPECT_NEAR(space.find(2)->value, 0.3 - 9 * 0.001, 1e-12);  // steps 5..13
    }
  }
}

// With the defaults (h = 20, G = 2, decay 0.001 per experience created) a value falls by
// 0.005 per second at 10 Hz: e1 is made at step 19 with reward 0.8; 40 frames later (step
// 59, 4 s) 20 experiences have been made (steps 21, 23, ..., 59): 0.8 - 20 * 0.001 = 0.78.
// Per frame it would have been 0.8 - 40 * 0.001 = 0.76.
TEST(ExperienceSpace, DefaultDecayIsFiveThousandthsPerSecond) {
  ExperienceParameters p;
  EXPECT_EQ(p.valueDecayClock, DecayClock::Experience);
  p.mergeEnabled = false;
  p.forgetEnabled = false;
  for (DecayClock clock : {DecayClock::Experience, DecayClock::Frame}) {
    p.valueDecayClock = clock;
    ExperienceSpace space(p, 1);
    for (int64_t step = 0; step <= 59; ++step)
      space.addFrame(step, {static_cast<uint8_t>(step % 3)}, step == 19 ? 0.8 : 0.0, ActionId::Home);
    ASSERT_NE(space.find(1), nullptr);
    EXPECT_EQ(space.find(1)->createdStep, 19);
    EXPECT_NEAR(space.find(1)->value, clock == DecayClock::Experience ? 0.78 : 0.76, 1e-12);
  }
}

// Gap 2, one experience per frame: the action executing when e(n) is made is credited to e(n-2).
TEST(ExperienceSpace, ActionCreditGoesToTheExperienceTwoBack) {
  ExperienceParameters p = small();
  p.horizon = 1;
  p.actionGap = 2;
  ExperienceSpace space(p, 1);
  const ActionId executing[] = {ActionId::Home, ActionId::HideFace, ActionId::DrumHit, ActionId::RightArmWave,
                                ActionId::NoOp};
  for (int64_t step = 0; step < 5; ++step) space.addFrame(step, kFrame, 1.0, executing[step]);
  // e1..e5 made at steps 0..4; e1 gets the action of step 2, e2 of step 3, e3 of step 4.
  EXPECT_EQ(space.find(1)->actionCounts[static_cast<int>(ActionId::DrumHit)], 1u);
  EXPECT_EQ(space.find(1)->mass(), 1u);
  EXPECT_EQ(space.find(2)->actionCounts[static_cast<int>(ActionId::RightArmWave)], 1u);
  EXPECT_EQ(space.find(3)->actionCounts[static_cast<int>(ActionId::NoOp)], 1u);
  EXPECT_EQ(space.find(4)->mass(), 0u);
  EXPECT_EQ(space.find(5)->mass(), 0u);
}

// Forgetting: settled (age >= FH) experiences with value < 0.4 are deleted.
// e1 made at step 1 with 0.61, decay 0.04: age 4 -> 0.45, age 5 -> 0.41, age 6 -> 0.37 < 0.4.
TEST(ExperienceSpace, ForgetsSettledExperiencesOfLowValue) {
  ExperienceParameters p = small();
  p.valueDecay = 0.04;
  p.valueDecayClock = DecayClock::Frame;  // only e1 is ever created, so decay by the frame
  p.forgetEnabled = true;
  p.horizon = 2;
  p.granularity = 100;  // only e1
  ExperienceSpace space(p, 1);
  space.addFrame(0, kFrame, 0.0, ActionId::Home);
  space.addFrame(1, kFrame, 0.61, ActionId::Home);
  std::optional<int64_t> forgottenAt;
  for (int64_t step = 2; step <= 8; ++step) {
    auto r = space.addFrame(step, kFrame, 0.0, ActionId::Home);
    for (const auto& c : r.changes)
      if (c.kind == ExperienceChange::Kind::Forgotten && c.id == 1) forgottenAt = c.step;
  }
  ASSERT_TRUE(forgottenAt.has_value());
  EXPECT_EQ(*forgottenAt, 7);  // created at 1, age 6
  EXPECT_EQ(space.find(1), nullptr);
}

TEST(ExperienceSpace, ForgetsAtSettlingWhenTheValueIsAlreadyLow) {
  ExperienceParameters p = small();
  p.forgetEnabled = true;
  ExperienceSpace space(p, 1);
  space.addFrame(0, kFrame, 0.3, ActionId::Home);
  auto r1 = space.addFrame(1, kFrame, 0.3, ActionId::Home);  // e1, value 0.3
  ASSERT_TRUE(r1.created);
  for (int64_t step = 2; step < 5; ++step) space.addFrame(step, kFrame, 0.3, ActionId::Home);
  EXPECT_NE(space.find(1), nullptr);                            // age 3: still young
  auto r = space.addFrame(5, kFrame, 0.3, ActionId::Home);     // age 4 = FH: settles, 0.3 < 0.4
  EXPECT_EQ(space.find(1), nullptr);
  ASSERT_FALSE(r.changes.empty());
  EXPECT_EQ(r.changes.front().kind, ExperienceChange::Kind::Forgotten);
  EXPECT_DOUBLE_EQ(r.changes.front().value, 0.3);
}

// Identical windows (distance 0 < 0.2) merge when the newer one settles: the older absorbs
// it, action counts add, value = max of both (the original's rule, MergeValue::Max).
TEST(ExperienceSpace, MergesCloseExperiencesIntoTheOlderOne) {
  ExperienceParameters p = small();
  p.horizon = 2;
  p.granularity = 2;
  p.futureHorizon = 2;
  p.mergeEnabled = true;
  p.mergeValue = MergeValue::Max;
  ExperienceSpace space(p, 1);
  // e1 at step 1 (credited home), e2 at step 3 (credited right-arm-wave), same content.
  const ActionId executing[] = {ActionId::Home, ActionId::Home, ActionId::Home, ActionId::RightArmWave,
                                ActionId::Home, ActionId::Home};
  const double rewards[] = {0.0, 0.7, 0.0, 0.9, 0.0, 0.0};
  std::vector<ExperienceChange> merges;
  for (int64_t step = 0; step < 6; ++step) {
    auto r = space.addFrame(step, kFrame, rewards[step], executing[step]);
    for (const auto& c : r.changes)
      if (c.kind == ExperienceChange::Kind::Merged) merges.push_back(c);
  }
  // e2 settles at step 5 (age 2) and is absorbed by e1.
  ASSERT_EQ(merges.size(), 1u);
  EXPECT_EQ(merges[0].id, 2);
  EXPECT_EQ(merges[0].into, 1);
  EXPECT_EQ(merges[0].step, 5);
  EXPECT_DOUBLE_EQ(merges[0].value, 0.9);      // e2's final value
  EXPECT_DOUBLE_EQ(merges[0].intoValue, 0.9);  // e1 after absorbing: max(0.7, 0.9)
  EXPECT_EQ(merges[0].intoActionCounts[static_cast<int>(ActionId::RightArmWave)], 1u);
  EXPECT_EQ(merges[0].actionCounts[static_cast<int>(ActionId::RightArmWave)], 1u);
  const Experience* e1 = space.find(1);
  ASSERT_NE(e1, nullptr);
  EXPECT_EQ(space.find(2), nullptr);
  EXPECT_EQ(e1->actionCounts[static_cast<int>(ActionId::Home)], 1u);
  EXPECT_EQ(e1->actionCounts[static_cast<int>(ActionId::RightArmWave)], 1u);
  // e1: 0.7 (step 1), young at step 2 only (FH = 2): |0| < 0.7 -> 0.7.
  // e2: 0.9 (step 3), step 4 -> 0.9. Merged value = max = 0.9.
  EXPECT_DOUBLE_EQ(e1->value, 0.9);
  EXPECT_EQ(space.resolve(2), std::optional<ExperienceId>(1));
}

// The same two experiences with the default MergeValue::Mean: e1 (0.7) absorbs e2 (0.9) at
// step 5 and takes the mean, (0.7 + 0.9) / 2 = 0.8.
TEST(ExperienceSpace, MergeTakesTheMeanValueByDefault) {
  EXPECT_EQ(ExperienceParameters{}.mergeValue, MergeValue::Mean);
  ExperienceParameters p = small();
  p.horizon = 2;
  p.granularity = 2;
  p.futureHorizon = 2;
  p.mergeEnabled = true;
  ExperienceSpace space(p, 1);
  const double rewards[] = {0.0, 0.7, 0.0, 0.9, 0.0, 0.0};
  std::vector<ExperienceChange> merges;
  for (int64_t step = 0; step < 6; ++step)
    for (const auto& c : space.addFrame(step, kFrame, rewards[step], ActionId::Home).changes)
      if (c.kind == ExperienceChange::Kind::Merged) merges.push_back(c);
  ASSERT_EQ(merges.size(), 1u);
  EXPECT_EQ(merges[0].id, 2);
  EXPECT_EQ(merges[0].into, 1);
  EXPECT_DOUBLE_EQ(merges[0].value, 0.9);
  EXPECT_DOUBLE_EQ(merges[0].intoValue, 0.8);
  EXPECT_DOUBLE_EQ(space.find(1)->value, 0.8);
}

// A settling experience below the forget threshold (e2: 0.3 < 0.4) next to a settled one
// (e1: 0.7): by default it merges first and revises e1 to (0.7 + 0.3) / 2 = 0.5; with
// forgetBeforeMerge (as run) it is forgotten and e1 keeps 0.7.
TEST(ExperienceSpace, PoorSettlingExperienceMergesUnlessForgottenFirst) {
  for (bool forgetFirst : {false, true}) {
    SCOPED_TRACE(forgetFirst ? "forget before merge" : "merge first");
    ExperienceParameters p = small();
    p.horizon = 2;
    p.granularity = 2;
    p.futureHorizon = 2;
    p.mergeEnabled = true;
    p.forgetEnabled = true;
    p.forgetBeforeMerge = forgetFirst;
    ExperienceSpace space(p, 1);
    const double rewards[] = {0.0, 0.7, 0.0, 0.3, 0.0, 0.0};
    std::vector<ExperienceChange::Kind> changesOfE2;
    for (int64_t step = 0; step < 6; ++step)
      for (const auto& c : space.addFrame(step, kFrame, rewards[step], ActionId::Home).changes)
        if (c.id == 2) changesOfE2.push_back(c.kind);
    ASSERT_EQ(changesOfE2.size(), 2u);
    EXPECT_EQ(changesOfE2[0], ExperienceChange::Kind::Created);
    EXPECT_EQ(changesOfE2[1], forgetFirst ? ExperienceChange::Kind::Forgotten : ExperienceChange::Kind::Merged);
    EXPECT_EQ(space.find(2), nullptr);
    ASSERT_NE(space.find(1), nullptr);
    EXPECT_DOUBLE_EQ(space.find(1)->value, forgetFirst ? 0.7 : 0.5);
  }
}

// Neighbours are only settled experiences, nearest first.
TEST(ExperienceSpace, NeighboursAreSettledExperiencesOnly) {
  ExperienceParameters p = small();
  p.horizon = 2;
  p.granularity = 1;
  p.futureHorizon = 3;
  ExperienceSpace space(p, 1);
  for (int64_t step = 0; step < 6; ++step) space.addFrame(step, {static_cast<uint8_t>(step % 2)}, 1.0, ActionId::Home);
  // Step 5: e5 is current; settled: age >= 3 -> e1 (c=1), e2 (c=2). e3 (c=3) has age 2.
  ASSERT_EQ(space.current(), std::optional<ExperienceId>(5));
  const auto list = space.neighbours();
  ASSERT_EQ(list.size(), 2u);
  // Windows alternate (0,1)/(1,0): all pairwise distances are 0, so ties go by id.
  EXPECT_EQ(list[0].id, 1);
  EXPECT_EQ(list[1].id, 2);
  EXPECT_DOUBLE_EQ(list[0].distance, 0.0);
}

TEST(ExperienceSpace, RejectsNonConsecutiveSteps) {
  ExperienceSpace space(small(), 1);
  space.addFrame(0, kFrame, 0.0, ActionId::Home);
  EXPECT_THROW(space.addFrame(2, kFrame, 0.0, ActionId::Home), std::invalid_argument);
  EXPECT_THROW(space.addFrame(1, {0, 1}, 0.0, ActionId::Home), std::invalid_argument);
}
