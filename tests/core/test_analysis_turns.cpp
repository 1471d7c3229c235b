// Turn segmentation and the paper's learning criterion on hand-built logs.
#include <gtest/gtest.h>

#include "core/analysis/interaction_log.h"
#include "core/analysis/turn_analysis.h"

using namespace eiha::core;

namespace {

/// Builds a log action by action, each starting where the previous ended.
struct LogBuilder {
  InteractionLog log;
  int64_t now_ms = 0;
  LogBuilder& act(ActionId a, int64_t duration_ms) {
    log.actions.push_back({a, now_ms, now_ms + duration_ms});
    now_ms += duration_ms;
    return *this;
  }
  LogBuilder& human(Behaviour g, int64_t start_ms, int64_t end_ms) {
    log.humanTurns.push_back({g, start_ms, end_ms});
    return *this;
  }
  /// hide-face 1 s, home 1 s, then a no-op of 0.5 s during which the human hides
  /// (from 0.2 s after the home ended, for 1.2 s).
  LogBuilder& peekabooExchange(bool answered = true) {
    act(ActionId::HideFace, 1000).act(ActionId::Home, 1000);
    if (answered) human(Behaviour::Peekaboo, now_ms + 200, now_ms + 1400);
    return act(ActionId::NoOp, 500).act(ActionId::NoOp, 500).act(ActionId::NoOp, 500);
  }
};

}  // namespace

// Three answered peek-a-boo turns, starting at 0, 4000 and 8000 ms (each exchange
// is 1000 + 1000 + 3*500 = 3500 ms, preceded by a 500 ms no-op): the first
// hide-face starts at 500; the third turn's home ends at 500 + 2*3500 + 2000 = 9500.
// Learning time = (9500 - 500) / 1000 = 9.0 s.
TEST(TurnAnalysis, ThreeAnsweredPeekabooTurnsAreLearned) {
  LogBuilder b;
  b.act(ActionId::NoOp, 500).peekabooExchange().peekabooExchange().peekabooExchange();
  const TurnAnalysis r = analyseTurns(b.log);
  ASSERT_EQ(r.robotTurns.size(), 3u);
  EXPECT_EQ(r.robotTurns[0].start_ms, 500);
  EXPECT_EQ(r.robotTurns[0].end_ms, 2500);
  const BehaviourOutcome& p = r.outcome(Behaviour::Peekaboo);
  EXPECT_TRUE(p.learned);
  EXPECT_EQ(p.firstCharacteristic_ms, 500);
  EXPECT_EQ(p.learned_ms, 9500);
  ASSERT_TRUE(p.learningTime_s);
  EXPECT_DOUBLE_EQ(*p.learningTime_s, 9.0);
  EXPECT_EQ(p.decided_ms, 9700);  // the third human hide starts 200 ms after the home
  EXPECT_EQ(p.answeredTurns, 3);
  EXPECT_FALSE(r.outcome(Behaviour::Drumming).learned);
}

TEST(TurnAnalysis, TwoTurnsAreNotEnough) {
  LogBuilder b;
  b.peekabooExchange().peekabooExchange();
  const TurnAnalysis r = analyseTurns(b.log);
  EXPECT_FALSE(r.outcome(Behaviour::Peekaboo).learned);
  EXPECT_EQ(r.outcome(Behaviour::Peekaboo).longestRun, 2);
  EXPECT_FALSE(r.outcome(Behaviour::Peekaboo).learningTime_s);
}

// turns 1, 2 answered, wave, turns 3, 4, 5 answered: the wave resets the run, so
// learning completes with turn 5. Turn k (k = 0..4) starts at 3500k (+ 1500 after
// the wave, which lasts 1500 ms); turn 5's home ends at 4*3500 + 1500 + 2000 = 17500.
TEST(TurnAnalysis, UnrelatedActionBreaksTheRun) {
  LogBuilder b;
  b.peekabooExchange().peekabooExchange().act(ActionId::RightArmWave, 1500);
  b.peekabooExchange().peekabooExchange().peekabooExchange();
  const BehaviourOutcome p = analyseTurns(b.log).outcome(Behaviour::Peekaboo);
  EXPECT_TRUE(p.learned);
  EXPECT_EQ(p.learned_ms, 17500);
  EXPECT_DOUBLE_EQ(*p.learningTime_s, 17.5);  // first hide-face at 0
}

TEST(TurnAnalysis, UnansweredTurnBreaksTheRun) {
  LogBuilder b;
  b.peekabooExchange().peekabooExchange().peekabooExchange(false).peekabooExchange().peekabooExchange();
  const BehaviourOutcome p = analyseTurns(b.log).outcome(Behaviour::Peekaboo);
  EXPECT_FALSE(p.learned);
  EXPECT_EQ(p.robotTurns, 5);
  EXPECT_EQ(p.answeredTurns, 4);
  EXPECT_EQ(p.longestRun, 2);
}

