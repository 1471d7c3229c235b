#include "devices/sim/simulated_icub.h"

#include <algorithm>
#include <cmath>

namespace eiha::devices {

SimulatedICub::SimulatedICub(ActionLibrary library) : library_(std::move(library)), joints_(library_.restPose_deg()) {}

void SimulatedICub::execute(eiha::core::ActionId action) {
  current_ = action;
  block_ = 0;
  blockElapsed_s_ = 0.0;
  actionElapsed_s_ = 0.0;
  timedOut_ = false;
}

RobotMotionReport SimulatedICub::advance(double dt_s) {
  RobotMotionReport report;
  double used_s = 0.0;  // of dt_s
  while (current_) {
    const ActionDefinition& def = library_.definition(*current_);
    const double left_s = dt_s - used_s;
    if (block_ < def.blocks.size()) {
      const ActionBlock& block = def.blocks[block_];
      // Time the slowest joint still needs (constant-velocity motion).
      double need_s = 0.0;
      for (const JointTarget& t : block.targets)
        need_s = std::max(need_s, std::fabs(t.target_deg - joints_[static_cast<size_t>(t.joint)]) / t.speed_deg_s);
      const double timeout_left_s = library_.blockTimeout_s() - blockElapsed_s_;
      const double step_s = std::min({need_s, left_s, std::max(0.0, timeout_left_s)});
      for (const JointTarget& t : block.targets) {
        double& q = joints_[static_cast<size_t>(t.joint)];
        const double diff = t.target_deg - q;
        const double move = t.speed_deg_s * step_s;
        q = std::fabs(diff) <= move ? t.target_deg : q + std::copysign(move, diff);
      }
      used_s += step_s;
      blockElapsed_s_ += step_s;
      actionElapsed_s_ += step_s;
      const bool arrived = need_s <= step_s;
      const bool expired = !arrived && blockElapsed_s_ >= library_.blockTimeout_s();
      if (arrived || expired) {
        if (arrived && block.drumContact) report.drumContactsAfter_s.push_back(used_s);
        timedOut_ = timedOut_ || expired;
        ++block_;
        blockElapsed_s_ = 0.0;
      } else {
        break;  // the interval is used up inside this block
      }
    } else {
      // All blocks done: wait out the minimum duration.
      const double wait_s = std::max(0.0, def.minDuration_s - actionElapsed_s_);
      const double step_s = std::min(wait_s, left_s);
      used_s += step_s;
      actionElapsed_s_ += step_s;
      if (step_s < wait_s) break;
      report.finished = current_;
      report.finishedAfter_s = used_s;
      report.timedOut = timedOut_;
      current_.reset();
      actionElapsed_s_ = 0.0;
    }
  }
  return report;
}

}  // namespace eiha::devices
