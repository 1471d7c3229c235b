#include "core/sensor_layout.h"

#include <cstdio>
#include <stdexcept>

namespace eiha::core {

namespace {

struct PartJoint {
  const char* label;
  double lo;
  double hi;
};

// iCub joint limits in degrees (iCub manual: head 0-5, arm 0-15).
const PartJoint kHead[] = {{"neck pitch", -40, 30}, {"neck roll", -70, 60}, {"neck yaw", -55, 55}};
const PartJoint kEyes[] = {{"eyes tilt", -35, 15}, {"eyes version", -50, 50}, {"eyes vergence", 0, 90}};
const PartJoint kArm[] = {{"shoulder pitch", -95, 10}, {"shoulder roll", 0, 160.8}, {"shoulder yaw", -37, 80},
                          {"elbow", 15.5, 106},       {"wrist pronosupination", -60, 60},
                          {"wrist pitch", -80, 25},   {"wrist yaw", -20, 25}};
const PartJoint kHand[] = {{"hand finger adduction", 0, 60}, {"thumb opposition", 10, 90},
                           {"thumb proximal", 0, 90},        {"thumb distal", 0, 180},
                           {"index proximal", 0, 90},        {"index distal", 0, 180},
                           {"middle proximal", 0, 90},       {"middle distal", 0, 180},
                           {"ring and little fingers", 0, 270}};

std::vector<JointLimit> buildJointLimits() {
  struct Part {
    const char* prefix;
    const char* side;
    const PartJoint* joints;
    int count;
  };
  const Part parts[] = {{"head", "", kHead, 3},          {"eyes", "", kEyes, 3},
                        {"left_arm", "left ", kArm, 7},  {"left_hand", "left ", kHand, 9},
                        {"right_arm", "right ", kArm, 7}, {"right_hand", "right ", kHand, 9}};
  std::vector<JointLimit> limits;
  for (const Part& part : parts) {
    for (int i = 0; i < part.count; ++i) {
      limits.push_back({std::string(part.prefix) + "_" + std::to_string(i), std::string(part.side) + part.joints[i].label,
                        part.joints[i].lo, part.joints[i].hi});
    }
  }
  return limits;
}

std::string groupOf(const std::string& jointName) { return jointName.substr(0, jointName.rfind('_')); }

}  // namespace

const std::vector<JointLimit>& icubJointLimits() {
  static const std::vector<JointLimit> limits = buildJointLimits();
  return limits;
}

SensorLayout::SensorLayout(std::vector<SensorVariable> variables) : variables_(std::move(variables)) {}

SensorLayout SensorLayout::paperDefault(bool withActionAndReward, int bins) {
  std::vector<SensorVariable> v;
  v.reserve(109);
  for (int i = 0; i < kImageCells; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "image_%02d", i);
    v.push_back({name, "image", 0.0, 255.0, bins});
  }
  for (const JointLimit& joint : icubJointLimits()) v.push_back({joint.name, groupOf(joint.name), joint.lo_deg, joint.hi_deg, bins});
  v.push_back({"face_detected", "perception", 0.0, 1.0, bins});
  v.push_back({"beat_detected", "perception", 0.0, 1.0, bins});
  v.push_back({"attention", "perception", 0.0, 1.0, bins});
  v.push_back({"drum_score", "engagement", -1.0, 1.0, bins});
  v.push_back({"hide_score", "engagement", 0.0, 1.0, bins});
  if (withActionAndReward) {
    v.push_back({"action", "internal", 0.0, 10.0, bins});
    v.push_back({"reward", "internal", -1.0, 3.0, bins});
  }
  return SensorLayout(std::move(v));
}

std::optional<size_t> SensorLayout::indexOf(std::string_view name) const {
  for (size_t i = 0; i < variables_.size(); ++i)
    if (variables_[i].name == name) return i;
  return std::nullopt;
}

size_t SensorLayout::require(std::string_view name) const {
  if (auto i = indexOf(name)) return *i;
  throw std::out_of_range("sensor layout has no variable '" + std::string(name) + "'");
}

}  // namespace eiha::core
