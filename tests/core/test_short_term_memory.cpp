#include <gtest/gtest.h>

#include "core/short_term_memory.h"

using namespace eiha::core;

namespace {

StmParameters stm4s() { return StmParameters{}; }  // L = 10 Hz * 4 s = 40 samples
StmParameters stm1s() {
  StmParameters p;
  p.memLength_s = 1.0;  // L = 10 samples
  return p;
}

StmInput none() { return StmInput{}; }  // face seen, nobody hides or drums
StmInput humanHides() {
  StmInput in;
  in.faceDetected = false;
  return in;
}
StmInput robotHides(bool faceSeen) {
  StmInput in;
  in.robotHide = true;
  in.faceDetected = faceSeen;
  return in;
}
StmInput beat() {
  StmInput in;
  in.beatDetected = true;
  return in;
}
StmInput robotDrum(bool withBeat = false) {
  StmInput in;
  in.robotDrum = true;
  in.beatDetected = withBeat;
  return in;
}

EngagementScores feed(ShortTermMemory& m, const StmInput& in, int times) {
  EngagementScores s;
  for (int i = 0; i < times; ++i) s = m.update(in);
  return s;
}

}  // namespace

TEST(ShortTermMemory, WindowLengthsOfTheConditions) {
  EXPECT_EQ(stm4s().windowSamples(), 40);
  EXPECT_EQ(stm1s().windowSamples(), 10);
}

// Peek-a-boo, 4 s memory. Human-only hiding must last > 10*0.5 = 5 and < 10*2.5 = 25 samples.
TEST(ShortTermMemory, HideScoreNeedsAHumanHideBetweenMinAndMaxTime) {
  ShortTermMemory m(stm4s());
  EXPECT_DOUBLE_EQ(feed(m, humanHides(), 5).hide, 0.0);   // sum = 5, not > 5
  EXPECT_DOUBLE_EQ(feed(m, humanHides(), 1).hide, 0.15);  // sum = 6: (6 + 0) / 40
  EXPECT_DOUBLE_EQ(feed(m, none(), 1).hide, 0.15);        // face back; the 6 samples stay in memory
  // 33 more samples with the face: the 6 hide samples are samples 1..6 of 40 and still inside.
  EXPECT_DOUBLE_EQ(feed(m, none(), 33).hide, 0.15);
  // The 41st sample pushes out the first hide sample: sum = 5 -> 0.
  EXPECT_DOUBLE_EQ(feed(m, none(), 1).hide, 0.0);
}

TEST(ShortTermMemory, HideScoreIsZeroWhenTheHumanHidesTooLong) {
  ShortTermMemory m(stm4s());
  EXPECT_DOUBLE_EQ(feed(m, humanHides(), 24).hide, 24.0 / 40.0);  // sum = 24 < 25
  EXPECT_DOUBLE_EQ(feed(m, humanHides(), 1).hide, 0.0);           // sum = 25, not < 25
  EXPECT_DOUBLE_EQ(feed(m, humanHides(), 10).hide, 0.0);          // 35: away, not hiding
}

// The robot hiding (10 samples, its hands hide the face) is not human-only hiding, but its
// duration adds to the score once the human hides: (8 + 10) / 40 = 0.45.
TEST(ShortTermMemory, HideScoreCountsTheRobotsHideToo) {
  ShortTermMemory m(stm4s());
  EXPECT_DOUBLE_EQ(feed(m, robotHides(false), 10).hide, 0.0);  // human_only_hide = 0
  EXPECT_DOUBLE_EQ(m.sums().robotHide, 10);
  EXPECT_DOUBLE_EQ(m.sums().humanOnlyHide, 0);
  EXPECT_DOUBLE_EQ(feed(m, humanHides(), 5).hide, 0.0);        // human-only sum = 5
  EXPECT_DOUBLE_EQ(feed(m, humanHides(), 3).hide, 18.0 / 40.0);
}

// Truncated memory (1 s, L = 10): sums can reach at most 10.
TEST(ShortTermMemory, TruncatedMemoryHideScore) {
  ShortTermMemory m(stm1s());
  EXPECT_DOUBLE_EQ(feed(m, robotHides(true), 4).hide, 0.0);
  EXPECT_DOUBLE_EQ(feed(m, humanHides(), 6).hide, (6.0 + 4.0) / 10.0);  // hoh 6 > 5, rh 4
  // One more human hide pushes out one robot-hide sample: (7 + 3) / 10.
  EXPECT_DOUBLE_EQ(feed(m, humanHides(), 1).hide, 1.0);
  // Face back for 2 samples: the window holds 1 robot hide, 7 human hides, 2 faces: (7 + 1) / 10.
  EXPECT_DOUBLE_EQ(feed(m, none(), 2).hide, 0.8);
  // Face for 3 more: 5 human hides and 5 faces: hoh = 5, not > 5 -> 0.
  EXPECT_DOUBLE_EQ(feed(m, none(), 3).hide, 0.0);
}

