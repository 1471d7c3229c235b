#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/action_selector.h"
#include "core/random.h"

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

// ---------------------------------------------------------------------------
// Behaviour sets as the original ran them (IHA_ORIGINAL.md, "Action selection"):
//   SET0 (general, and at the start of a trial): every action but drum-hit (10 actions);
//   SET1 after hide-face: {home, no-op};
//   SET2 after start-drum and after drum-hit: {drum-hit, home, no-op} (no right-arm-down);
//   after any other action: SET0; a no-op changes nothing (the set in force stays).
// The sets below are written out by hand from that description.

namespace {

using ActionSet = std::set<ActionId>;

const ActionSet kAll{ActionId::Home,        ActionId::HideFace,     ActionId::NoOp,        ActionId::RightArmUp,
                     ActionId::LeftArmUp,   ActionId::RightArmDown, ActionId::LeftArmDown, ActionId::RightArmWave,
                     ActionId::LeftArmWave, ActionId::DrumHit,      ActionId::StartDrum};
const ActionSet kSet0{ActionId::Home,         ActionId::HideFace,    ActionId::NoOp,        ActionId::RightArmUp,
                      ActionId::LeftArmUp,    ActionId::RightArmDown, ActionId::LeftArmDown, ActionId::RightArmWave,
                      ActionId::LeftArmWave,  ActionId::StartDrum};
const ActionSet kSet1{ActionId::Home, ActionId::NoOp};
const ActionSet kSet2{ActionId::DrumHit, ActionId::Home, ActionId::NoOp};

// The allowed list as a set; fails the test if an action is listed twice.
ActionSet asSet(const std::vector<ActionId>& actions) {
  const ActionSet s(actions.begin(), actions.end());
  EXPECT_EQ(s.size(), actions.size()) << "an action is listed twice";
  return s;
}

std::string names(const ActionSet& s) {
  std::string text;
  for (ActionId a : s) text += std::string(ActionRepertoire::name(a)) + " ";
  return text;
}

// The as-run rule written independently of the selector: the set after `previous`
// (the last action that was not a no-op; nullopt at the start).
const ActionSet& expectedAsRun(std::optional<ActionId> previous) {
  if (previous == ActionId::HideFace) return kSet1;
  if (previous == ActionId::StartDrum || previous == ActionId::DrumHit) return kSet2;
  return kSet0;
}

// Temperature 0 (no random candidate): a single neighbour knowing only `action` makes
// the selector choose it whenever it is allowed.
SelectorParameters deterministic() {
  SelectorParameters p;
  p.initialTemperature = 0.0;
  return p;
}
void force(ActionSelector& selector, ActionId action) {
  const std::vector<Neighbour> only{neighbour(1, 0.5, 1.0, {{action, 1}})};
  ASSERT_EQ(selector.select(only).action, action) << ActionRepertoire::name(action);
}

}  // namespace

TEST(ActionSelector, BehaviourSetsAsRunAfterEveryAction) {
  ActionSelector selector(SelectorParameters{}, 1);
  EXPECT_EQ(asSet(selector.allowedAfter(std::nullopt)), kSet0);
  EXPECT_EQ(kSet0.size(), 10u);
  const std::map<ActionId, ActionSet> expected{
      {ActionId::Home, kSet0},         {ActionId::HideFace, kSet1},     {ActionId::NoOp, kSet0},
      {ActionId::RightArmUp, kSet0},   {ActionId::LeftArmUp, kSet0},    {ActionId::RightArmDown, kSet0},
      {ActionId::LeftArmDown, kSet0},  {ActionId::RightArmWave, kSet0}, {ActionId::LeftArmWave, kSet0},
      {ActionId::DrumHit, kSet2},      {ActionId::StartDrum, kSet2}};
  ASSERT_EQ(expected.size(), 11u);
  for (const auto& [previous, set] : expected)
    EXPECT_EQ(asSet(selector.allowedAfter(previous)), set)
        << "after " << ActionRepertoire::name(previous) << ": " << names(asSet(selector.allowedAfter(previous)));
  // A drumming turn is closed by home, not by right-arm-down.
  EXPECT_EQ(kSet2.count(ActionId::RightArmDown), 0u);
}

