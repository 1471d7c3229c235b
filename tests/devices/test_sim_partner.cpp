// The simulated partner's response rules, with its random draws pinned by the parameters.
#include <gtest/gtest.h>

#include "devices/sim/simulated_partner.h"
#include "tests/devices/support_partner_script.h"

using namespace eiha::devices;
using eiha::core::ActionId;
using eiha::core::TrialEvent;

namespace {

/// A partner whose delays and durations are fixed: reaction 0.5 s, hide 1.0 s,
/// 3 beats 0.5 s apart after a 0.3 s gaze lead; no glances, boredom, offers or switches.
SimulatedPartnerParameters pinned() {
  SimulatedPartnerParameters p;
  p.answerProbability = 1.0;
  p.reactionMedian_s = 0.5;
  p.reactionMin_s = p.reactionMax_s = 0.5;
  p.hideMin_s = p.hideMax_s = 1.0;
  p.drumBeatsMin = p.drumBeatsMax = 3;
  p.beatIntervalMin_s = p.beatIntervalMax_s = 0.5;
  p.drumGazeLead_s = 0.3;
  p.watchRobotDrumProbability = 0.0;
  p.glanceRate_hz = 1e-9;
  p.boredAfter_s = 1e9;
  p.offerAfter_s = 1e9;
  p.switchAfter_s = 1e9;
  p.initialPeekabooProbability = 1.0;
  return p;
}

struct Script : PartnerScript<Script, SimulatedPartner> {
  explicit Script(SimulatedPartnerParameters p = pinned(), uint64_t seed = 5) : PartnerScript(p, seed) {}
};

}  // namespace

// Robot: hide-face 0..2000, home 2000..3000. Partner: hides 0.5 s after the home
// starts (the robot's reveal, 2500) for 1.0 s (until 3500), then looks back at the robot's face.
TEST(SimulatedPartner, AnswersCompletedPeekabooTurn) {
  Script s;
  s.act(0, 2000, ActionId::HideFace).act(2000, 3000, ActionId::Home).until(6000);
  const auto starts = s.of("partner_hide_start"), ends = s.of("partner_hide_end");
  ASSERT_EQ(starts.size(), 1u);
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_EQ(starts[0].t_ms, 2500);
  EXPECT_EQ(starts[0].detail, R"({"reason":"answer"})");
  EXPECT_EQ(ends[0].t_ms, 3500);
  EXPECT_FALSE(s.partner.state().hiding);
  EXPECT_EQ(s.partner.state().gaze, GazeTarget::RobotFace);
}

TEST(SimulatedPartner, HidingCoversTheFace) {
  Script s;
  s.act(0, 2000, ActionId::HideFace).act(2000, 3000, ActionId::Home).until(3200);
  EXPECT_TRUE(s.partner.state().hiding);
  EXPECT_EQ(s.partner.state().gaze, GazeTarget::Closed);
  EXPECT_EQ(s.partner.state().turn, eiha::core::Behaviour::Peekaboo);
}

// A short home (0.2 s) then no-ops while the partner is about to answer do not stop it.
TEST(SimulatedPartner, NoOpDuringTheReactionDelayKeepsTheAnswer) {
  Script s;
  s.act(0, 2000, ActionId::HideFace).act(2000, 2200, ActionId::Home).act(2200, 2500, ActionId::NoOp).until(6000);
  ASSERT_EQ(s.of("partner_hide_start").size(), 1u);
  EXPECT_EQ(s.of("partner_hide_start")[0].t_ms, 2500);
}

// Home 2000..2200, then the robot starts waving at 2300 (before the 0.5 s reaction
// ends at 2500): no answer; likewise when it starts its next hide-face at once.
TEST(SimulatedPartner, RobotInterruptingTheReactionGetsNoAnswer) {
  Script s;
  s.act(0, 2000, ActionId::HideFace)
      .act(2000, 2200, ActionId::Home)
      .act(2300, 6000, ActionId::RightArmWave)
      .until(8000);
  EXPECT_TRUE(s.of("partner_hide_start").empty());
  Script again;
  again.act(0, 2000, ActionId::HideFace)
      .act(2000, 2200, ActionId::Home)
      .act(2300, 5000, ActionId::HideFace)
      .until(5000);
  EXPECT_TRUE(again.of("partner_hide_start").empty());
}

TEST(SimulatedPartner, UnrelatedActionsAndUnfinishedTurnsGetNoAnswer) {
  Script s;
  s.act(0, 2000, ActionId::RightArmWave).act(2000, 3000, ActionId::Home).until(5000);
  s.act(5000, 7000, ActionId::HideFace)
      .act(7000, 8000, ActionId::LeftArmUp)
      .until(10000);  // hide-face not closed by home
  s.act(10000, 11000, ActionId::StartDrum).act(11000, 12000, ActionId::RightArmDown).until(14000);  // no drum-hit
  EXPECT_TRUE(s.of("partner_hide_start").empty());
  EXPECT_TRUE(s.of("partner_drum_start").empty());
  EXPECT_TRUE(s.of("beat").empty());
}

