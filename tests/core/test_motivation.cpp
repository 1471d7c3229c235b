#include <gtest/gtest.h>

#include <vector>

#include "core/motivation.h"

using namespace eiha::core;

TEST(Motivation, PaperRewardIsTheSumOfTheScores) {
  Motivation m;
  EXPECT_DOUBLE_EQ(m.reward(1.0, 0.45, 0.0875), 1.5375);
  EXPECT_DOUBLE_EQ(m.reward(0.0, 0.0, -0.5), -0.5);
  EXPECT_DOUBLE_EQ(m.reward(0.0, 0.0, 0.0, 1.0), 0.0);  // face has weight 0 in the paper
}

// Original weighting: r_gaze <- 0.5 g + 0.5 r_gaze; reward = 0.5 r_gaze + 0.33 hide + 0.33 drum
// + 0.25 face, clipped to [0, 1], where face is the habituating response (0.1, 0.2, 0.3... for
// the first frames of a seen face).
TEST(Motivation, OriginalWeightingWithSmoothingAndClip) {
  Motivation m(MotivationParameters::original());
  EXPECT_DOUBLE_EQ(m.reward(1.0, 0.0, 0.0, 1.0), 0.5 * 0.5 + 0.25 * 0.1);   // gaze 0.5, face 0.1 -> 0.275
  EXPECT_DOUBLE_EQ(m.reward(1.0, 0.0, 0.0, 1.0), 0.5 * 0.75 + 0.25 * 0.2);  // gaze 0.75, face 0.2 -> 0.425
  EXPECT_DOUBLE_EQ(m.reward(1.0, 1.0, 1.0, 1.0), 1.0);  // 0.4375 + 0.66 + 0.075 = 1.1725 clipped
  // gaze 0 -> r_gaze 0.4375: 0.21875 - 0.33 * 0.5 = 0.05375 (no face: response 0).
  EXPECT_NEAR(m.reward(0.0, 0.0, -0.5, 0.0), 0.05375, 1e-12);
  Motivation fresh(MotivationParameters::original());
  EXPECT_DOUBLE_EQ(fresh.reward(0.0, 0.0, -0.5, 0.0), 0.0);  // -0.165 clipped to 0
}

// Seven frames of the original reward, worked out by hand
// (s = smoothed gaze, f = face response, r = 0.5 s + 0.33 hide + 0.33 drum + 0.25 f, clip [0, 1]):
//  1: g 1, face:  s = 0.5,        f = 0.1: 0.25 + 0.025                    = 0.275
//  2: g 1, hide 0.2, face: s = 0.75, f = 0.2: 0.375 + 0.066 + 0.05          = 0.491
//  3: g 0, drum 0.5, face: s = 0.375, f = 0.3: 0.1875 + 0.165 + 0.075       = 0.4275
//  4: g 1, hide 1, drum 1, face: s = 0.6875, f = 0.4: 0.34375 + 0.66 + 0.1  = 1.10375 -> 1
//  5: g 0, drum -0.5, no face: s = 0.34375, f = 0: 0.171875 - 0.165         = 0.006875
//  6: g 0, drum -0.5, no face: s = 0.171875, f = 0: 0.0859375 - 0.165       = -0.0790625 -> 0
//  7: g 0, face after a 2-frame loss (continues: 5th frame seen, f = 0.5): s = 0.0859375:
//     0.04296875 + 0.125                                                   = 0.16796875
TEST(Motivation, OriginalRewardFrameByFrame) {
  Motivation m(MotivationParameters::original());
  EXPECT_NEAR(m.reward(1.0, 0.0, 0.0, 1.0), 0.275, 1e-12);
  EXPECT_NEAR(m.reward(1.0, 0.2, 0.0, 1.0), 0.491, 1e-12);
  EXPECT_NEAR(m.reward(0.0, 0.0, 0.5, 1.0), 0.4275, 1e-12);
  EXPECT_DOUBLE_EQ(m.reward(1.0, 1.0, 1.0, 1.0), 1.0);
  EXPECT_NEAR(m.reward(0.0, 0.0, -0.5, 0.0), 0.006875, 1e-12);
  EXPECT_DOUBLE_EQ(m.reward(0.0, 0.0, -0.5, 0.0), 0.0);
  EXPECT_NEAR(m.reward(0.0, 0.0, 0.0, 1.0), 0.16796875, 1e-12);
  // reset() clears the smoothing and the face count: g 0, face -> 0 + 0.25 * 0.1 = 0.025.
  m.reset();
  EXPECT_NEAR(m.reward(0.0, 0.0, 0.0, 1.0), 0.025, 1e-12);
}

// With the presence response a face weighs faceWeight on every frame it is seen: no habituation.
TEST(Motivation, PresenceFaceResponseDoesNotHabituate) {
  MotivationParameters p;
  p.faceWeight = 0.25;
  p.faceResponse = FaceResponse::Presence;
  Motivation m(p);
  for (int frame = 1; frame <= 60; ++frame) ASSERT_DOUBLE_EQ(m.reward(0.0, 0.0, 0.0, 1.0), 0.25) << frame;
  EXPECT_DOUBLE_EQ(m.reward(0.0, 0.0, 0.0, 0.0), 0.0);
}

namespace {
// The response for `frames` frames of the same input.
std::vector<double> run(FaceHabituation& h, bool face, int frames) {
  std::vector<double> out;
  for (int i = 0; i < frames; ++i) out.push_back(h.update(face));
  return out;
}
}  // namespace

