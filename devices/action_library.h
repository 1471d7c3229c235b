#pragma once

#include <array>
#include <string>
#include <vector>

#include <QByteArray>
#include <QString>

#include "core/action_repertoire.h"
#include "core/sensor_layout.h"

namespace eiha::devices {

/// One joint's goal within a block: move joint `joint` (0..37, SensorLayout
/// joint order) to `target_deg` at `speed_deg_s`.
struct JointTarget {
  int joint = 0;
  double target_deg = 0.0;
  double speed_deg_s = 30.0;
};

/// A group of joint targets moved together; the next block starts when every
/// joint of this one has arrived (or the block timed out).
struct ActionBlock {
  std::vector<JointTarget> targets;
  bool drumContact = false;  ///< the hand hits the toy drum when this block completes
};

/// One action: its blocks, and a minimum duration (the no-op has no blocks and only a duration).
struct ActionDefinition {
  eiha::core::ActionId action = eiha::core::ActionId::NoOp;
  std::vector<ActionBlock> blocks;
  double minDuration_s = 0.0;
};

/// The 11 actions' joint targets and speeds, read from resources/actions.json
/// (compiled in as ":/eiha/actions.json"; format in docs/simulation.md).
/// Immutable after loading; thread safe to read.
class ActionLibrary {
 public:
  /// Parses the JSON text; `origin` names it in error messages. Throws
  /// std::runtime_error naming the origin and the problem (unknown action or
  /// joint, missing action, target outside the joint's limits, speed <= 0).
  static ActionLibrary fromJson(const QByteArray& json, const std::string& origin);
  /// Loads a file or Qt resource path (default: the compiled-in actions.json).
  static ActionLibrary load(const QString& path = QStringLiteral(":/eiha/actions.json"));
  /// A robot timing profile: "icub" (actions.json: the original iCub's durations, the default)
  /// or "fast" (actions_fast.json: about 2-3x quicker moves). Throws std::runtime_error for another name.
  static ActionLibrary loadProfile(const std::string& profile);
  static std::vector<std::string> profileNames() { return {"icub", "fast"}; }

  const ActionDefinition& definition(eiha::core::ActionId action) const {
    return actions_[static_cast<size_t>(eiha::core::ActionRepertoire::index(action))];
  }
  /// The rest pose (degrees, 38 joints), where the robot starts.
  const std::vector<double>& restPose_deg() const { return restPose_; }
  /// Block timeout in seconds (the original: 5 s).
  double blockTimeout_s() const { return blockTimeout_s_; }

 private:
  std::array<ActionDefinition, eiha::core::kActionCount> actions_{};
  std::vector<double> restPose_;
  double blockTimeout_s_ = 5.0;
};

}  // namespace eiha::devices
