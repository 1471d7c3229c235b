#include "widgets/robot_pose_view.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <array>
#include <cmath>

namespace eiha::widgets {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Joint indices in the layout's joint order.
constexpr int kNeckPitch = 0, kNeckRoll = 1, kNeckYaw = 2, kEyesTilt = 3, kEyesVersion = 4;
constexpr int kLeftArm = 6, kLeftHand = 13, kRightArm = 22, kRightHand = 29;
// Body proportions in model units (1 = shoulder half-width).
constexpr double kShoulderHalfWidth = 1.0;
constexpr double kUpperArm = 1.25;
constexpr double kForearm = 1.15;

using Vec3 = std::array<double, 3>;

// Rotation of v about the x axis (pointing to the viewer's right) by a (rad), taking -y toward +z (forward).
Vec3 rotateX(const Vec3& v, double a) {
  return {v[0], v[1] * std::cos(a) + v[2] * std::sin(a), -v[1] * std::sin(a) + v[2] * std::cos(a)};
}
// Rotation about the z axis (pointing to the viewer) by a (rad).
Vec3 rotateZ(const Vec3& v, double a) {
  return {v[0] * std::cos(a) - v[1] * std::sin(a), v[0] * std::sin(a) + v[1] * std::cos(a), v[2]};
}
}  // namespace

