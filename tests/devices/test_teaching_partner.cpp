// The teacher's rules (devices/sim/teaching_partner.h, docs/simulation.md "The teacher") one by
// one on scripted robot action sequences, with its random draws pinned by the parameters.
#include <gtest/gtest.h>

#include <cmath>

#include "devices/sim/teaching_partner.h"
#include "tests/devices/support_partner_script.h"

using namespace eiha::devices;
using eiha::core::ActionId;
using eiha::core::Behaviour;
using eiha::core::TrialEvent;

namespace {

/// Delays and durations fixed: reaction 0.5 s, hide 1.0 s, 3 beats 0.5 s apart,
/// eye contact changes 0.3 s after a move starts; every complete turn answered; no glances.
TeacherParameters pinned() {
  TeacherParameters p;
  p.answerProbability = 1.0;
  p.reactionMedian_s = 0.5;
  p.reactionMin_s = p.reactionMax_s = 0.5;
  p.hideMin_s = p.hideMax_s = 1.0;
  p.drumBeatsMin = p.drumBeatsMax = 3;
  p.beatIntervalMin_s = p.beatIntervalMax_s = 0.5;
  p.gazeReaction_s = 0.3;
  p.glanceRate_hz = 0.0;
  return p;
}

struct Script : PartnerScript<Script, TeachingPartner> {
  explicit Script(TeacherParameters p = pinned(), uint64_t seed = 7) : PartnerScript(p, seed) {}
  GazeTarget gaze() const { return partner.state().gaze; }
  /// Times of the gaze events with this target.
  std::vector<int64_t> gazeTimes(const char* target) const {
    std::vector<int64_t> out;
    const std::string detail = std::string(R"({"target":")") + target + "\"}";
    for (const auto& e : of("gaze"))
      if (e.detail == detail) out.push_back(e.t_ms);
    return out;
  }
  /// One peek-a-boo turn from t: hide-face t..t+4800, home t+4800..t+9650 (the iCub timing).
  Script& peekaboo(int64_t t) { return act(t, t + 4800, ActionId::HideFace).act(t + 4800, t + 9650, ActionId::Home); }
};

}  // namespace

// Rule 5: the home after hide-face starts at 4800; she hides 0.5 s later (5300) for 1.0 s
// (until 6300), eyes covered, and reappears looking at the robot's face.
TEST(TeachingPartner, AnswersPeekabooAtTheReveal) {
  Script s;
  s.peekaboo(0).until(12000);
  const auto starts = s.of("partner_hide_start"), ends = s.of("partner_hide_end");
  ASSERT_EQ(starts.size(), 1u);
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_EQ(starts[0].t_ms, 5300);
  EXPECT_EQ(starts[0].detail, R"({"reason":"answer"})");
  EXPECT_EQ(ends[0].t_ms, 6300);
  EXPECT_EQ(s.gazeTimes("closed"), std::vector<int64_t>{5300});
  EXPECT_EQ(s.gazeTimes("robot_face"), std::vector<int64_t>{6300});
  EXPECT_EQ(s.gaze(), GazeTarget::RobotFace);
}

// Rules 1 and 2: eye contact during hide-face (given 0.3 s after each move starts, she
// already looks at the face at the start); a wave at 10000 loses it at 10300; start-drum
// at 20000 keeps it withheld (preparation); the first drum-hit at 26800 brings it back at 27100.
TEST(TeachingPartner, EyeContactOnlyForCharacteristicActionsAndHandOver) {
  Script s;
  s.act(0, 4800, ActionId::HideFace);
  EXPECT_EQ(s.gaze(), GazeTarget::RobotFace);
  s.act(4800, 9650, ActionId::Home).until(10000);
  s.act(10000, 17750, ActionId::RightArmWave);
  EXPECT_EQ(s.gazeTimes("robot_body"), std::vector<int64_t>{10300});
  EXPECT_EQ(s.gaze(), GazeTarget::RobotBody);
  s.act(20000, 26800, ActionId::StartDrum);
  EXPECT_EQ(s.gaze(), GazeTarget::RobotBody);  // no change, so no further gaze event
  EXPECT_EQ(s.gazeTimes("robot_body").size(), 1u);
  s.act(26800, 31350, ActionId::DrumHit);
  EXPECT_EQ(s.gaze(), GazeTarget::RobotFace);
  EXPECT_EQ(s.gazeTimes("robot_face").back(), 27100);
}

