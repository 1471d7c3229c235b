// The turns proposed from a log as coded events, and the study tables'
// ordering and tests, on small cases worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/interim_proposed_turns.h"
#include "core/analysis/study_results.h"

using namespace eiha::core;

namespace {

RobotActionRecord act(ActionId a, int64_t start, int64_t end) { return {a, start, end}; }

// Robot: a peek-a-boo turn (hide-face, home) 0-2 s, a no-op, a wave 3-4 s
// (breaks runs: other robot action), a stray home 4-5 s (a rest), a drumming
// turn 5-8 s (start-drum, two hits, arm down), then a hide-face 9-10 s left
// unfinished at the end (not proposed, as analyseTurns does not count it).
InteractionLog sampleLog() {
  InteractionLog log;
  log.actions = {act(ActionId::HideFace, 0, 1000),     act(ActionId::Home, 1000, 2000),
                 act(ActionId::NoOp, 2000, 2500),      act(ActionId::RightArmWave, 3000, 4000),
                 act(ActionId::Home, 4000, 5000),      act(ActionId::StartDrum, 5000, 6000),
                 act(ActionId::DrumHit, 6000, 6500),   act(ActionId::DrumHit, 6500, 7000),
                 act(ActionId::RightArmDown, 7000, 8000), act(ActionId::HideFace, 9000, 10000),
                 act(ActionId::NoOp, 10000, 10500)};
  log.humanTurns = {{Behaviour::Peekaboo, 2100, 3000}, {Behaviour::Drumming, 8100, 9000}};
  return log;
}

}  // namespace

TEST(InterimProposedTurns, TurnsOtherActionsAndHumanTurnsByHand) {
  const auto events = interimProposedTurns(sampleLog());
  EXPECT_EQ(events, (std::vector<LabelledInterval>{{"robot peek-a-boo turn", 0, 2000},
                                                   {"human peek-a-boo turn", 2100, 3000},
                                                   {"other robot action", 3000, 4000},
                                                   {"robot drumming turn", 5000, 8000},
                                                   {"human drumming turn", 8100, 9000}}));
  // Without the rest rule the stray home is an other robot action too.
  TurnCriterion strict;
  strict.strayHomeIsRest = false;
  const auto strictEvents = interimProposedTurns(sampleLog(), strict);
  ASSERT_EQ(strictEvents.size(), 6u);
  EXPECT_EQ(strictEvents[3], (LabelledInterval{"other robot action", 4000, 5000}));
}

TEST(StudyResults, ReferenceFirstThenThePapersOrderThenByName) {
  auto row = [](int64_t id, const char* condition, bool learned, double time) {
    TrialResultRow r;
    r.trialId = id;
    r.condition = condition;
    r.behaviours[0] = {learned, learned ? std::optional<double>(time) : std::nullopt, 1, 1, 1};
    return r;
  };
  const std::vector<TrialResultRow> rows = {row(4, "zeta", true, 5), row(1, "none", false, 0), row(3, "stm", true, 10),
                                            row(2, "stm", true, 20), row(5, "alpha", true, 7)};
  const StudyResults r = buildStudyResults(rows);
  EXPECT_EQ(r.conditions, (std::vector<std::string>{"stm", "none", "alpha", "zeta"}));
  ASSERT_EQ(r.trials.size(), 5u);
  EXPECT_EQ(r.trials[0].trialId, 2);  // stm trials by id
  EXPECT_EQ(r.trials[1].trialId, 3);
  const ConditionSummary& stm = r.summary(Behaviour::Peekaboo, "stm");
  EXPECT_EQ(stm.times_s, (std::vector<std::optional<double>>{20.0, 10.0}));  // trial 2, then 3
  EXPECT_DOUBLE_EQ(*stm.meanTime_s, 15.0);
  EXPECT_NEAR(*stm.sdTime_s, std::sqrt(50.0), 1e-12);  // (25 + 25) / 1
  // none 0/1 against stm 2/2: [2,0; 0,1], successes 2 of 3, x = 1..2:
  // P(2) = C(2,2) C(1,0) / C(3,2) = 1/3: one-sided 1/3.
  const ConditionSummary& none = r.summary(Behaviour::Peekaboo, "none");
  EXPECT_NEAR(none.fisher->greater, 1.0 / 3.0, 1e-12);
  EXPECT_FALSE(none.permutation);
  EXPECT_EQ(r.summary(Behaviour::Peekaboo, "zeta").permutation->samples, 1000);
  // Drumming: no trial learned it anywhere.
  EXPECT_EQ(r.summary(Behaviour::Drumming, "stm").successes, 0);
  EXPECT_FALSE(r.summary(Behaviour::Drumming, "stm").meanTime_s);

  StudyOptions truncated;
  truncated.reference = "truncated";
  EXPECT_THROW(buildStudyResults(rows, truncated), std::invalid_argument);
  EXPECT_TRUE(buildStudyResults({}, truncated).conditions.empty());
  EXPECT_THROW(r.summary(Behaviour::Peekaboo, "long"), std::out_of_range);
}