// A no-op keeps the set in force; any other action replaces it.
TEST(ActionSelector, NoOpKeepsTheBehaviourSetInForce) {
  struct Case {
    std::vector<ActionId> history;
    const ActionSet* expected;
    const char* what;
  };
  using A = ActionId;
  const std::vector<Case> cases{
      {{}, &kSet0, "start of trial"},
      {{A::NoOp}, &kSet0, "no-op at the start"},
      {{A::NoOp, A::NoOp}, &kSet0, "no-ops at the start"},
      {{A::StartDrum}, &kSet2, "start-drum"},
      {{A::StartDrum, A::NoOp}, &kSet2, "start-drum, no-op"},
      {{A::StartDrum, A::NoOp, A::NoOp}, &kSet2, "start-drum, no-op, no-op"},
      {{A::StartDrum, A::DrumHit}, &kSet2, "start-drum, drum-hit"},
      {{A::StartDrum, A::DrumHit, A::NoOp, A::DrumHit, A::NoOp}, &kSet2, "drumming with no-ops"},
      {{A::StartDrum, A::Home}, &kSet0, "start-drum, home"},
      {{A::StartDrum, A::NoOp, A::Home}, &kSet0, "start-drum, no-op, home"},
      {{A::StartDrum, A::DrumHit, A::Home, A::NoOp}, &kSet0, "drum turn closed by home, then no-op"},
      {{A::HideFace}, &kSet1, "hide-face"},
      {{A::HideFace, A::NoOp}, &kSet1, "hide-face, no-op"},
      {{A::HideFace, A::NoOp, A::NoOp, A::NoOp}, &kSet1, "hide-face, three no-ops"},
      {{A::HideFace, A::Home}, &kSet0, "hide-face, home"},
      {{A::HideFace, A::NoOp, A::Home, A::NoOp}, &kSet0, "hide-face, no-op, home, no-op"},
      {{A::RightArmWave, A::NoOp}, &kSet0, "right-arm-wave, no-op"},
      {{A::HideFace, A::Home, A::StartDrum, A::NoOp}, &kSet2, "back to drumming"},
  };
  for (const Case& c : cases) {
    ActionSelector selector(deterministic(), 11);
    for (ActionId a : c.history) force(selector, a);
    EXPECT_EQ(asSet(selector.allowedNow()), *c.expected) << c.what << ": " << names(asSet(selector.allowedNow()));
  }
  // Without no-op transparency the no-op itself is "the previous action": SET0.
  SelectorParameters opaque = deterministic();
  opaque.noOpTransparent = false;
  ActionSelector selector(opaque, 11);
  force(selector, ActionId::StartDrum);
  force(selector, ActionId::NoOp);
  EXPECT_EQ(asSet(selector.allowedNow()), kSet0);
}

// OpenAfterDrum (the rule before the as-run sets): after hide-face {home, no-op}; after
// start-drum and drum-hit every action (11); otherwise every action but drum-hit (10).
TEST(ActionSelector, OpenAfterDrumRule) {
  SelectorParameters p;
  p.behaviourSetRule = BehaviourSetRule::OpenAfterDrum;
  ActionSelector selector(p, 1);
  EXPECT_EQ(asSet(selector.allowedAfter(std::nullopt)), kSet0);
  for (ActionId previous : ActionRepertoire::all()) {
    const ActionSet& expected = previous == ActionId::HideFace                                   ? kSet1
                                : previous == ActionId::StartDrum || previous == ActionId::DrumHit ? kAll
                                                                                                   : kSet0;
    EXPECT_EQ(asSet(selector.allowedAfter(previous)), expected) << "after " << ActionRepertoire::name(previous);
  }
  // No-ops are looked through here too.
  SelectorParameters q = deterministic();
  q.behaviourSetRule = BehaviourSetRule::OpenAfterDrum;
  ActionSelector history(q, 2);
  force(history, ActionId::StartDrum);
  force(history, ActionId::NoOp);
  EXPECT_EQ(asSet(history.allowedNow()), kAll);
  force(history, ActionId::RightArmDown);  // allowed after start-drum in this rule only
  EXPECT_EQ(asSet(history.allowedNow()), kSet0);
}

