#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "devices/sim/sim_geometry.h"
#include "devices/partner_model.h"

namespace eiha::devices {

/// Geometry of the eye tracker's scene view at one moment (pixels of a 640 x 480 image).
struct SceneGeometry {
  std::optional<cv::Rect> robotFaceBox;  ///< the robot's face as the partner's head camera sees it
  std::optional<cv::Point2d> gaze;       ///< the partner's gaze point; nullopt = no valid gaze
};

/// The partner's head-mounted scene camera (640 x 480, focal 554 px ~ 60 deg):
/// computes where the robot's face and the gaze point fall, and renders the
/// view (room, table, toy drum, e-drum, the robot drawn from its joint angles)
/// with the face box and the gaze point overlaid. Pure functions of their inputs.
class SimSceneCamera {
 public:
  static constexpr int kWidth = 640, kHeight = 480;
  static constexpr double kFocal_px = 554.0;

  /// Face box and gaze point; `gazeOffset_deg` is the tracker's angular error
  /// (yaw, pitch) added to the true gaze direction; `gazeValid` false = no sample.
  static SceneGeometry geometry(const PartnerState& partner, cv::Point2d gazeOffset_deg, bool gazeValid);
  /// The rendered view with overlays.
  static cv::Mat render(const std::vector<double>& joints_deg, const PartnerState& partner,
                        const SceneGeometry& geometry);
  /// The stage point the partner looks at for a gaze target.
  static Vec3 gazePoint(GazeTarget target);
};

}  // namespace eiha::devices
