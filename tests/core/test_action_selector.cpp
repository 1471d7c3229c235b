#include <gtest/gtest.h>

#include <map>

#include "core/action_selector.h"

using namespace eiha::core;

namespace {

Neighbour neighbour(ExperienceId id, double d, double q, std::map<ActionId, uint32_t> counts) {
  Neighbour n;
  n.id = id;
  n.distance = d;
  n.value = q;
  for (auto [a, c] : counts) {
    n.actionCounts[static_cast<int>(a)] = c;
    n.mass += c;
  }
  return n;
}

// A: d 0.5, q 1, m 4 -> 1*4/0.25 = 16;  B: d 1, q 0.5, m 2 -> 1;  C: d 2, q 2, m 1 -> 2/4 = 0.5;
// D: d 3.5 > R = 3: not a candidate;  E: d 1, q -1, m 3 -> weight 0 but its mass counts.
// Random candidate: (4 + 2 + 1 + 3) * T^2 / R^2 = 10 * 9 / 9 = 10. Total 27.5.
std::vector<Neighbour> fixedList() {
  return {neighbour(1, 0.5, 1.0, {{ActionId::RightArmUp, 3}, {ActionId::LeftArmUp, 1}}),
          neighbour(2, 1.0, 0.5, {{ActionId::RightArmWave, 2}}),
          neighbour(3, 2.0, 2.0, {{ActionId::StartDrum, 1}}),
          neighbour(4, 3.5, 5.0, {{ActionId::HideFace, 9}}),
          neighbour(5, 1.0, -1.0, {{ActionId::NoOp, 3}})};
}

}  // namespace

TEST(ActionSelector, WeightsWorkedOutByHand) {
  ActionSelector selector(SelectorParameters{}, 1);
  const auto w = selector.weights(fixedList());
  ASSERT_EQ(w.neighbour.size(), 5u);
  EXPECT_DOUBLE_EQ(w.neighbour[0], 16.0);
  EXPECT_DOUBLE_EQ(w.neighbour[1], 1.0);
  EXPECT_DOUBLE_EQ(w.neighbour[2], 0.5);
  EXPECT_DOUBLE_EQ(w.neighbour[3], 0.0);
  EXPECT_DOUBLE_EQ(w.neighbour[4], 0.0);
  EXPECT_DOUBLE_EQ(w.random, 10.0);
  EXPECT_DOUBLE_EQ(w.total(), 27.5);
}

TEST(ActionSelector, ZeroDistanceGivesZeroWeight) {
  ActionSelector selector(SelectorParameters{}, 1);
  const auto w = selector.weights({neighbour(1, 0.0, 1.0, {{ActionId::Home, 2}})});
  EXPECT_DOUBLE_EQ(w.neighbour[0], 0.0);
  EXPECT_DOUBLE_EQ(w.random, 2.0);  // 2 * 9 / 9
}

// Empirical choice frequencies against the hand-computed probabilities (temperature held
// at 3, behaviour sets and the rest rule off so every draw has the same distribution):
// P(a) = sum_i (w_i / 27.5) * (count_i(a) / m_i) + (10 / 27.5) / 11.
TEST(ActionSelector, EmpiricalFrequenciesMatchTheWeights) {
  SelectorParameters p;
  p.temperatureStep = 0.0;
  p.behaviourSets = false;
  p.maxConsecutiveRest = 1 << 30;
  ActionSelector selector(p, 12345);
  const auto list = fixedList();
  const int draws = 200000;
  std::map<ActionId, int> seen;
  for (int i = 0; i < draws; ++i) ++seen[selector.select(list).action];

  const double uniformShare = (10.0 / 27.5) / 11.0;
  std::map<ActionId, double> expected;
  for (ActionId a : ActionRepertoire::all()) expected[a] = uniformShare;
  expected[ActionId::RightArmUp] += 16.0 / 27.5 * 0.75;
  expected[ActionId::LeftArmUp] += 16.0 / 27.5 * 0.25;
  expected[ActionId::RightArmWave] += 1.0 / 27.5;
  expected[ActionId::StartDrum] += 0.5 / 27.5;
  // e.g. right-arm-up: 0.436364 + 0.033058 = 0.469421
  EXPECT_NEAR(expected[ActionId::RightArmUp], 0.469421, 1e-6);
  for (ActionId a : ActionRepertoire::all()) {
    EXPECT_NEAR(static_cast<double>(seen[a]) / draws, expected[a], 0.005) << ActionRepertoire::name(a);
  }
}

// Without neighbours the random candidate is the only one: uniform over the allowed actions
// (all 11 with behaviour sets off): 1/11 = 0.0909 each.
TEST(ActionSelector, NoNeighboursMeansUniformAmongAllowed) {
  SelectorParameters p;
  p.behaviourSets = false;
  p.maxConsecutiveRest = 1 << 30;
  ActionSelector selector(p, 99);
  std::map<ActionId, int> seen;
  const int draws = 110000;
  for (int i = 0; i < draws; ++i) ++seen[selector.select({}).action];
  for (ActionId a : ActionRepertoire::all())
    EXPECT_NEAR(static_cast<double>(seen[a]) / draws, 1.0 / 11.0, 0.005) << ActionRepertoire::name(a);
  // With behaviour sets, the start of a trial allows every action but drum-hit.
  EXPECT_EQ(ActionSelector(SelectorParameters{}, 1).allowedAfter(std::nullopt).size(), 10u);
}