// Rule 4: hits 1-3 of a turn earn eye contact, the 4th (starting 6800 + 3 x 4550 = 20450
// after start-drum 0..6800) loses it at 20750 while the robot goes on hitting.
TEST(TeachingPartner, LongDrummingTurnLosesEyeContact) {
  Script s;
  s.act(0, 6800, ActionId::StartDrum);
  int64_t t = 6800;
  for (int hit = 1; hit <= 3; ++hit, t += 4550) {
    s.act(t, t + 4550, ActionId::DrumHit);
    EXPECT_EQ(s.gaze(), GazeTarget::RobotFace) << "hit " << hit;
  }
  ASSERT_EQ(t, 20450);
  s.act(t, t + 4550, ActionId::DrumHit);
  EXPECT_EQ(s.gaze(), GazeTarget::RobotBody);
  EXPECT_EQ(s.gazeTimes("robot_body").back(), 20750);
}

// Rule 6: start-drum 0..6800, drum-hit 6800..11350, home from 11350: 3 beats at
// 11350 + 500 = 11850, 12350, 12850 while she keeps looking at the robot's face.
TEST(TeachingPartner, AnswersDrummingTurnWithBeatsLookingAtTheRobot) {
  Script s;
  s.act(0, 6800, ActionId::StartDrum).act(6800, 11350, ActionId::DrumHit).act(11350, 16200, ActionId::Home);
  s.until(20000);
  const auto beats = s.of("beat");
  ASSERT_EQ(beats.size(), 3u);
  EXPECT_EQ(beats[0].t_ms, 11850);
  EXPECT_EQ(beats[1].t_ms, 12350);
  EXPECT_EQ(beats[2].t_ms, 12850);
  for (const auto& b : beats) EXPECT_EQ(b.detail, R"({"source":"partner"})");
  ASSERT_EQ(s.of("partner_drum_start").size(), 1u);
  EXPECT_EQ(s.of("partner_drum_start")[0].t_ms, 11850);
  EXPECT_EQ(s.of("partner_drum_end")[0].t_ms, 12850);
  EXPECT_TRUE(s.gazeTimes("e_drum").empty());
  EXPECT_EQ(s.gaze(), GazeTarget::RobotFace);
}

// Rule 7: a wave starting inside the 0.5 s reaction delay (home at 4800, wave at 5000)
// cancels the answer; an unfinished drumming turn (start-drum, home) is not answered and
// its home gets no eye contact; a right-arm-down closes a drumming turn like home.
TEST(TeachingPartner, NoAnswerForInterruptedOrUnfinishedTurns) {
  Script s;
  s.act(0, 4800, ActionId::HideFace).act(4800, 5000, ActionId::Home).act(5000, 12750, ActionId::LeftArmWave);
  s.act(20000, 26800, ActionId::StartDrum).act(26800, 31650, ActionId::Home).until(40000);
  EXPECT_TRUE(s.of("partner_hide_start").empty());
  EXPECT_TRUE(s.of("beat").empty());
  EXPECT_EQ(s.gaze(), GazeTarget::RobotBody);

  Script d;
  d.act(0, 6800, ActionId::StartDrum).act(6800, 11350, ActionId::DrumHit);
  d.act(11350, 15350, ActionId::RightArmDown).until(20000);
  EXPECT_EQ(d.of("beat").size(), 3u);
}