RobotPoseView::RobotPoseView(QWidget* parent) : QWidget(parent), joints_(kJointCount, 0.0) {
  setObjectName(QStringLiteral("robotPoseView"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  // iCub rest: elbows slightly bent, arms a little away from the body.
  joints_[kLeftArm + 1] = joints_[kRightArm + 1] = 15.0;
  joints_[kLeftArm + 3] = joints_[kRightArm + 3] = 20.0;
}

void RobotPoseView::setJointAngles(const std::vector<double>& degrees) {
  if (degrees.size() != static_cast<size_t>(kJointCount)) return;
  joints_ = degrees;
  update();
}

void RobotPoseView::setActionName(const QString& name) {
  action_ = name;
  update();
}

double RobotPoseView::scale() const { return std::min(width() / 7.0, (height() - 28) / 7.5); }

QPointF RobotPoseView::origin() const {
  // The point between the shoulders.
  return QPointF(width() / 2.0, 28 + 3.3 * scale());
}

RobotPoseView::ArmPoints RobotPoseView::armPoints(int side) const {
  // side 0 = the robot's left arm (drawn on the viewer's right, +x), 1 = right arm (-x).
  const int base = side == 0 ? kLeftArm : kRightArm;
  const double outward = side == 0 ? 1.0 : -1.0;
  const double pitch = -joints_[base + 0] * kDeg;  // iCub: negative shoulder pitch raises the arm forward
  const double roll = joints_[base + 1] * kDeg;    // abduction, away from the body
  const double yaw = joints_[base + 2] * kDeg;
  const double elbow = joints_[base + 3] * kDeg;  // flexion

  // Arm hanging: along u = -y, elbow flexion toward f = +z (forward); shoulder
  // yaw turns the flexion direction about the upper arm.
  const Vec3 u{0.0, -1.0, 0.0};
  const Vec3 f{-outward * std::sin(yaw), 0.0, std::cos(yaw)};
  Vec3 forearmLocal{u[0] * std::cos(elbow) + f[0] * std::sin(elbow), u[1] * std::cos(elbow) + f[1] * std::sin(elbow),
                    u[2] * std::cos(elbow) + f[2] * std::sin(elbow)};
  auto place = [&](const Vec3& v) { return rotateX(rotateZ(v, outward * roll), pitch); };
  const Vec3 upper = place(u);
  const Vec3 fore = place(forearmLocal);

  const double s = scale();
  const QPointF o = origin();
  ArmPoints points;
  points.shoulder = o + QPointF(outward * kShoulderHalfWidth * s, 0.0);
  points.elbow = points.shoulder + QPointF(upper[0] * kUpperArm * s, -upper[1] * kUpperArm * s);
  points.wrist = points.elbow + QPointF(fore[0] * kForearm * s, -fore[1] * kForearm * s);
  points.forearmDepth = fore[2];
  return points;
}

QPointF RobotPoseView::handPosition(int side) const { return armPoints(side).wrist; }

void RobotPoseView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), palette().base());
  const double s = scale();
  const QPointF o = origin();
  const QColor shell(0xf2, 0xf2, 0xf0);
  const QColor outline(0x50, 0x55, 0x5c);
  const QColor limb(0x8a, 0x93, 0x9e);

  // Action name.
  QFont title = font();
  title.setBold(true);
  title.setPointSizeF(title.pointSizeF() * 1.15);
  painter.setFont(title);
  painter.setPen(palette().color(QPalette::Text));
  painter.drawText(QRectF(0, 2, width(), 24), Qt::AlignCenter, action_.isEmpty() ? tr("(no action)") : action_);

  // The toy drum in front of the robot's right side (viewer's left).
  const QRectF drum(o.x() - 2.6 * s, o.y() + 2.9 * s, 1.3 * s, 0.8 * s);
  painter.setPen(QPen(outline, 1.2));
  painter.setBrush(QColor(0xf5, 0xc0, 0x6a));
  painter.drawRect(drum.adjusted(0, 0.15 * s, 0, 0));
  painter.setBrush(QColor(0xfa, 0xe6, 0xc0));
  painter.drawEllipse(QRectF(drum.left(), drum.top(), drum.width(), 0.3 * s));

  // Torso and hips.
  QPainterPath torso;
  torso.moveTo(o + QPointF(-1.05 * s, -0.05 * s));
  torso.lineTo(o + QPointF(1.05 * s, -0.05 * s));
  torso.lineTo(o + QPointF(0.7 * s, 2.4 * s));
  torso.lineTo(o + QPointF(-0.7 * s, 2.4 * s));
  torso.closeSubpath();
  painter.setPen(QPen(outline, 1.5));
  painter.setBrush(shell);
  painter.drawPath(torso);
  painter.drawRoundedRect(QRectF(o.x() - 0.8 * s, o.y() + 2.4 * s, 1.6 * s, 0.5 * s), 0.15 * s, 0.15 * s);

  // Arms: a forearm pointing to the viewer is drawn over the body, one pointing away behind it.
  auto drawArm = [&](int side) {
    const ArmPoints arm = armPoints(side);
    const int hand = side == 0 ? kLeftHand : kRightHand;
    double closure = 0.0;  // mean finger flexion 0..1
    for (int j = 2; j < 9; ++j) closure += joints_[hand + j] / (j % 2 == 1 ? 180.0 : 90.0);
    closure = std::clamp(closure / 7.0, 0.0, 1.0);
    painter.setPen(QPen(limb, 0.34 * s, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawLine(arm.shoulder, arm.elbow);
    painter.setPen(QPen(arm.forearmDepth > 0.3 ? limb.darker(115) : limb, 0.3 * s, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(arm.elbow, arm.wrist);
    painter.setPen(QPen(outline, 1.2));
    painter.setBrush(shell);
    painter.drawEllipse(arm.shoulder, 0.24 * s, 0.24 * s);
    painter.drawEllipse(arm.elbow, 0.15 * s, 0.15 * s);
    painter.setBrush(QColor::fromRgbF(0.95f - 0.35f * float(closure), 0.85f - 0.3f * float(closure), 0.75f));
    painter.drawEllipse(arm.wrist, 0.22 * s, 0.22 * s);
  };
  const ArmPoints left = armPoints(0), right = armPoints(1);
  auto drawHead = [&]() {
    const double roll = joints_[kNeckRoll] * kDeg;
    const double pitch = joints_[kNeckPitch] * kDeg;
    const double yaw = joints_[kNeckYaw] * kDeg;
    painter.save();
    painter.translate(o + QPointF(0, -0.15 * s));
    painter.rotate(-roll / kDeg * 0.6);
    painter.setPen(QPen(outline, 1.5));
    painter.setBrush(limb);
    painter.drawRect(QRectF(-0.18 * s, -0.45 * s, 0.36 * s, 0.5 * s));  // neck
    const QPointF centre(0, -1.25 * s);
    painter.setBrush(shell);
    painter.drawEllipse(centre, 0.85 * s, 0.9 * s);
    // Face features move with yaw (sideways) and pitch (up / down).
    const QPointF face = centre + QPointF(-std::sin(yaw) * 0.45 * s, -std::sin(pitch) * 0.4 * s);
    const double eyeShiftX = -std::sin(joints_[kEyesVersion] * kDeg) * 0.12 * s;
    const double eyeShiftY = -std::sin(joints_[kEyesTilt] * kDeg) * 0.1 * s;
    for (double dx : {-0.32, 0.32}) {
      const QPointF eye = face + QPointF(dx * s, -0.1 * s);
      painter.setBrush(Qt::white);
      painter.drawEllipse(eye, 0.2 * s, 0.17 * s);
      painter.setBrush(QColor(0x30, 0x30, 0x30));
      painter.drawEllipse(eye + QPointF(eyeShiftX, eyeShiftY), 0.08 * s, 0.08 * s);
    }
    painter.setPen(QPen(QColor(0xd0, 0x40, 0x60), 0.06 * s, Qt::SolidLine, Qt::RoundCap));
    painter.setBrush(Qt::NoBrush);
    painter.drawArc(QRectF(face.x() - 0.25 * s, face.y() + 0.15 * s, 0.5 * s, 0.3 * s), 200 * 16, 140 * 16);
    painter.restore();
  };
  // Back-pointing forearms first, then the head, then forward-pointing ones (hide-face covers the face).
  if (left.forearmDepth <= 0.3) drawArm(0);
  if (right.forearmDepth <= 0.3) drawArm(1);
  drawHead();
  if (left.forearmDepth > 0.3) drawArm(0);
  if (right.forearmDepth > 0.3) drawArm(1);
}

}  // namespace eiha::widgets
