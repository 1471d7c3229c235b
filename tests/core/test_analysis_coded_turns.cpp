// The learning criterion on hand-coded turns, on sequences worked out by hand.
#include <gtest/gtest.h>

#include "core/analysis/coded_turns.h"

namespace eiha::core {
namespace {

CodedTurn robot(Behaviour g, int64_t s, int64_t e) { return {TurnSide::Robot, g, s, e}; }
CodedTurn human(Behaviour g, int64_t s, int64_t e) { return {TurnSide::Human, g, s, e}; }
CodedTurn other(int64_t s, int64_t e) { return {TurnSide::Robot, std::nullopt, s, e}; }

constexpr auto P = Behaviour::Peekaboo;
constexpr auto D = Behaviour::Drumming;

TEST(CodedTurns, ThreeAnsweredTurnsInARowAreLearned) {
  // Robot turns at 10, 20, 30 s (4 s each), each answered 1 s after it ends.
  const auto a = analyseCodedTurns({robot(P, 10000, 14000), human(P, 15000, 17000), robot(P, 20000, 24000),
                                    human(P, 25000, 27000), robot(P, 30000, 34000), human(P, 35000, 37000)});
  const auto& o = a.outcome(P);
  EXPECT_TRUE(o.learned);
  EXPECT_EQ(o.learned_ms, 34000);
  ASSERT_TRUE(o.learningTime_s);
  EXPECT_DOUBLE_EQ(*o.learningTime_s, 24.0);  // 34 s - 10 s
  EXPECT_EQ(o.robotTurns, 3);
  EXPECT_EQ(o.answeredTurns, 3);
  EXPECT_EQ(o.learningRun, (std::vector<size_t>{0, 1, 2}));
  EXPECT_FALSE(a.outcome(D).learned);
}

TEST(CodedTurns, AnUnansweredTurnResetsTheRun) {
  // Answered, answered, unanswered, answered, answered: longest run 2.
  const auto a = analyseCodedTurns({robot(P, 0, 4000), human(P, 4500, 6000), robot(P, 7000, 11000),
                                    human(P, 11500, 13000), robot(P, 14000, 18000), robot(P, 21000, 25000),
                                    human(P, 25500, 27000), robot(P, 28000, 32000), human(P, 32500, 34000)});
  const auto& o = a.outcome(P);
  EXPECT_FALSE(o.learned);
  EXPECT_EQ(o.robotTurns, 5);
  EXPECT_EQ(o.answeredTurns, 4);
  EXPECT_EQ(o.longestRun, 2);
  EXPECT_EQ(o.currentRun, 2);
  EXPECT_FALSE(a.answers[2].has_value());
}

TEST(CodedTurns, TheOtherGameAndOtherActionsBreakTheRun) {
  // P answered, D answered (resets P), P answered, other action (resets all), P answered.
  const auto a = analyseCodedTurns({robot(P, 0, 1000), human(P, 1500, 2000), robot(D, 3000, 4000),
                                    human(D, 4500, 5000), robot(P, 6000, 7000), human(P, 7500, 8000),
                                    other(9000, 9500), robot(P, 10000, 11000), human(P, 11500, 12000)});
  EXPECT_EQ(a.outcome(P).longestRun, 1);
  EXPECT_EQ(a.outcome(P).answeredTurns, 3);
  EXPECT_EQ(a.outcome(D).answeredTurns, 1);
  EXPECT_EQ(a.outcome(P).currentRun, 1);
  EXPECT_EQ(a.outcome(D).currentRun, 0);
}

TEST(CodedTurns, AHumanTurnOfTheOtherGameDoesNotAnswer) {
  // The human drums after a peek-a-boo turn, then hides only after the next robot turn began.
  const auto a = analyseCodedTurns({robot(P, 0, 4000), human(D, 4500, 6000), robot(P, 7000, 11000),
                                    human(P, 7500, 9000)});
  ASSERT_EQ(a.answers.size(), 2u);
  EXPECT_FALSE(a.answers[0].has_value());
  ASSERT_TRUE(a.answers[1].has_value());  // the hide started inside the second robot turn
  EXPECT_EQ(a.humanTurns[*a.answers[1]].start_ms, 7500);
  EXPECT_EQ(a.outcome(P).answeredTurns, 1);
}

TEST(CodedTurns, AnswersMayStartWhileTheRobotReturnsAndInputOrderDoesNotMatter) {
  // Human turns overlap the robot turn's end; events given in reverse order.
  std::vector<CodedTurn> turns = {robot(D, 0, 5000),      human(D, 4000, 8000),   robot(D, 9000, 14000),
                                  human(D, 13000, 16000), robot(D, 17000, 22000), human(D, 21000, 25000)};
  std::reverse(turns.begin(), turns.end());
  const auto a = analyseCodedTurns(turns);
  EXPECT_TRUE(a.outcome(D).learned);
  EXPECT_EQ(a.outcome(D).learned_ms, 22000);
  EXPECT_DOUBLE_EQ(*a.outcome(D).learningTime_s, 22.0);
}

TEST(CodedTurns, LabelsOfTheDefaultScheme) {
  EXPECT_EQ(codedTurnFromLabel("robot peek-a-boo turn", 1, 2), robot(P, 1, 2));
  EXPECT_EQ(codedTurnFromLabel("human drumming turn", 1, 2), human(D, 1, 2));
  EXPECT_EQ(codedTurnFromLabel("other robot action", 1, 2), other(1, 2));
  EXPECT_FALSE(codedTurnFromLabel("note", 1, 2));
  EXPECT_FALSE(codedTurnFromLabel("Robot peek-a-boo turn", 1, 2));
}

TEST(CodedTurns, CriterionCountIsAParameter) {
  TurnCriterion two;
  two.consecutiveTurns = 2;
  const auto a = analyseCodedTurns({robot(P, 0, 1000), human(P, 1500, 2000), robot(P, 3000, 4000),
                                    human(P, 4500, 5000)}, two);
  EXPECT_TRUE(a.outcome(P).learned);
  EXPECT_EQ(a.outcome(P).learned_ms, 4000);
}

}  // namespace
}  // namespace eiha::core
