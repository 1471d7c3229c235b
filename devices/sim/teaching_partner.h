#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/action_repertoire.h"
#include "core/random.h"
#include "core/trial_event.h"
#include "devices/partner_model.h"

namespace eiha::devices {

/// Every parameter of the trained teacher (docs/simulation.md gives the reason for each).
/// Times in seconds. Identical for all conditions: the teacher never sees the condition.
struct TeacherParameters {
  // Answering the robot's turns (as the naive partner: the same person's reactions).
  double answerProbability = 0.95;  ///< a completed, uninterrupted turn of an open game is answered
  double reactionMedian_s = 0.45;   ///< delay from the start of the robot's closing movement, log-normal
  double reactionLogSd = 0.35;
  double reactionMin_s = 0.2, reactionMax_s = 1.2;
  double hideMean_s = 1.5, hideSd_s = 0.4, hideMin_s = 0.5, hideMax_s = 2.5;  ///< peek-a-boo hide
  int drumBeatsMin = 2, drumBeatsMax = 5;                                      ///< beats per drumming answer
  double beatIntervalMean_s = 0.5, beatIntervalSd_s = 0.05, beatIntervalMin_s = 0.3, beatIntervalMax_s = 0.8;
  double beatVelocityMean = 0.7, beatVelocitySd = 0.12;
  // Shaping with eye contact.
  double gazeReaction_s = 0.3;  ///< eye contact is given or withdrawn this long after the robot's action starts
  double pauseTolerance_s = 2.0;  ///< a robot that pauses (no-ops) longer than this loses eye contact until it moves
  int hitsPerTurn = 3;  ///< drum-hits of one turn that earn eye contact; later hits of the same turn do not
  double glanceRate_hz = 0.1;   ///< brief glances at the robot's body during play (Poisson)
  double glanceMin_s = 0.2, glanceMax_s = 0.6;
  double headFollow = 0.7;  ///< fraction of a gaze shift made by the head
  // Moving the robot from one game to the other.
  int establishedAfterTurns = 3;  ///< answered turns in a row after which a game counts as established and is retired
};

/// The "teacher" partner profile: the single trained interaction partner of
/// the paper, who shapes the robot with visual attention and answers its
/// turns. It sees only the robot's movements (which action starts and ends).
///
/// Rules (each justified in docs/simulation.md):
///  1. Eye contact rewards the games only: while the robot makes the
///     characteristic action or the hand-over of an open game (hide-face, the
///     home that reveals; drum-hit, the home or right-arm-down that closes a
///     drumming turn; no-ops inside these), the teacher looks at the robot's
///     face. For every other move (start-drum, which only prepares a turn; arm
///     up, down, wave, a home that closes nothing, an unfinished turn) she
///     withholds eye contact by looking at the robot's body, staying face to
///     face (her face remains in the robot's view). A repeated non-game move
///     is treated the same each time; the teacher does not leave or look away.
///     A pause (no-ops) longer than pauseTolerance_s loses eye contact too:
///     she rewards the game's moves, not a robot frozen in a pose; so does a
///     drum-hit beyond hitsPerTurn in one turn: she waits for the hand-over.
///  2. Peek-a-boo answer: when the robot's hands come down (the home after
///     hide-face), she hides her face after a reaction delay, then reappears
///     looking at the robot ("boo").
///  3. Drumming answer: when the robot closes a drumming turn (start-drum,
///     drum-hit x n, then home or right-arm-down), she plays a few beats on the
///     e-drum after a reaction delay, looking at the robot.
///  4. No answer when the robot starts another movement (anything but no-op
///     or home) during the reaction delay, for unfinished turns, for a game
///     that is retired, or while her own turn runs.
///  5. Switching: after `establishedAfterTurns` answered turns of one game in
///     a row (the learning criterion as she sees it), that game is established
///     and retired: she stops answering it and withholds eye contact during it
///     (event partner_retires {"game":...}), so its values fall and the robot
///     explores again; the other game stays open and is answered.
///  6. No offers and no boredom: she never starts a game herself and never
///     looks away, because the engagement scores cannot tell who started a
///     game and a face loss reads as hiding.
/// Deterministic from its seed; not thread safe (the trial thread).
class TeachingPartner : public PartnerModel {
 public:
  TeachingPartner(TeacherParameters parameters, uint64_t seed);

  void robotActionStarted(int64_t t_ms, eiha::core::ActionId action) override;
  void robotActionEnded(int64_t t_ms, eiha::core::ActionId action) override;
  void advance(int64_t t_ms, std::vector<eiha::core::TrialEvent>& events) override;
  const PartnerState& state() const override { return state_; }
  PartnerProfile profile() const override { return PartnerProfile::Teacher; }

  const TeacherParameters& parameters() const { return parameters_; }
  /// True once the game is established and retired (rule 5).
  bool retired(eiha::core::Behaviour game) const { return retired_[static_cast<int>(game)]; }
  /// Answered turns in a row of the game now running (rule 5), 0 after a break.
  int answeredRun() const { return run_; }

 private:
  enum class Tracker { Idle, Hidden, DrumStarted, DrumHitting };
  struct Pending {
    eiha::core::Behaviour game;
    double at_s;
  };
  void setGaze(double t_s, GazeTarget target, std::vector<eiha::core::TrialEvent>& events);
  void startAnswer(double t_s, eiha::core::Behaviour game, std::vector<eiha::core::TrialEvent>& events);
  void countAnswer(double t_s, eiha::core::Behaviour game, std::vector<eiha::core::TrialEvent>& events);
  void breakRun() { run_ = 0; }
  double nextGlanceAfter(double t_s);
  bool open(eiha::core::Behaviour game) const { return !retired(game); }
  static int64_t ms(double t_s);

  TeacherParameters parameters_;
  eiha::core::Random random_;
  PartnerState state_;
  double now_s_ = 0.0;
  std::vector<eiha::core::TrialEvent> queued_;  // produced by robot observations, flushed by advance

  Tracker tracker_ = Tracker::Idle;
  int hits_ = 0;  // drum-hits of the robot's current drumming turn
  std::optional<Pending> pending_;
  // Own turn in progress.
  double hideEnd_s_ = 0.0;
  std::vector<double> beatTimes_s_;
  size_t nextBeat_ = 0;
  double lastBeat_s_ = -1e9;
  // Eye contact (rule 1): the target she turns to at gazeDue_s_, and the one she keeps between turns.
  GazeTarget wanted_ = GazeTarget::RobotFace;
  double gazeDue_s_ = -1.0;
  double pauseSince_s_ = -1.0;  // the robot has been pausing (no-ops) since then; < 0: moving
  double glanceEnd_s_ = -1.0;
  double nextGlance_s_ = 0.0;
  // Switching (rule 5).
  std::array<bool, eiha::core::kBehaviourCount> retired_{};
  std::optional<eiha::core::Behaviour> runGame_;
  int run_ = 0;
};

}  // namespace eiha::devices
