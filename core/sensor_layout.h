#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace eiha::core {

/// One sensorimotor variable: its name, the group it belongs to (image, head,
/// eyes, left_arm, left_hand, right_arm, right_hand, perception, engagement,
/// internal), its value range [lo, hi] in the variable's own unit (intensity
/// 0..255, joint angle in degrees, 0..1 flags, score) and its number of bins.
struct SensorVariable {
  std::string name;
  std::string group;
  double lo = 0.0;
  double hi = 1.0;
  int bins = 8;
};

/// The ordered list of variables that make up one sensorimotor frame.
///
/// The default is the paper's Table 1 (107 variables): image_00..image_63,
/// head_0..2, eyes_0..2, left_arm_0..6, left_hand_0..8, right_arm_0..6,
/// right_hand_0..8, face_detected, beat_detected, attention, drum_score,
/// hide_score. The original implementation also fed the action and the reward
/// back as variables; `withActionAndReward` appends `action` and `reward`.
class SensorLayout {
 public:
  static constexpr int kImageCells = 64;  ///< 8x8 intensity image
  static constexpr int kJoints = 38;      ///< head 3, eyes 3, arms 2x7, hands 2x9

  /// The paper's Table 1 layout (107 variables), optionally with action and reward;
  /// every variable has `bins` equal-width bins (the paper: 8; the original's runs: 5).
  static SensorLayout paperDefault(bool withActionAndReward = false, int bins = 8);

  explicit SensorLayout(std::vector<SensorVariable> variables = {});

  size_t size() const { return variables_.size(); }
  const SensorVariable& operator[](size_t index) const { return variables_[index]; }
  const std::vector<SensorVariable>& variables() const { return variables_; }
  /// Index of the variable called `name`, or nullopt.
  std::optional<size_t> indexOf(std::string_view name) const;
  /// Index of `name`; throws std::out_of_range naming the variable when absent.
  size_t require(std::string_view name) const;

  /// Index of the first joint variable (head_0); joints are contiguous, 38 of them.
  size_t firstJoint() const { return require("head_0"); }

 private:
  std::vector<SensorVariable> variables_;
};

/// iCub joint names and limits (degrees), in encoder order head(3), eyes(3),
/// left arm(7), left hand(9), right arm(7), right hand(9).
struct JointLimit {
  std::string name;   ///< layout name, e.g. "right_arm_3"
  std::string label;  ///< anatomical label, e.g. "right elbow"
  double lo_deg;
  double hi_deg;
};
const std::vector<JointLimit>& icubJointLimits();

}  // namespace eiha::core
