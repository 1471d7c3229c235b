#include "widgets/scene_view.h"

#include <QPainter>

namespace eiha::widgets {

namespace {
const QColor kAttending(0x3c, 0xe0, 0x5a);
const QColor kNotAttending(0xc8, 0xc8, 0xc8);
const QColor kGaze(0xff, 0x40, 0x40);
}  // namespace

SceneView::SceneView(QWidget* parent) : ImageView(parent) {
  setObjectName(QStringLiteral("sceneView"));
  setPlaceholderText(tr("scene camera: waiting for images"));
}

void SceneView::setGazePoint(std::optional<QPointF> point) {
  gaze_ = point;
  update();
}

void SceneView::setRobotFaceBox(std::optional<QRectF> box) {
  robotFace_ = box;
  update();
}

void SceneView::setAttention(bool attending) {
  attention_ = attending;
  update();
}

void SceneView::paintOverlay(QPainter& painter, const QTransform& imageToWidget) {
  QFont font = painter.font();
  font.setBold(true);
  painter.setFont(font);
  if (robotFace_) {
    const QRectF box = imageToWidget.mapRect(*robotFace_);
    if (attention_) {
      painter.fillRect(box, QColor(kAttending.red(), kAttending.green(), kAttending.blue(), 60));
      painter.setPen(QPen(kAttending, 3.0));
    } else {
      painter.setPen(QPen(kNotAttending, 1.5, Qt::DashLine));
    }
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(box);
    painter.drawText(box.topLeft() + QPointF(2, -4), attention_ ? tr("robot face - attention") : tr("robot face"));
  }
  if (gaze_) {
    const QPointF centre = imageToWidget.map(*gaze_);
    const QColor colour = attention_ ? kAttending : kGaze;
    painter.setPen(QPen(Qt::black, 4.0));
    painter.drawEllipse(centre, 9, 9);
    painter.setPen(QPen(colour, 2.5));
    painter.drawEllipse(centre, 9, 9);
    painter.drawLine(centre + QPointF(-15, 0), centre + QPointF(-5, 0));
    painter.drawLine(centre + QPointF(5, 0), centre + QPointF(15, 0));
    painter.drawLine(centre + QPointF(0, -15), centre + QPointF(0, -5));
    painter.drawLine(centre + QPointF(0, 5), centre + QPointF(0, 15));
  }
  const QString state = attention_ ? tr("attention: on robot") : tr("attention: elsewhere");
  const QRectF label(6, 6, 180, 20);
  painter.fillRect(label, QColor(0, 0, 0, 140));
  painter.setPen(attention_ ? kAttending : kNotAttending);
  painter.drawText(label.adjusted(6, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, state);
}

}  // namespace eiha::widgets
