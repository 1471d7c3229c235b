#pragma once

#include <vector>

#include <opencv2/core/types.hpp>

namespace eiha::devices {

/// Pixel position of a Pupil normalised gaze point in a scene image of `size`:
/// norm_pos has its origin at the BOTTOM-left, so x_px = x * width and
/// y_px = (1 - y) * height (origin top-left, as OpenCV's boxes).
cv::Point2d gazeToPixel(double normX, double normY, cv::Size size);

/// The paper's visual attention: 1 when the gaze point falls inside one of the
/// detected face boxes (the robot's face in the scene camera), else 0.
/// A box contains its top-left edge and excludes its bottom-right edge.
/// Pure function, thread safe.
bool gazeOnFace(double normX, double normY, cv::Size sceneSize, const std::vector<cv::Rect>& faces);

}  // namespace eiha::devices