// A face seen from frame 1 on: attack 0.1 per frame (frames 1..10 -> 0.1..1.0), hold at 1
// to frame 20, then -1/30 per frame (frame 20 + k -> 1 - k/30) to 0 at frame 50, then 0.
TEST(FaceHabituation, AttackHoldAndHabituation) {
  FaceHabituation h;
  const std::vector<double> seen = run(h, true, 70);
  for (int frame = 1; frame <= 10; ++frame) EXPECT_NEAR(seen[frame - 1], 0.1 * frame, 1e-9) << frame;
  for (int frame = 11; frame <= 20; ++frame) EXPECT_DOUBLE_EQ(seen[frame - 1], 1.0) << frame;
  EXPECT_NEAR(seen[20], 29.0 / 30.0, 1e-9);  // frame 21
  EXPECT_NEAR(seen[34], 0.5, 1e-9);          // frame 35: 1 - 15/30
  EXPECT_NEAR(seen[44], 1.0 / 6.0, 1e-9);    // frame 45: 1 - 25/30 = 5/30
  for (int frame = 21; frame <= 50; ++frame) EXPECT_NEAR(seen[frame - 1], 1.0 - (frame - 20) / 30.0, 1e-9) << frame;
  EXPECT_NEAR(seen[49], 0.0, 1e-9);  // frame 50
  for (int frame = 51; frame <= 70; ++frame) EXPECT_DOUBLE_EQ(seen[frame - 1], 0.0) << frame;
}

// A loss of at most 10 frames: 0 while the face is lost, then the count continues.
TEST(FaceHabituation, ShortLossContinuesWhereItWas) {
  {  // in the attack: 5 frames (0.5), 10 lost (0), then frame 6 of the count: 0.6, 0.7...
    FaceHabituation h;
    run(h, true, 5);
    for (double v : run(h, false, 10)) EXPECT_DOUBLE_EQ(v, 0.0);
    const auto again = run(h, true, 3);
    EXPECT_NEAR(again[0], 0.6, 1e-9);
    EXPECT_NEAR(again[1], 0.7, 1e-9);
    EXPECT_NEAR(again[2], 0.8, 1e-9);
  }
  {  // in the hold: 15 frames, 10 lost; frames 16..20 of the count hold 1, frame 21 is 1 - 1/30
    FaceHabituation h;
    run(h, true, 15);
    run(h, false, 10);
    const auto again = run(h, true, 6);
    for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(again[i], 1.0) << i;
    EXPECT_NEAR(again[5], 29.0 / 30.0, 1e-9);
  }
  {  // in the habituation: 30 frames (1 - 10/30), 1 lost, then 1 - 11/30
    FaceHabituation h;
    EXPECT_NEAR(run(h, true, 30).back(), 20.0 / 30.0, 1e-9);
    EXPECT_DOUBLE_EQ(h.update(false), 0.0);
    EXPECT_NEAR(h.update(true), 19.0 / 30.0, 1e-9);
  }
  {  // habituated (60 frames: 0), 10 lost: still habituated, 0
    FaceHabituation h;
    run(h, true, 60);
    run(h, false, 10);
    for (double v : run(h, true, 5)) EXPECT_DOUBLE_EQ(v, 0.0);
  }
}

// A loss of 11 frames or more restarts the attack from 0: 0.1, 0.2, ...
TEST(FaceHabituation, LongLossRestartsTheAttack) {
  {  // habituated (60 frames), 11 lost: rewarding again
    FaceHabituation h;
    run(h, true, 60);
    for (double v : run(h, false, 11)) EXPECT_DOUBLE_EQ(v, 0.0);
    const auto again = run(h, true, 12);
    EXPECT_NEAR(again[0], 0.1, 1e-9);
    EXPECT_NEAR(again[1], 0.2, 1e-9);
    EXPECT_NEAR(again[9], 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(again[11], 1.0);
  }
  {  // in the habituation (30 frames: 2/3), 25 lost: 0.1 again, then the full hold of 20 frames
    FaceHabituation h;
    run(h, true, 30);
    run(h, false, 25);
    const auto again = run(h, true, 21);
    EXPECT_NEAR(again[0], 0.1, 1e-9);
    EXPECT_DOUBLE_EQ(again[19], 1.0);             // frame 20 of the new count
    EXPECT_NEAR(again[20], 29.0 / 30.0, 1e-9);  // frame 21
  }
  {  // in the attack (5 frames: 0.5), 11 lost: starts again at 0.1
    FaceHabituation h;
    run(h, true, 5);
    run(h, false, 11);
    EXPECT_NEAR(h.update(true), 0.1, 1e-9);
  }
}

// The face term in the original reward follows the habituation: a face always there stops
// rewarding (frame 50 on: gaze 0, so the reward is 0.25 * response = 0).
TEST(Motivation, OriginalFaceTermHabituates) {
  Motivation m(MotivationParameters::original());
  std::vector<double> r;
  for (int frame = 1; frame <= 60; ++frame) r.push_back(m.reward(0.0, 0.0, 0.0, 1.0));
  EXPECT_NEAR(r[0], 0.025, 1e-12);    // 0.25 * 0.1
  EXPECT_NEAR(r[14], 0.25, 1e-12);    // frame 15: 0.25 * 1
  EXPECT_NEAR(r[34], 0.125, 1e-9);    // frame 35: 0.25 * 0.5
  EXPECT_NEAR(r[49], 0.0, 1e-9);      // frame 50
  EXPECT_DOUBLE_EQ(r[59], 0.0);       // frame 60
}

TEST(Motivation, CustomWeights) {
  MotivationParameters p;
  p.attentionWeight = 2.0;
  p.hideWeight = 0.5;
  p.drumWeight = 3.0;
  Motivation m(p);
  EXPECT_DOUBLE_EQ(m.reward(1.0, 0.4, 0.1), 2.0 + 0.2 + 0.3);
}