TEST(ActionSelector, BehaviourSets) {
  ActionSelector selector(SelectorParameters{}, 1);
  EXPECT_EQ(selector.allowedAfter(ActionId::HideFace), (std::vector<ActionId>{ActionId::Home, ActionId::NoOp}));
  const auto afterStart = selector.allowedAfter(ActionId::StartDrum);
  EXPECT_EQ(afterStart.size(), 11u);
  EXPECT_NE(std::find(afterStart.begin(), afterStart.end(), ActionId::DrumHit), afterStart.end());
  EXPECT_EQ(selector.allowedAfter(ActionId::DrumHit).size(), 11u);
  const auto afterWave = selector.allowedAfter(ActionId::RightArmWave);
  EXPECT_EQ(afterWave.size(), 10u);
  EXPECT_EQ(std::find(afterWave.begin(), afterWave.end(), ActionId::DrumHit), afterWave.end());

  SelectorParameters off;
  off.behaviourSets = false;
  EXPECT_EQ(ActionSelector(off, 1).allowedAfter(ActionId::HideFace).size(), 11u);
}

// A neighbour that only knows hide-face, then only home and no-op are allowed; its
// counts do not allow them, so the choice is uniform among {home, no-op}, and no-ops
// are looked through: after hide-face, no-op the set is still {home, no-op}.
TEST(ActionSelector, AfterHideFaceOnlyHomeOrNoOp) {
  SelectorParameters p;
  p.initialTemperature = 0.0;
  ActionSelector selector(p, 3);
  const std::vector<Neighbour> hider{neighbour(1, 0.5, 1.0, {{ActionId::HideFace, 5}})};
  ASSERT_EQ(selector.select(hider).action, ActionId::HideFace);
  for (int i = 0; i < 50; ++i) {
    const ActionId a = selector.select(hider).action;
    ASSERT_TRUE(a == ActionId::Home || a == ActionId::NoOp) << ActionRepertoire::name(a);
    if (a == ActionId::Home) break;
  }
}

TEST(ActionSelector, DrumHitOnlyAfterStartDrum) {
  SelectorParameters p;
  p.initialTemperature = 0.0;  // no random candidate
  ActionSelector selector(p, 5);
  const std::vector<Neighbour> drummer{
      neighbour(1, 0.5, 1.0, {{ActionId::DrumHit, 100}, {ActionId::StartDrum, 1}})};
  // drum-hit is not allowed yet, so the draw from the counts can only give start-drum.
  EXPECT_EQ(selector.select(drummer).action, ActionId::StartDrum);
  int hits = 0;
  for (int i = 0; i < 20; ++i) hits += selector.select(drummer).action == ActionId::DrumHit;
  EXPECT_GE(hits, 15);  // P(drum-hit) = 100/101 per draw once drumming
}

// More than 3 homes in a row: the 4th is replaced by a random other action.
TEST(ActionSelector, RepeatedRestIsReplaced) {
  SelectorParameters p;
  p.initialTemperature = 0.0;
  ActionSelector selector(p, 7);
  const std::vector<Neighbour> rester{neighbour(1, 0.5, 1.0, {{ActionId::Home, 10}})};
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 3; ++i) {
      const Selection s = selector.select(rester);
      EXPECT_EQ(s.action, ActionId::Home);
      EXPECT_FALSE(s.restReplaced);
    }
    const Selection s = selector.select(rester);
    EXPECT_NE(s.action, ActionId::Home);
    EXPECT_TRUE(s.restReplaced);
  }
}

TEST(ActionSelector, TemperatureFallsBy0001PerSelectionToItsFloor) {
  SelectorParameters p;
  p.initialTemperature = 0.005;
  ActionSelector selector(p, 1);
  EXPECT_DOUBLE_EQ(selector.temperature(), 0.005);
  selector.select({});
  EXPECT_NEAR(selector.temperature(), 0.004, 1e-12);
  for (int i = 0; i < 10; ++i) selector.select({});
  EXPECT_DOUBLE_EQ(selector.temperature(), 0.0);
}

TEST(ActionSelector, SameSeedSameChoices) {
  ActionSelector a(SelectorParameters{}, 42), b(SelectorParameters{}, 42), c(SelectorParameters{}, 43);
  const auto list = fixedList();
  int differ = 0;
  for (int i = 0; i < 200; ++i) {
    const auto x = a.select(list).action;
    EXPECT_EQ(x, b.select(list).action);
    differ += x != c.select(list).action;
  }
  EXPECT_GT(differ, 0);
}
