#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/action_repertoire.h"
#include "core/random.h"
#include "core/trial_event.h"
#include "devices/partner_model.h"
#include "devices/sim/sim_geometry.h"

namespace eiha::devices {

/// Every parameter of the simulated partner (docs/simulation.md explains each).
/// Times in seconds. Identical for all conditions: the partner never sees the condition.
struct SimulatedPartnerParameters {
  // Answering the robot's turns.
  double answerProbability = 0.95;  ///< a completed, seen, uninterrupted robot turn is answered
  double reactionMedian_s = 0.45;   ///< reaction delay from the robot turn's completion: log-normal
  double reactionLogSd = 0.35;      ///< sd of ln(delay)
  double reactionMin_s = 0.2, reactionMax_s = 1.2;
  // Peek-a-boo: hiding the face.
  double hideMean_s = 1.5, hideSd_s = 0.4;  ///< normal, clipped to [hideMin_s, hideMax_s]
  double hideMin_s = 0.5, hideMax_s = 2.5;
  // Drumming on the e-drum.
  int drumBeatsMin = 2, drumBeatsMax = 5;                    ///< beats per turn, uniform
  double beatIntervalMean_s = 0.5, beatIntervalSd_s = 0.05;  ///< ~120 bpm, normal, clipped
  double beatIntervalMin_s = 0.3, beatIntervalMax_s = 0.8;
  double beatVelocityMean = 0.7, beatVelocitySd = 0.12;  ///< 0..1, clipped to [0.2, 1]
  double drumGazeLead_s = 0.3;                           ///< looks down at the e-drum this long before the first beat
  double lookBackAfterDrum_s = 0.4;  ///< looks back at the robot's face this long after the last beat
  // Gaze.
  double watchRobotDrumProbability = 0.8;  ///< follows the robot's drumming arm with the eyes
  double glanceRate_hz = 0.25;             ///< short glances away from the robot's face while watching
  double glanceMin_s = 0.2, glanceMax_s = 0.6;
  double headFollow = 0.7;  ///< fraction of a gaze shift made by the head (the rest by the eyes)
  // Boredom (no reciprocity for a while) and offers.
  double boredAfter_s = 30.0;  ///< without an answered exchange, the partner starts looking away
  double lookAwayMin_s = 2.0, lookAwayMax_s = 6.0;
  double lookBackMin_s = 2.0, lookBackMax_s = 5.0;
  double recaptureProbability = 0.5;  ///< a waving / arm-raising robot recaptures a bored partner's gaze
  double offerAfter_s = 15.0;         ///< after a lull this long the partner offers its preferred game
  // Preferred game (for offers).
  double initialPeekabooProbability = 0.5;
  int switchAfterExchanges = 3;  ///< switch preference after this many answered exchanges in a row
  double switchAfter_s = 150.0;  ///< or after this long with one preference
};

/// The "naive" partner profile: a friendly, untrained partner. It sees only what a
/// person in the room sees: the robot's movements (which action starts and
/// ends), never the EIHA condition or the robot's internal state.
///
/// Rules (docs/simulation.md): answers a robot peek-a-boo turn (hide-face,
/// then home) by hiding its face for 0.5-2.5 s, and a drumming turn
/// (start-drum, drum-hit x n, then right-arm-down or home) by a few beats on
/// the e-drum, a reaction delay after the turn's closing movement (home /
/// right-arm-down) starts; does not answer when the robot starts another
/// movement (anything but no-op or home) during the delay,
/// when it looks away, or when busy with its own turn; looks away when bored;
/// offers its preferred game after a lull and switches preference.
/// Deterministic from its seed; not thread safe (the trial thread).
class SimulatedPartner : public PartnerModel {
 public:
  SimulatedPartner(SimulatedPartnerParameters parameters, uint64_t seed);

  /// The robot visibly starts / finishes an action at t_ms.
  void robotActionStarted(int64_t t_ms, eiha::core::ActionId action) override;
  void robotActionEnded(int64_t t_ms, eiha::core::ActionId action) override;
  /// Runs the partner up to t_ms (non-decreasing), appending what it did:
  /// partner_hide_start/_end, partner_drum_start/_end (detail {"reason":"answer"|"offer"}),
  /// beat (value = velocity, detail {"source":"partner"}), gaze (on change, detail {"target":...}),
  /// partner_prefers (detail {"game":...}).
  void advance(int64_t t_ms, std::vector<eiha::core::TrialEvent>& events) override;

  const PartnerState& state() const override { return state_; }
  PartnerProfile profile() const override { return PartnerProfile::Naive; }
  const SimulatedPartnerParameters& parameters() const { return parameters_; }

 private:
  enum class Tracker { Idle, Hidden, DrumStarted, DrumHitting };
  struct Pending {
    eiha::core::Behaviour game;
    double at_s;
    bool offer;
  };
  void setGaze(double t_s, GazeTarget target, std::vector<eiha::core::TrialEvent>& events);
  void startTurn(double t_s, eiha::core::Behaviour game, bool offer, std::vector<eiha::core::TrialEvent>& events);
  void robotTurnCompleted(double t_s, eiha::core::Behaviour game);
  void noteExchange(double t_s, eiha::core::Behaviour game, std::vector<eiha::core::TrialEvent>& events);
  static int64_t ms(double t_s);

  SimulatedPartnerParameters parameters_;
  eiha::core::Random random_;
  PartnerState state_;
  double now_s_ = 0.0;
  std::vector<eiha::core::TrialEvent> queued_;  // events produced by robot observations, flushed by advance

  Tracker tracker_ = Tracker::Idle;
  std::optional<eiha::core::ActionId> robotAction_;
  std::optional<Pending> pending_;
  bool closing_ = false;  // the robot is making the closing movement of a turn
  // Own turn in progress.
  double turnEnd_s_ = 0.0;
  bool turnIsOffer_ = false;
  std::vector<double> beatTimes_s_;
  size_t nextBeat_ = 0;
  double lastBeat_s_ = -1e9;
  double gazeBack_s_ = -1.0;  // when > 0: return the gaze to the robot's face at this time
  // Glances, boredom, offers, preference.
  double glanceEnd_s_ = -1.0;
  double nextGlance_s_ = 0.0;
  double lastReciprocity_s_ = 0.0;
  double lastOffer_s_ = -1e9;
  double awayUntil_s_ = -1.0;
  double nextAway_s_ = -1.0;
  double preferenceSince_s_ = 0.0;
  int exchangeRun_ = 0;
  std::optional<eiha::core::Behaviour> lastExchangeGame_;
};

}  // namespace eiha::devices
