// Turns proposed from a trial's log for the coder, on sequences worked out by
// hand with the rules of analyseTurns; the proposals read back as coded turns
// give the criterion's verdict on the log.
#include <gtest/gtest.h>

#include "core/analysis/coded_turns.h"
#include "core/analysis/proposed_turns.h"

namespace eiha::core {
namespace {

constexpr auto P = Behaviour::Peekaboo;
constexpr auto D = Behaviour::Drumming;

RobotActionRecord act(ActionId a, int64_t s, int64_t e) { return {a, s, e}; }

/// A log with a peek-a-boo turn, unrelated actions, a rest home, a drumming
/// turn, an unfinished drumming turn and a peek-a-boo turn still open at the end.
InteractionLog mixedLog() {
  InteractionLog log;
  log.actions = {act(ActionId::NoOp, 0, 500),
                 act(ActionId::HideFace, 500, 1500),
                 act(ActionId::Home, 1500, 2500),
                 act(ActionId::LeftArmWave, 2600, 3600),
                 act(ActionId::NoOp, 3600, 3700),
                 act(ActionId::RightArmUp, 3700, 4200),
                 act(ActionId::Home, 4200, 5000),
                 act(ActionId::StartDrum, 5000, 5400),
                 act(ActionId::DrumHit, 5400, 5800),
                 act(ActionId::DrumHit, 5800, 6200),
                 act(ActionId::RightArmDown, 6200, 7000),
                 act(ActionId::StartDrum, 7100, 7500),
                 act(ActionId::LeftArmUp, 7500, 8000),
                 act(ActionId::Home, 8000, 8500),
                 act(ActionId::HideFace, 9000, 10000),
                 act(ActionId::NoOp, 10000, 10500)};
  log.humanTurns = {{P, 1600, 3000}, {D, 6300, 6900}};
  return log;
}

TEST(ProposedTurns, RobotTurnsHumanTurnsAndOtherActionsOfAMixedLog) {
  const std::vector<ProposedTurn> expected = {
      {"robot peek-a-boo turn", 500, 2500},  // hide-face + home
      {"human peek-a-boo turn", 1600, 3000},
      {"other robot action", 2600, 4200},   // left-arm-wave, (no-op), right-arm-up; the home after is a rest
      {"robot drumming turn", 5000, 7000},  // start-drum, 2 drum-hits, right-arm-down
      {"human drumming turn", 6300, 6900},
      {"other robot action", 7100, 8000},  // unfinished drumming turn (start-drum) and left-arm-up
                                           // the hide-face at 9000 is still open at the end of the log: not proposed
  };
  EXPECT_EQ(proposeTurns(mixedLog()), expected);
}

TEST(ProposedTurns, WithoutRestHomesAStrayHomeIsAnOtherAction) {
  TurnCriterion criterion;
  criterion.strayHomeIsRest = false;
  const std::vector<ProposedTurn> expected = {
      {"robot peek-a-boo turn", 500, 2500}, {"human peek-a-boo turn", 1600, 3000},
      {"other robot action", 2600, 5000},  // now with the home 4200..5000
      {"robot drumming turn", 5000, 7000},  {"human drumming turn", 6300, 6900},
      {"other robot action", 7100, 8500},  // and the home 8000..8500
  };
  EXPECT_EQ(proposeTurns(mixedLog(), criterion), expected);
}

TEST(ProposedTurns, AnOpenDrummingTurnAtTheEndIsNotProposedButAStrayDrumHitIs) {
  InteractionLog open;
  open.actions = {act(ActionId::StartDrum, 0, 400), act(ActionId::DrumHit, 400, 800), act(ActionId::NoOp, 800, 900)};
  EXPECT_TRUE(proposeTurns(open).empty());
  InteractionLog stray;
  stray.actions = {act(ActionId::Home, 0, 400), act(ActionId::DrumHit, 400, 800)};
  EXPECT_EQ(proposeTurns(stray), (std::vector<ProposedTurn>{{"other robot action", 400, 800}}));
}

TEST(ProposedTurns, AcceptedAsCodedTheyGiveTheLogsVerdict) {
  // Peek-a-boo turns of 3 s every 4 s, answered while the robot goes home:
  // three answered at 0, 4000, 8000 (learned at the end of the third, 11000,
  // 11 s after the first hide-face); a left-arm-up at 12000 breaks the run; then
  // turns at 14000 (answered), 18000 (not), 22000, 26000, 30000 (answered):
  // 8 robot turns, 7 answered, a run of 3 at the end.
  InteractionLog log;
  int64_t t = 0;
  auto turn = [&](bool answered) {
    log.actions.push_back(act(ActionId::HideFace, t, t + 1500));
    log.actions.push_back(act(ActionId::Home, t + 1500, t + 3000));
    if (answered) log.humanTurns.push_back({P, t + 1700, t + 3500});
    t += 4000;
  };
  turn(true);
  turn(true);
  turn(true);
  t = 12000;
  log.actions.push_back(act(ActionId::LeftArmUp, 12000, 13000));
  t = 14000;
  turn(true);
  turn(false);
  turn(true);
  turn(true);
  turn(true);
  const TurnAnalysis fromLog = analyseTurns(log);
  std::vector<CodedTurn> coded;
  for (const ProposedTurn& p : proposeTurns(log)) coded.push_back(*codedTurnFromLabel(p.label, p.start_ms, p.end_ms));
  const CodedTurnAnalysis fromProposals = analyseCodedTurns(coded);
  ASSERT_TRUE(fromLog.outcome(P).learned);
  EXPECT_EQ(fromLog.outcome(P).learned_ms, 11000);
  EXPECT_TRUE(fromProposals.outcome(P).learned);
  EXPECT_EQ(fromProposals.outcome(P).learned_ms, 11000);
  EXPECT_DOUBLE_EQ(*fromProposals.outcome(P).learningTime_s, 11.0);
  EXPECT_EQ(fromProposals.outcome(P).robotTurns, 8);
  EXPECT_EQ(fromProposals.outcome(P).answeredTurns, 7);
  EXPECT_EQ(fromLog.outcome(P).robotTurns, 8);
  EXPECT_EQ(fromLog.outcome(P).answeredTurns, 7);
  EXPECT_EQ(fromProposals.outcome(P).longestRun, 3);
  EXPECT_EQ(fromProposals.outcome(P).currentRun, 3);
  EXPECT_EQ(fromLog.outcome(P).longestRun, 3);
}

TEST(ProposedTurns, HumanTurnsAreSensedFromFaceLossAndBeats) {
  const std::vector<TrialEvent> events = {
      {1000, "face_lost", 0, ""},  {1200, "face_found", 0, ""},  // 200 ms: a blink, not a turn
      {2000, "face_lost", 0, ""},  {3500, "face_found", 0, ""},  // peek-a-boo 2000..3500
      {5000, "beat", 0.8, ""},     {5600, "beat", 0.7, ""},
      {6900, "beat", 0.9, ""},                                // gap 1300 <= 1500: same turn, 5000..7000
      {9000, "beat", 0.5, ""},                                // gap 2100: a new turn
      {10000, "face_lost", 0, ""}, {10400, "beat", 0.5, ""},  // gap 1400: joins, 9000..10500
  };
  const std::vector<HumanTurnRecord> expected = {
      {P, 2000, 3500}, {D, 5000, 7000}, {D, 9000, 10500}, {P, 10000, 10400}};  // face still lost: closed at 10400
  EXPECT_EQ(sensedHumanTurns(events), expected);
}

TEST(ProposedTurns, FromEventsSensesHumanTurnsOnlyWhenNoPartnerWasLogged) {
  std::vector<TrialEvent> events = {
      {500, "action_start", 0, R"({"action":"hide-face"})"}, {1500, "action_end", 0, R"({"action":"hide-face"})"},
      {1500, "action_start", 0, R"({"action":"home"})"},     {1700, "face_lost", 0, ""},
      {2500, "action_end", 0, R"({"action":"home"})"},       {3100, "face_found", 0, ""}};
  EXPECT_EQ(proposeTurnsFromEvents(events),
            (std::vector<ProposedTurn>{{"robot peek-a-boo turn", 500, 2500}, {"human peek-a-boo turn", 1700, 3100}}));
  events.push_back({4000, "partner_hide_start", 0, "{}"});
  events.push_back({4800, "partner_hide_end", 0, "{}"});
  EXPECT_EQ(proposeTurnsFromEvents(events),
            (std::vector<ProposedTurn>{{"robot peek-a-boo turn", 500, 2500}, {"human peek-a-boo turn", 4000, 4800}}));
}

}  // namespace
}  // namespace eiha::core