TEST(ActionSelector, BehaviourSetsOffAllowEverything) {
  SelectorParameters p = deterministic();
  p.behaviourSets = false;
  ActionSelector selector(p, 1);
  EXPECT_EQ(asSet(selector.allowedAfter(std::nullopt)), kAll);
  for (ActionId previous : ActionRepertoire::all())
    EXPECT_EQ(asSet(selector.allowedAfter(previous)), kAll) << "after " << ActionRepertoire::name(previous);
  force(selector, ActionId::DrumHit);  // at the very start
  force(selector, ActionId::HideFace);
  force(selector, ActionId::RightArmWave);  // right after hide-face
  EXPECT_EQ(asSet(selector.allowedNow()), kAll);
}

// 20000 selections with the random candidate on (T stays 3) and neighbours whose counts
// lie mostly on actions the set in force forbids: every choice is in the set computed
// here from the history (expectedAsRun), and every set is visited.
TEST(ActionSelector, SelectionNeverLeavesTheAllowedSet) {
  SelectorParameters p;
  p.temperatureStep = 0.0;
  ActionSelector selector(p, 2024);
  const std::vector<Neighbour> list{
      // mostly drum-hit: forbidden in SET0 and SET1
      neighbour(1, 0.5, 1.0, {{ActionId::DrumHit, 60}, {ActionId::HideFace, 6}, {ActionId::StartDrum, 6}}),
      // mostly waves and arm-down: forbidden in SET1 and SET2
      neighbour(2, 0.5, 1.0, {{ActionId::RightArmWave, 40}, {ActionId::RightArmDown, 40}, {ActionId::NoOp, 1}}),
      // hide-face and start-drum only: forbidden in SET1 and SET2
      neighbour(3, 1.0, 1.0, {{ActionId::HideFace, 30}, {ActionId::StartDrum, 30}}),
  };
  std::optional<ActionId> lastNonNoOp;
  std::map<const ActionSet*, int> visits;
  std::map<ActionId, int> chosen;
  for (int i = 0; i < 20000; ++i) {
    const ActionSet& allowed = expectedAsRun(lastNonNoOp);
    ASSERT_EQ(asSet(selector.allowedNow()), allowed) << "draw " << i;
    const ActionId a = selector.select(list).action;
    ASSERT_EQ(allowed.count(a), 1u) << "draw " << i << ": " << ActionRepertoire::name(a) << " not in " << names(allowed);
    ++visits[&allowed];
    ++chosen[a];
    if (a != ActionId::NoOp) lastNonNoOp = a;
  }
  EXPECT_GT(visits[&kSet0], 1000);
  EXPECT_GT(visits[&kSet1], 1000);
  EXPECT_GT(visits[&kSet2], 1000);
  EXPECT_GT(chosen[ActionId::DrumHit], 0);
}

namespace {
// Pearson's chi-square of observed counts against equal expected counts.
double chiSquareUniform(const std::map<ActionId, int>& observed, const ActionSet& categories, int draws) {
  const double expected = static_cast<double>(draws) / static_cast<double>(categories.size());
  double chi2 = 0.0;
  for (ActionId a : categories) {
    const auto it = observed.find(a);
    const double o = it == observed.end() ? 0.0 : it->second;
    chi2 += (o - expected) * (o - expected) / expected;
  }
  return chi2;
}
}  // namespace