// Drumming, 4 s memory: (0.5 * (sum robot_drum + sum human_drum) - sum both_drum) / 40.
TEST(ShortTermMemory, DrumScoreIsTurnTakingOverTheMemory) {
  ShortTermMemory m(stm4s());
  EXPECT_DOUBLE_EQ(feed(m, robotDrum(), 2).drum, 0.0);  // the human has not drummed: 0
  m.reset();
  m.update(beat());
  m.update(none());
  m.update(beat());
  m.update(none());
  EXPECT_DOUBLE_EQ(m.update(beat()).drum, 0.5 * 3 / 40.0);        // hd = 3: 0.0375
  EXPECT_DOUBLE_EQ(feed(m, robotDrum(), 4).drum, 0.5 * 7 / 40.0);  // rd = 4, hd = 3: 0.0875
  // Both at once: rd = 5, hd = 4, bd = 1 -> (4.5 - 1) / 40 = 0.0875.
  EXPECT_DOUBLE_EQ(m.update(robotDrum(true)).drum, 3.5 / 40.0);
}

TEST(ShortTermMemory, DrumScoreIsMinusHalfWhenTheRobotHidesWhileTheHumanDrums) {
  ShortTermMemory m(stm4s());
  feed(m, beat(), 3);
  StmInput hideOnBeat = robotHides(false);
  hideOnBeat.beatDetected = true;
  EXPECT_DOUBLE_EQ(m.update(hideOnBeat).drum, -0.5);
  // Robot hiding without a beat at this step: 0, although the human drummed earlier.
  EXPECT_DOUBLE_EQ(m.update(robotHides(false)).drum, 0.0);
  // Not hiding any more: hd = 4, rd = 0 -> 2 / 40.
  EXPECT_DOUBLE_EQ(m.update(none()).drum, 0.5 * 4 / 40.0);
}

// Truncated memory: beats leave the 10-sample window quickly.
TEST(ShortTermMemory, TruncatedMemoryForgetsBeatsAfterOneSecond) {
  ShortTermMemory m(stm1s());
  m.update(beat());  // step 0
  m.update(none());
  m.update(beat());  // step 2
  m.update(none());
  EXPECT_DOUBLE_EQ(m.update(beat()).drum, 0.5 * 3 / 10.0);  // step 4: 0.15
  feed(m, none(), 5);                                         // steps 5..9
  EXPECT_DOUBLE_EQ(m.update(none()).drum, 0.5 * 2 / 10.0);   // step 10: window 1..10 holds beats 2, 4
  feed(m, none(), 3);                                         // steps 11..13
  EXPECT_DOUBLE_EQ(m.update(robotDrum()).drum, 0.0);         // step 14: window 5..14, no beat: 0
}

TEST(ShortTermMemory, NoStmConditionGivesZeroScores) {
  StmParameters p;
  p.enabled = false;
  ShortTermMemory m(p);
  EXPECT_DOUBLE_EQ(feed(m, humanHides(), 8).hide, 0.0);
  feed(m, beat(), 3);
  EXPECT_DOUBLE_EQ(feed(m, robotDrum(), 3).drum, 0.0);
}

// The last original implementation's variants.
TEST(ShortTermMemory, OriginalVariants) {
  {
    StmParameters p = stm4s();
    p.doubleBothDrumPenalty = true;
    ShortTermMemory m(p);
    feed(m, beat(), 3);
    feed(m, robotDrum(), 1);
    // rd = 2, hd = 4, bd = 1: (0.5 * 6 - 2 * 1) / 40 = 1 / 40.
    EXPECT_DOUBLE_EQ(m.update(robotDrum(true)).drum, 1.0 / 40.0);
  }
  {
    StmParameters p = stm4s();
    p.robotOnlyDrumCredit = true;
    ShortTermMemory m(p);
    // No human beat: 0.25 * rd / L = 0.25 * 4 / 40.
    EXPECT_DOUBLE_EQ(feed(m, robotDrum(), 4).drum, 0.025);
  }
  {
    StmParameters p = stm4s();
    p.hideGatedByDrumming = true;
    ShortTermMemory m(p);
    feed(m, humanHides(), 6);
    StmInput drumming = humanHides();
    drumming.robotDrum = true;
    EXPECT_DOUBLE_EQ(m.update(drumming).hide, 0.0);  // would be 7 / 40 without the gate
    EXPECT_DOUBLE_EQ(m.update(humanHides()).hide, 8.0 / 40.0);
  }
}

TEST(ShortTermMemory, RejectsImpossibleParameters) {
  StmParameters p;
  p.memLength_s = 0.0;
  EXPECT_THROW(ShortTermMemory{p}, std::invalid_argument);
  p = StmParameters{};
  p.maxTime_s = 0.1;
  EXPECT_THROW(ShortTermMemory{p}, std::invalid_argument);
}
