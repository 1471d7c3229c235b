#pragma once

#include <optional>

#include "widgets/image_view.h"

namespace eiha::widgets {

/// The eye tracker's scene camera (or the simulation's scene): the image,
/// the partner's gaze point and the robot's face box, which lights up when
/// the gaze is on the robot (visual attention). GUI thread only.
class SceneView : public ImageView {
  Q_OBJECT
 public:
  explicit SceneView(QWidget* parent = nullptr);

  /// Gaze point in image pixels, or nullopt when there is no gaze sample (lost, blink).
  void setGazePoint(std::optional<QPointF> point);
  std::optional<QPointF> gazePoint() const { return gaze_; }
  /// The robot's face box in image pixels, or nullopt when it is not found.
  void setRobotFaceBox(std::optional<QRectF> box);
  std::optional<QRectF> robotFaceBox() const { return robotFace_; }
  /// Whether the engine counts the gaze as on the robot (attention = 1).
  void setAttention(bool attending);
  bool attention() const { return attention_; }

 protected:
  void paintOverlay(QPainter& painter, const QTransform& imageToWidget) override;

 private:
  std::optional<QPointF> gaze_;
  std::optional<QRectF> robotFace_;
  bool attention_ = false;
};

}  // namespace eiha::widgets
