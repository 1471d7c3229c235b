#pragma once

#include <optional>
#include <vector>

namespace eiha::devices {

/// A point or direction in metres, in the stage frame: origin midway between
/// the robot's shoulders, x to the robot's left, y up, z forward (toward the partner).
struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }

/// A pixel position (may lie outside the image).
struct Pixel {
  double u = 0.0, v = 0.0;
};

/// The simulated stage of the paper's experiment: the iCub and the partner
/// about 1 m apart across a small table with the toy drum (robot's side) and
/// the e-drum (partner's side). All lengths in metres, angles in degrees.
/// Immutable constants; thread safe.
struct SimStage {
  static constexpr double kShoulderHalfWidth_m = 0.11;  ///< shoulder joint to the body midline
  static constexpr double kUpperArm_m = 0.15;           ///< iCub upper arm
  static constexpr double kForearm_m = 0.137;           ///< iCub forearm to the palm
  static constexpr Vec3 kRobotHeadCentre{0.0, 0.16, 0.02};
  static constexpr Vec3 kRobotLeftEye{0.034, 0.13, 0.06};  ///< the robot camera (left eye)
  static constexpr double kRobotHeadWidth_m = 0.14;
  static constexpr double kRobotHeadHeight_m = 0.16;
  static constexpr Vec3 kPartnerEyes{0.0, 0.15, 1.0};  ///< the partner's eyes (gaze tracker camera)
  static constexpr Vec3 kPartnerFaceCentre{0.0, 0.13, 1.02};
  static constexpr double kPartnerFaceWidth_m = 0.16;
  static constexpr double kTableHeight_m = -0.28;      ///< table top, relative to the shoulders
  static constexpr Vec3 kRobotChest{0.0, -0.05, 0.02};  ///< the robot's chest, 0.21 m below its face
  static constexpr Vec3 kToyDrum{-0.12, -0.26, 0.25};  ///< the robot's toy drum (under its right hand)
  static constexpr Vec3 kEDrum{0.10, -0.26, 0.72};     ///< the partner's e-drum
  static constexpr Vec3 kAwayPoint{0.9, 0.10, 0.55};   ///< where a bored partner looks (to the side)
};

/// Positions of the iCub's elbow and hand from its joint angles by a simplified
/// kinematic chain (shoulder pitch, roll, yaw, elbow flexion; wrist and fingers
/// ignored). `joints_deg` in SensorLayout joint order; `left` picks the arm.
/// Pure function.
struct ArmPoints {
  Vec3 shoulder, elbow, hand;
};
ArmPoints robotArm(const std::vector<double>& joints_deg, bool left);

/// Pinhole projection for the robot's left-eye camera looking along +z
/// (focal length in pixels, image size w x h). nullopt behind the camera.
std::optional<Pixel> projectRobotCamera(Vec3 point, double focal_px, int width, int height);

/// Projection for the partner's head-mounted scene camera at kPartnerEyes,
/// looking along -z, turned by the head's yaw (positive = to the partner's
/// left, i.e. toward +x) and pitch (positive = down). nullopt behind the camera.
std::optional<Pixel> projectSceneCamera(Vec3 point, double headYaw_deg, double headPitch_deg, double focal_px,
                                        int width, int height);

/// Yaw and pitch (degrees) of the direction from the partner's eyes to `point`
/// (same conventions as projectSceneCamera).
struct Angles {
  double yaw_deg = 0.0, pitch_deg = 0.0;
};
Angles partnerLookAngles(Vec3 point);

}  // namespace eiha::devices
