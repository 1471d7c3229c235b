#include "devices/gaze_attention.h"

namespace eiha::devices {

cv::Point2d gazeToPixel(double normX, double normY, cv::Size size) {
  return {normX * size.width, (1.0 - normY) * size.height};
}

bool gazeOnFace(double normX, double normY, cv::Size sceneSize, const std::vector<cv::Rect>& faces) {
  const cv::Point2d gaze = gazeToPixel(normX, normY, sceneSize);
  for (const auto& box : faces) {
    if (gaze.x >= box.x && gaze.x < box.x + box.width && gaze.y >= box.y && gaze.y < box.y + box.height) return true;
  }
  return false;
}

}  // namespace eiha::devices