// Rule 3: after hide-face (0..4800) the robot holds with no-ops from 4800; at 4800 + 2000
// she withholds eye contact; the home at 9000 (the reveal) brings it back at 9300 and is answered.
TEST(TeachingPartner, LongPauseLosesEyeContact) {
  Script s;
  s.act(0, 4800, ActionId::HideFace);
  for (int64_t t = 4800; t < 9000; t += 200) s.act(t, t + 200, ActionId::NoOp);
  EXPECT_EQ(s.gazeTimes("robot_body"), std::vector<int64_t>{6800});
  s.act(9000, 13850, ActionId::Home).until(16000);
  EXPECT_EQ(s.gazeTimes("robot_face").front(), 9300);
  ASSERT_EQ(s.of("partner_hide_start").size(), 1u);
  EXPECT_EQ(s.of("partner_hide_start")[0].t_ms, 9500);
}

// Rule 8: three answered peek-a-boo turns in a row (answers at 5300, 15300, 25300) retire
// the game at the third answer; the fourth turn (from 30000) is not answered and its
// hide-face gets no eye contact (withheld at 30300).
TEST(TeachingPartner, RetiresAnEstablishedGame) {
  Script s;
  s.peekaboo(0).until(10000).peekaboo(10000).until(20000).peekaboo(20000).until(30000);
  EXPECT_TRUE(s.partner.retired(Behaviour::Peekaboo));
  EXPECT_FALSE(s.partner.retired(Behaviour::Drumming));
  const auto retires = s.of("partner_retires");
  ASSERT_EQ(retires.size(), 1u);
  EXPECT_EQ(retires[0].t_ms, 25300);
  EXPECT_EQ(retires[0].detail, R"({"game":"peekaboo"})");
  ASSERT_EQ(s.of("partner_hide_start").size(), 3u);
  s.peekaboo(30000).until(42000);
  EXPECT_EQ(s.of("partner_hide_start").size(), 3u);
  EXPECT_EQ(s.gazeTimes("robot_body").front(), 30300);
  // Drumming stays open: its turn is answered.
  s.act(42000, 48800, ActionId::StartDrum).act(48800, 53350, ActionId::DrumHit).act(53350, 58200, ActionId::Home);
  s.until(60000);
  EXPECT_EQ(s.of("beat").size(), 3u);
}

// Rule 8: a non-game move between answered turns breaks the run (2 answered, wave,
// 2 answered: not retired), a rest home does not (hide-face, home, home, hide-face ...).
TEST(TeachingPartner, RunIsBrokenByNonGameMovesNotByRestHomes) {
  Script s;
  s.peekaboo(0).until(10000).peekaboo(10000).until(20000);
  s.act(20000, 27750, ActionId::RightArmWave);
  s.peekaboo(30000).until(40000).peekaboo(40000).until(50000);
  EXPECT_FALSE(s.partner.retired(Behaviour::Peekaboo));
  EXPECT_EQ(s.partner.answeredRun(), 2);
  s.act(50000, 52700, ActionId::Home);  // rest home
  s.peekaboo(53000).until(63000);
  EXPECT_TRUE(s.partner.retired(Behaviour::Peekaboo));
}

// Rule 9: one minute of a robot at rest (no moves at all): no offers, no look-aways,
// no gaze change.
TEST(TeachingPartner, NeverOffersOrLooksAway) {
  Script s;
  s.until(60000);
  EXPECT_TRUE(s.events.empty());
  EXPECT_EQ(s.gaze(), GazeTarget::RobotFace);
  EXPECT_FALSE(s.partner.state().hiding);
  EXPECT_FALSE(s.partner.state().drumming);
}

// The teacher's gaze targets keep her face in the robot's view: looking at the robot's
// body turns her head down by under 10 degrees (the face detector's free range), her face is
// turned to the robot (|yaw| < 1 degree).
TEST(TeachingPartner, WithheldEyeContactKeepsTheFaceFrontal) {
  Script s;
  s.act(0, 7750, ActionId::LeftArmWave);
  ASSERT_EQ(s.gaze(), GazeTarget::RobotBody);
  EXPECT_GT(s.partner.state().headPitch_deg, 2.0);
  EXPECT_LT(s.partner.state().headPitch_deg, 10.0);
  EXPECT_LT(std::abs(s.partner.state().headYaw_deg), 1.0);
}