// A neighbour drawn (T = 0: always) whose counts hold no allowed action gives a choice
// uniform over the allowed set. Each draw uses a fresh selector brought into the set.
// Critical values of chi-square at p = 0.001: 2 degrees of freedom 13.82 (for 2 dof the
// tail is exp(-x/2): exp(-6.91) = 0.001), 9 degrees of freedom 27.88, 1 degree 10.83.
TEST(ActionSelector, NeighbourWithoutAllowedCountsGivesUniformChoice) {
  // SET2 after start-drum; the neighbour knows hide-face and right-arm-up only.
  // 30000 draws: 10000 expected for each of drum-hit, home, no-op (sd sqrt(30000/3*2/3) = 81.6).
  {
    const std::vector<Neighbour> forbidden{neighbour(1, 0.5, 1.0, {{ActionId::HideFace, 10}, {ActionId::RightArmUp, 5}})};
    const int draws = 30000;
    std::map<ActionId, int> seen;
    for (int i = 0; i < draws; ++i) {
      ActionSelector selector(deterministic(), deriveSeed(77, static_cast<uint64_t>(i)));
      force(selector, ActionId::StartDrum);
      const Selection s = selector.select(forbidden);
      ASSERT_EQ(s.neighbourIndex, 0);
      ++seen[s.action];
    }
    EXPECT_EQ(seen.size(), 3u);
    for (ActionId a : kSet2) {
      EXPECT_GT(seen[a], 10000 - 400) << ActionRepertoire::name(a);  // about 4.9 sd
      EXPECT_LT(seen[a], 10000 + 400) << ActionRepertoire::name(a);
    }
    EXPECT_LT(chiSquareUniform(seen, kSet2, draws), 13.82);
  }
  // SET0 at the start; the neighbour knows drum-hit only: uniform over the 10 actions of SET0,
  // 2000 expected each of 20000 draws.
  {
    const std::vector<Neighbour> drummer{neighbour(1, 0.5, 1.0, {{ActionId::DrumHit, 50}})};
    const int draws = 20000;
    std::map<ActionId, int> seen;
    for (int i = 0; i < draws; ++i) {
      ActionSelector selector(deterministic(), deriveSeed(78, static_cast<uint64_t>(i)));
      ++seen[selector.select(drummer).action];
    }
    EXPECT_EQ(seen.count(ActionId::DrumHit), 0u);
    EXPECT_EQ(seen.size(), 10u);
    EXPECT_LT(chiSquareUniform(seen, kSet0, draws), 27.88);
  }
  // SET1 after hide-face; the neighbour knows drum-hit and waves: home or no-op, 5000 each of 10000.
  {
    const std::vector<Neighbour> other{neighbour(1, 0.5, 1.0, {{ActionId::DrumHit, 5}, {ActionId::LeftArmWave, 5}})};
    const int draws = 10000;
    std::map<ActionId, int> seen;
    for (int i = 0; i < draws; ++i) {
      ActionSelector selector(deterministic(), deriveSeed(79, static_cast<uint64_t>(i)));
      force(selector, ActionId::HideFace);
      ++seen[selector.select(other).action];
    }
    EXPECT_EQ(seen.size(), 2u);
    EXPECT_LT(chiSquareUniform(seen, kSet1, draws), 10.83);
  }
}

// The counts are restricted to the allowed set and renormalised: in SET2 a neighbour with
// drum-hit 2, home 1, hide-face 100, right-arm-down 100 gives drum-hit 2/3, home 1/3,
// no-op never. 30000 draws: 20000 / 10000 expected, chi-square (1 dof) =
// (o_hit - 20000)^2 / 20000 + (o_home - 10000)^2 / 10000 < 10.83.
TEST(ActionSelector, CountsAreRestrictedToTheAllowedSetAndRenormalised) {
  const std::vector<Neighbour> list{neighbour(
      1, 0.5, 1.0,
      {{ActionId::DrumHit, 2}, {ActionId::Home, 1}, {ActionId::HideFace, 100}, {ActionId::RightArmDown, 100}})};
  const int draws = 30000;
  std::map<ActionId, int> seen;
  for (int i = 0; i < draws; ++i) {
    ActionSelector selector(deterministic(), deriveSeed(80, static_cast<uint64_t>(i)));
    force(selector, ActionId::StartDrum);
    ++seen[selector.select(list).action];
  }
  EXPECT_EQ(seen[ActionId::DrumHit] + seen[ActionId::Home], draws);
  const double hit = seen[ActionId::DrumHit], home = seen[ActionId::Home];
  const double chi2 = (hit - 20000) * (hit - 20000) / 20000 + (home - 10000) * (home - 10000) / 10000;
  EXPECT_LT(chi2, 10.83) << "drum-hit " << hit << ", home " << home;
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
  // Drumming (SET2 = {drum-hit, home, no-op}): start-drum is not allowed any more, so of
  // the counts only drum-hit's 100 remain: P(drum-hit) = 100/100 = 1, and after a drum-hit
  // SET2 stays in force.
  int hits = 0;
  for (int i = 0; i < 20; ++i) hits += selector.select(drummer).action == ActionId::DrumHit;
  EXPECT_EQ(hits, 20);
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
