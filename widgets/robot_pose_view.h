#pragma once

#include <vector>

#include <QString>
#include <QWidget>

namespace eiha::widgets {

/// A front-view 2-D drawing of the iCub from its 38 joint angles (degrees, in
/// the sensor layout's joint order: head 3, eyes 3, left arm 7, left hand 9,
/// right arm 7, right hand 9) with the name of the current action. The arms
/// follow shoulder pitch / roll / yaw and elbow through a small forward
/// kinematic model projected onto the frontal plane; the head follows neck
/// pitch / roll / yaw and the eyes version and tilt. As seen by the partner:
/// the robot's right arm is on the left of the drawing. GUI thread only.
class RobotPoseView : public QWidget {
  Q_OBJECT
 public:
  static constexpr int kJointCount = 38;

  explicit RobotPoseView(QWidget* parent = nullptr);

  /// Joint angles in degrees; any other size than 38 is ignored (pose unchanged).
  void setJointAngles(const std::vector<double>& degrees);
  const std::vector<double>& jointAngles() const { return joints_; }
  /// The action the robot is executing, by name ("hide-face").
  void setActionName(const QString& name);
  const QString& actionName() const { return action_; }

  /// Where the given hand (0 = the robot's left, 1 = right) is drawn, in
  /// widget coordinates, for the current pose and size (also used by tests).
  QPointF handPosition(int side) const;
  QSize sizeHint() const override { return {240, 260}; }
  QSize minimumSizeHint() const override { return {140, 160}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct ArmPoints {
    QPointF shoulder, elbow, wrist;
    double forearmDepth;  ///< > 0 when the forearm points toward the viewer
  };
  ArmPoints armPoints(int side) const;
  double scale() const;
  QPointF origin() const;

  std::vector<double> joints_;
  QString action_;
};

}  // namespace eiha::widgets