// A human hide that starts before the robot's home starts (while its hands are
// still over its face), or after the robot has started an unrelated action, is not an answer.
TEST(TurnAnalysis, AnswerMustFallBetweenTurnEndAndNextAction) {
  LogBuilder b;
  b.act(ActionId::HideFace, 1000).act(ActionId::Home, 1000);  // turn ends at 2000
  b.human(Behaviour::Peekaboo, 900, 2500);                    // too early: hands still over the face
  b.act(ActionId::LeftArmUp, 1000);                           // 2000..3000
  b.human(Behaviour::Peekaboo, 3100, 4000);                   // after an unrelated action
  const TurnAnalysis r = analyseTurns(b.log);
  ASSERT_EQ(r.robotTurns.size(), 1u);
  EXPECT_EQ(r.robotTurns[0].closing_ms, 1000);
  EXPECT_FALSE(r.robotTurns[0].answer);
  // Starting while the robot's hands come down (during home) is an answer.
  b.human(Behaviour::Peekaboo, 1500, 1900);
  const TurnAnalysis again = analyseTurns(b.log);
  ASSERT_TRUE(again.robotTurns[0].answer);
  EXPECT_EQ(b.log.humanTurns[*again.robotTurns[0].answer].start_ms, 1500);
}

// A rest home between turns is neutral; with strayHomeIsRest = false it breaks.
TEST(TurnAnalysis, StrayHomeIsARestByDefault) {
  LogBuilder b;
  for (int i = 0; i < 3; ++i) {
    b.act(ActionId::HideFace, 1000).act(ActionId::Home, 1000);
    b.human(Behaviour::Peekaboo, b.now_ms + 100, b.now_ms + 1100);
    b.act(ActionId::Home, 300).act(ActionId::NoOp, 1000);
  }
  EXPECT_TRUE(analyseTurns(b.log).outcome(Behaviour::Peekaboo).learned);
  TurnCriterion strict;
  strict.strayHomeIsRest = false;
  EXPECT_FALSE(analyseTurns(b.log, strict).outcome(Behaviour::Peekaboo).learned);
}

// Drumming turns: start-drum, drum-hit x n (no-ops allowed), right-arm-down or home.
// Turn 1: start-drum 0..1000, hit 1000..2000, hit 2000..3000, right-arm-down 3000..4000,
//         human drums 4300..6000 while the robot does no-ops 4000..6000.
// Turn 2: start 6000, no-op, hit 8000..9000 (after a no-op 7000..8000), home 9000..10000,
//         human 10200..12000, no-ops to 12000.
// Turn 3: start 12000, hit 13000..14000, right-arm-down 14000..15000, human 15200..17000.
// First drum-hit at 1000; learned at 15000: learning time 14.0 s.
TEST(TurnAnalysis, DrummingTurns) {
  LogBuilder b;
  b.act(ActionId::StartDrum, 1000)
      .act(ActionId::DrumHit, 1000)
      .act(ActionId::DrumHit, 1000)
      .act(ActionId::RightArmDown, 1000);
  b.human(Behaviour::Drumming, 4300, 6000).act(ActionId::NoOp, 1000).act(ActionId::NoOp, 1000);
  b.act(ActionId::StartDrum, 1000).act(ActionId::NoOp, 1000).act(ActionId::DrumHit, 1000).act(ActionId::Home, 1000);
  b.human(Behaviour::Drumming, 10200, 12000).act(ActionId::NoOp, 1000).act(ActionId::NoOp, 1000);
  b.act(ActionId::StartDrum, 1000).act(ActionId::DrumHit, 1000).act(ActionId::RightArmDown, 1000);
  b.human(Behaviour::Drumming, 15200, 17000).act(ActionId::NoOp, 2000);
  const TurnAnalysis r = analyseTurns(b.log);
  ASSERT_EQ(r.robotTurns.size(), 3u);
  EXPECT_EQ(r.robotTurns[1].game, Behaviour::Drumming);
  EXPECT_EQ(r.robotTurns[1].start_ms, 6000);
  EXPECT_EQ(r.robotTurns[1].end_ms, 10000);
  const BehaviourOutcome& d = r.outcome(Behaviour::Drumming);
  EXPECT_TRUE(d.learned);
  EXPECT_EQ(d.firstCharacteristic_ms, 1000);
  EXPECT_DOUBLE_EQ(*d.learningTime_s, 14.0);
  // A human hide does not answer a drumming turn.
  EXPECT_FALSE(r.outcome(Behaviour::Peekaboo).learned);
}

// start-drum followed by a wave is an unfinished drumming turn: it breaks the run.
// A drum-hit without start-drum (possible without behaviour sets) is not a turn.
TEST(TurnAnalysis, UnfinishedDrummingTurnBreaksAndIsNotCounted) {
  LogBuilder b;
  auto exchange = [&] {
    b.act(ActionId::StartDrum, 1000).act(ActionId::DrumHit, 1000).act(ActionId::Home, 1000);
    b.human(Behaviour::Drumming, b.now_ms + 100, b.now_ms + 1500);
    b.act(ActionId::NoOp, 2000);
  };
  exchange();
  exchange();
  b.act(ActionId::StartDrum, 1000).act(ActionId::LeftArmWave, 1000);
  exchange();
  exchange();
  TurnAnalysis r = analyseTurns(b.log);
  EXPECT_EQ(r.outcome(Behaviour::Drumming).robotTurns, 4);
  EXPECT_EQ(r.outcome(Behaviour::Drumming).longestRun, 2);
  EXPECT_FALSE(r.outcome(Behaviour::Drumming).learned);

  LogBuilder lone;
  lone.act(ActionId::DrumHit, 1000).act(ActionId::Home, 1000);
  lone.human(Behaviour::Drumming, 2100, 3000);
  EXPECT_TRUE(analyseTurns(lone.log).robotTurns.empty());
}

