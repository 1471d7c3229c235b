#pragma once

#include <optional>
#include <vector>

#include "devices/action_library.h"
#include "devices/robot_body.h"

namespace eiha::devices {

/// What happened during one SimulatedICub::advance call.
struct RobotMotionReport {
  /// The action that finished during this interval, and when (seconds after the interval's start).
  std::optional<eiha::core::ActionId> finished;
  double finishedAfter_s = 0.0;
  bool timedOut = false;  ///< a block of it hit the block timeout
  /// Drum contacts (a drum_contact block completing), seconds after the interval's start.
  std::vector<double> drumContactsAfter_s;
};

/// The simulated iCub: 38 joints moving toward each block's targets at the
/// block's joint speeds (deg/s, constant velocity). A block completes when all
/// its joints are on target (exactly, within the integration step) or after
/// the block timeout (5 s); the action finishes after its last block and its
/// minimum duration. Time advances only through advance(), so the robot is
/// deterministic on a virtual clock. Not thread safe (the trial thread).
class SimulatedICub : public RobotBody {
 public:
  explicit SimulatedICub(ActionLibrary library);

  std::vector<double> jointAngles_deg() const override { return joints_; }
  void execute(eiha::core::ActionId action) override;
  bool actionFinished() const override { return !current_.has_value(); }
  std::optional<eiha::core::ActionId> currentAction() const override { return current_; }

  /// Moves the joints by dt_s seconds of virtual time; reports completions.
  RobotMotionReport advance(double dt_s);

  /// Seconds since the current action started (0 when idle).
  double actionElapsed_s() const { return actionElapsed_s_; }
  /// Index of the block running now (0-based; meaningless when idle).
  size_t currentBlock() const { return block_; }
  const std::vector<double>& joints() const { return joints_; }
  const ActionLibrary& library() const { return library_; }

 private:
  ActionLibrary library_;  // immutable
  std::vector<double> joints_;
  std::optional<eiha::core::ActionId> current_;
  size_t block_ = 0;
  double blockElapsed_s_ = 0.0;
  double actionElapsed_s_ = 0.0;
  bool timedOut_ = false;
};

}  // namespace eiha::devices
