#include "devices/sim/sim_geometry.h"

#include <cmath>

namespace eiha::devices {

namespace {
constexpr double kDeg = M_PI / 180.0;

// Rotation about z by r (arm abduction), then about x by p (shoulder pitch),
// in the side-local frame (x outward, y up, z forward).
Vec3 rollPitch(Vec3 v, double roll_deg, double pitch_deg) {
  const double r = roll_deg * kDeg, p = pitch_deg * kDeg;
  const Vec3 a{v.x * std::cos(r) - v.y * std::sin(r), v.x * std::sin(r) + v.y * std::cos(r), v.z};
  return {a.x, a.y * std::cos(p) - a.z * std::sin(p), a.y * std::sin(p) + a.z * std::cos(p)};
}
}  // namespace

ArmPoints robotArm(const std::vector<double>& joints_deg, bool left) {
  const size_t base = left ? 6 : 22;  // left_arm_0 / right_arm_0
  const double pitch = joints_deg[base], roll = joints_deg[base + 1], yaw = joints_deg[base + 2] * kDeg,
               elbow = joints_deg[base + 3] * kDeg;
  const Vec3 upper = rollPitch({0.0, -1.0, 0.0}, roll, pitch);
  // Forearm flexed forward by the elbow angle, turned inward about the upper arm by the yaw.
  const Vec3 fore0{-std::sin(elbow) * std::sin(yaw), -std::cos(elbow), std::sin(elbow) * std::cos(yaw)};
  const Vec3 fore = rollPitch(fore0, roll, pitch);
  const double side = left ? 1.0 : -1.0;  // x outward -> stage x
  auto toStage = [side](Vec3 v) { return Vec3{side * v.x, v.y, v.z}; };
  ArmPoints arm;
  arm.shoulder = {side * SimStage::kShoulderHalfWidth_m, 0.0, 0.0};
  arm.elbow = arm.shoulder + SimStage::kUpperArm_m * toStage(upper);
  arm.hand = arm.elbow + SimStage::kForearm_m * toStage(fore);
  return arm;
}

std::optional<Pixel> projectRobotCamera(Vec3 point, double focal_px, int width, int height) {
  const Vec3 d = point - SimStage::kRobotLeftEye;
  if (d.z <= 0.01) return std::nullopt;
  // Image x grows toward the robot's right (-x), image y downward.
  return Pixel{width / 2.0 - focal_px * d.x / d.z, height / 2.0 - focal_px * d.y / d.z};
}

std::optional<Pixel> projectSceneCamera(Vec3 point, double headYaw_deg, double headPitch_deg, double focal_px,
                                        int width, int height) {
  const Vec3 d = point - SimStage::kPartnerEyes;
  const double forward0 = -d.z;  // the partner looks along -z
  // Turn the view: yaw about y (toward +x), then pitch down.
  const double y = headYaw_deg * kDeg, p = headPitch_deg * kDeg;
  const double right0 = d.x;  // lateral offset toward +x
  const double fwd1 = forward0 * std::cos(y) + right0 * std::sin(y);
  const double lat1 = right0 * std::cos(y) - forward0 * std::sin(y);
  const double fwd2 = fwd1 * std::cos(p) - d.y * std::sin(p);
  const double up2 = d.y * std::cos(p) + fwd1 * std::sin(p);
  if (fwd2 <= 0.01) return std::nullopt;
  // Facing the robot, the robot's left (+x) appears on the partner's right: image x grows with +x.
  return Pixel{width / 2.0 + focal_px * lat1 / fwd2, height / 2.0 - focal_px * up2 / fwd2};
}

Angles partnerLookAngles(Vec3 point) {
  const Vec3 d = point - SimStage::kPartnerEyes;
  const double forward = -d.z;
  Angles a;
  a.yaw_deg = std::atan2(d.x, forward) / kDeg;
  a.pitch_deg = -std::atan2(d.y, std::hypot(forward, d.x)) / kDeg;
  return a;
}

}  // namespace eiha::devices