// Two answered drumming turns, one answered peek-a-boo turn, one answered drumming turn:
// the peek-a-boo turn breaks the drumming run (longest 2), and vice versa.
TEST(TurnAnalysis, TurnOfTheOtherGameBreaksTheRun) {
  LogBuilder b;
  auto drum = [&] {
    b.act(ActionId::StartDrum, 1000).act(ActionId::DrumHit, 1000).act(ActionId::RightArmDown, 1000);
    b.human(Behaviour::Drumming, b.now_ms + 100, b.now_ms + 1500);
    b.act(ActionId::NoOp, 2000);
  };
  drum();
  drum();
  b.peekabooExchange();
  drum();
  const TurnAnalysis r = analyseTurns(b.log);
  EXPECT_EQ(r.outcome(Behaviour::Drumming).longestRun, 2);
  EXPECT_EQ(r.outcome(Behaviour::Peekaboo).longestRun, 1);
  EXPECT_FALSE(r.outcome(Behaviour::Drumming).learned);
}

TEST(TurnAnalysis, OutcomeJsonIsExact) {
  LogBuilder b;
  b.act(ActionId::NoOp, 500).peekabooExchange().peekabooExchange().peekabooExchange();
  EXPECT_EQ(
      outcomeJson(analyseTurns(b.log)),
      R"({"peekaboo": {"learned": true, "learning_time_s": 9}, "drumming": {"learned": false, "learning_time_s": null}})");
  InteractionLog partial;
  partial.actions.push_back({ActionId::HideFace, 0, 1234});
  partial.actions.push_back({ActionId::Home, 1234, 2000});
  EXPECT_EQ(
      outcomeJson(analyseTurns(partial)),
      R"({"peekaboo": {"learned": false, "learning_time_s": null}, "drumming": {"learned": false, "learning_time_s": null}})");
}

// Events as the trial runner emits them produce the same log as built by hand.
TEST(InteractionLog, FromTrialEvents) {
  const std::vector<TrialEvent> events = {
      {0, "action_start", 0, R"({"action":"hide-face"})"},
      {1000, "action_end", 0, R"({"action":"hide-face"})"},
      {1000, "action_start", 0, R"({"action":"home"})"},
      {1900, "face_lost", 0, ""},
      {2000, "action_end", 0, R"({"action":"home"})"},
      {2000, "action_start", 0, R"({"action":"no-op"})"},
      {2200, "partner_hide_start", 0, "{}"},
      {2300, "action_end", 0, R"({"action":"no-op"})"},
      {2300, "beat", 0.7, R"({"source":"partner"})"},
      {2300, "action_start", 0, R"({"action":"start-drum"})"},
      {3400, "partner_hide_end", 0, "{}"},
      {3500, "partner_drum_start", 0, "{}"},
  };
  const InteractionLog log = InteractionLog::fromEvents(events);
  ASSERT_EQ(log.actions.size(), 4u);
  EXPECT_EQ(log.actions[0], (RobotActionRecord{ActionId::HideFace, 0, 1000}));
  EXPECT_EQ(log.actions[2], (RobotActionRecord{ActionId::NoOp, 2000, 2300}));
  EXPECT_EQ(log.actions[3], (RobotActionRecord{ActionId::StartDrum, 2300, 3500}));  // open: closed at the last event
  ASSERT_EQ(log.humanTurns.size(), 2u);
  EXPECT_EQ(log.humanTurns[0], (HumanTurnRecord{Behaviour::Peekaboo, 2200, 3400}));
  EXPECT_EQ(log.humanTurns[1], (HumanTurnRecord{Behaviour::Drumming, 3500, 3500}));
  // Given the trial's end (its last frame at 4100 ms), the open action and turn close there;
  // an end before the last event changes nothing.
  const InteractionLog ended = InteractionLog::fromEvents(events, 4100);
  EXPECT_EQ(ended.actions[3], (RobotActionRecord{ActionId::StartDrum, 2300, 4100}));
  EXPECT_EQ(ended.humanTurns[1], (HumanTurnRecord{Behaviour::Drumming, 3500, 4100}));
  EXPECT_EQ(InteractionLog::fromEvents(events, 3000).actions[3], (RobotActionRecord{ActionId::StartDrum, 2300, 3500}));
  EXPECT_THROW(InteractionLog::fromEvents({{0, "action_start", 0, R"({"action":"juggle"})"}}), std::invalid_argument);
  EXPECT_EQ(jsonStringField(R"({"source": "robot", "action":"drum-hit"})", "action"), "drum-hit");
}
