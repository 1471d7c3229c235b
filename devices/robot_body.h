#pragma once

#include <optional>
#include <vector>

#include "core/action_repertoire.h"

namespace eiha::devices {

/// The robot as the trial sees it: 38 joint encoders and one action at a time.
/// Implemented by SimulatedICub and by real robot drivers.
/// Thread affinity: the trial thread (implementations document their own).
class RobotBody {
 public:
  virtual ~RobotBody() = default;
  /// Joint angles in degrees, 38 values in SensorLayout joint order (head 3,
  /// eyes 3, left arm 7, left hand 9, right arm 7, right hand 9).
  virtual std::vector<double> jointAngles_deg() const = 0;
  /// Starts `action` (replacing a running one).
  virtual void execute(eiha::core::ActionId action) = 0;
  /// True when no action is running (the last one reached all its targets or timed out).
  virtual bool actionFinished() const = 0;
  /// The action running now; nullopt when idle.
  virtual std::optional<eiha::core::ActionId> currentAction() const = 0;
};

}  // namespace eiha::devices
