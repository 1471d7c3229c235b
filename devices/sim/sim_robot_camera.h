#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "devices/partner_model.h"

namespace eiha::devices {

/// One rendered robot-eye camera frame and what the renderer knows about it.
struct RobotCameraFrame {
  cv::Mat bgr;                      ///< BGR 8-bit
  std::optional<cv::Rect> faceBox;  ///< where the partner's face was drawn (pixels), if in view
  double faceOcclusion = 0.0;       ///< fraction of the face covered by hands (robot's or partner's), 0..1
};

/// Renders the robot's left-eye camera: the room, the table with the e-drum,
/// the partner (a real face photograph, resources/media/messi5.jpg, composited
/// and warped by the head pose; hands over it while hiding) and the robot's
/// own forearms when they are in front of its eyes (hide-face). Any size with
/// the same field of view (focal length 340 px at 320 x 240).
/// Thread affinity: one thread at a time (keeps cached backgrounds).
class SimRobotCamera {
 public:
  /// Loads the face photograph from the compiled-in resources; throws std::runtime_error if missing.
  SimRobotCamera();
  /// Renders at width x height (4:3 recommended) with sensor noise from `noiseSeed`.
  RobotCameraFrame render(const std::vector<double>& joints_deg, const PartnerState& partner, int width, int height,
                          uint64_t noiseSeed, double noiseSd = 3.0);

 private:
  cv::Mat face_;  // head crop of the photograph, BGR
  cv::Mat background_;
  cv::Size backgroundSize_;
};

}  // namespace eiha::devices
