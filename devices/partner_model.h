#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/action_repertoire.h"
#include "core/trial_event.h"

namespace eiha::devices {

/// Where the partner's gaze is directed.
enum class GazeTarget { RobotFace, RobotBody, RobotHand, ToyDrum, EDrum, Away, Closed };
/// "robot_face", "robot_body", "robot_hand", "toy_drum", "e_drum", "away", "closed" (eyes covered).
const char* gazeTargetName(GazeTarget target);

/// What a camera could see of the partner at one moment.
struct PartnerState {
  GazeTarget gaze = GazeTarget::RobotFace;
  double headYaw_deg = 0.0;                   ///< + = toward the robot's left (stage +x)
  double headPitch_deg = 0.0;                 ///< + = down
  bool hiding = false;                        ///< hands over the face (peek-a-boo)
  bool drumming = false;                      ///< in a drumming turn
  double drumHandPhase = 0.0;                 ///< 1 right at a beat, decaying to 0 (for rendering the hand)
  std::optional<eiha::core::Behaviour> turn;  ///< the partner's own turn in progress
  eiha::core::Behaviour preferred = eiha::core::Behaviour::Peekaboo;
  bool bored = false;
};

/// Which simulated human sits in front of the robot.
enum class PartnerProfile {
  Teacher,  ///< the paper's single trained teacher who shapes the robot (devices/sim/teaching_partner.h), default
  Naive,    ///< a friendly untrained partner who watches the robot's face most of the time (simulated_partner.h)
};
/// "teacher", "naive".
const char* partnerProfileName(PartnerProfile profile);
/// Parses "teacher" / "naive"; nullopt otherwise.
std::optional<PartnerProfile> parsePartnerProfile(std::string_view name);

/// A simulated human partner as the simulated world drives it. It sees only
/// what a person in the room sees: which action the robot starts and ends,
/// never the EIHA condition or the robot's internal state. Deterministic from
/// its seed; not thread safe (the trial thread).
class PartnerModel {
 public:
  virtual ~PartnerModel() = default;
  /// The robot visibly starts / finishes an action at t_ms.
  virtual void robotActionStarted(int64_t t_ms, eiha::core::ActionId action) = 0;
  virtual void robotActionEnded(int64_t t_ms, eiha::core::ActionId action) = 0;
  /// Runs the partner up to t_ms (non-decreasing), appending what it did:
  /// partner_hide_start/_end, partner_drum_start/_end (detail {"reason":"answer"|"offer"}),
  /// beat (value = velocity, detail {"source":"partner"}), gaze (on change, detail {"target":...}),
  /// and profile-specific events (documented by each profile).
  virtual void advance(int64_t t_ms, std::vector<eiha::core::TrialEvent>& events) = 0;
  virtual const PartnerState& state() const = 0;
  virtual PartnerProfile profile() const = 0;
};

}  // namespace eiha::devices