// Robot: start-drum 0..1000, drum-hit 1000..1600, drum-hit 1600..2200, right-arm-down
// 2200..3000. Partner: reaction 0.5 s after the arm starts down (2700), looks at its
// e-drum, first beat 0.3 s later (3000), then 3500 and 4000; the turn ends with the last beat.
TEST(SimulatedPartner, AnswersCompletedDrummingTurnWithBeats) {
  Script s;
  s.act(0, 1000, ActionId::StartDrum).act(1000, 1600, ActionId::DrumHit).act(1600, 2200, ActionId::DrumHit);
  s.act(2200, 3000, ActionId::RightArmDown).until(3200);
  EXPECT_EQ(s.partner.state().gaze, GazeTarget::EDrum);
  EXPECT_TRUE(s.partner.state().drumming);
  s.until(7000);
  const auto beats = s.of("beat");
  ASSERT_EQ(beats.size(), 3u);
  EXPECT_EQ(beats[0].t_ms, 3000);
  EXPECT_EQ(beats[1].t_ms, 3500);
  EXPECT_EQ(beats[2].t_ms, 4000);
  for (const auto& b : beats) {
    EXPECT_EQ(b.detail, R"({"source":"partner"})");
    EXPECT_GE(b.value, 0.2);
    EXPECT_LE(b.value, 1.0);
  }
  ASSERT_EQ(s.of("partner_drum_start").size(), 1u);
  EXPECT_EQ(s.of("partner_drum_start")[0].t_ms, 3000);
  EXPECT_EQ(s.of("partner_drum_end")[0].t_ms, 4000);
  EXPECT_FALSE(s.partner.state().drumming);
  EXPECT_EQ(s.partner.state().gaze, GazeTarget::RobotFace);  // looked back 0.4 s after the last beat
}

TEST(SimulatedPartner, DrummingTurnMayEndWithHome) {
  Script s;
  s.act(0, 1000, ActionId::StartDrum).act(1000, 1600, ActionId::NoOp).act(1600, 2200, ActionId::DrumHit);
  s.act(2200, 3000, ActionId::Home).until(7000);
  EXPECT_EQ(s.of("beat").size(), 3u);
}

// A robot turn completed while the partner is still hiding is not answered.
TEST(SimulatedPartner, BusyPartnerDoesNotAnswer) {
  Script s;
  s.act(0, 2000, ActionId::HideFace).act(2000, 3000, ActionId::Home);  // answered 2500..3500
  s.act(3000, 3100, ActionId::HideFace).act(3100, 3400, ActionId::Home).until(8000);
  EXPECT_EQ(s.of("partner_hide_start").size(), 1u);
}

TEST(SimulatedPartner, WatchesTheRobotsDrummingArm) {
  SimulatedPartnerParameters p = pinned();
  p.watchRobotDrumProbability = 1.0;
  Script s(p);
  s.until(100);
  s.partner.robotActionStarted(100, ActionId::StartDrum);
  EXPECT_EQ(s.partner.state().gaze, GazeTarget::RobotHand);
}

// Without any exchange for boredAfter_s the partner starts looking away.
TEST(SimulatedPartner, LooksAwayWhenBored) {
  SimulatedPartnerParameters p = pinned();
  p.boredAfter_s = 10.0;
  Script s(p);
  s.until(9900);
  EXPECT_FALSE(s.partner.state().bored);
  s.until(10000);
  EXPECT_TRUE(s.partner.state().bored);
  EXPECT_EQ(s.partner.state().gaze, GazeTarget::Away);
  ASSERT_FALSE(s.of("gaze").empty());
  EXPECT_EQ(s.of("gaze").back().detail, R"({"target":"away"})");
  EXPECT_EQ(s.of("gaze").back().t_ms, 10000);
}

// After a lull of offerAfter_s the partner offers its preferred game (here peek-a-boo).
TEST(SimulatedPartner, OffersItsPreferredGameAfterALull) {
  SimulatedPartnerParameters p = pinned();
  p.offerAfter_s = 5.0;
  Script s(p);
  s.until(8000);
  const auto starts = s.of("partner_hide_start");
  ASSERT_EQ(starts.size(), 1u);
  EXPECT_EQ(starts[0].t_ms, 5000);
  EXPECT_EQ(starts[0].detail, R"({"reason":"offer"})");
}

// Three answered peek-a-boo exchanges in a row: the partner now prefers drumming.
TEST(SimulatedPartner, SwitchesPreferenceAfterThreeExchanges) {
  Script s;
  EXPECT_EQ(s.partner.state().preferred, eiha::core::Behaviour::Peekaboo);
  for (int k = 0; k < 3; ++k) {
    const int64_t t0 = k * 6000;
    s.act(t0, t0 + 2000, ActionId::HideFace).act(t0 + 2000, t0 + 3000, ActionId::Home).until(t0 + 6000);
  }
  EXPECT_EQ(s.of("partner_hide_start").size(), 3u);
  EXPECT_EQ(s.partner.state().preferred, eiha::core::Behaviour::Drumming);
  EXPECT_EQ(s.of("partner_prefers").back().detail, R"({"game":"drumming"})");
}

// Same seed and the same robot behaviour: the same events (default parameters, with noise).
TEST(SimulatedPartner, DeterministicFromSeed) {
  auto run = [](uint64_t seed) {
    Script s(SimulatedPartnerParameters{}, seed);
    for (int k = 0; k < 20; ++k) {
      const int64_t t0 = k * 7000;
      s.act(t0, t0 + 2000, ActionId::HideFace)
          .act(t0 + 2000, t0 + 3000, ActionId::Home)
          .act(t0 + 3000, t0 + 3300, ActionId::NoOp);
      s.act(t0 + 3300, t0 + 3600, ActionId::NoOp).until(t0 + 7000);
    }
    std::vector<std::string> lines;
    for (const auto& e : s.events)
      lines.push_back(std::to_string(e.t_ms) + e.kind + e.detail + std::to_string(e.value));
    return lines;
  };
  EXPECT_EQ(run(11), run(11));
  EXPECT_NE(run(11), run(12));
}
