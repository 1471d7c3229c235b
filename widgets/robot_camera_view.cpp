#include "widgets/robot_camera_view.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QToolButton>

#include <algorithm>

namespace eiha::widgets {

namespace {
constexpr int kGrid = 8;
}

RobotCameraView::RobotCameraView(QWidget* parent) : ImageView(parent), gridToggle_(new QToolButton(this)) {
  setObjectName(QStringLiteral("robotCameraView"));
  setPlaceholderText(tr("robot camera: waiting for images"));
  gridToggle_->setObjectName(QStringLiteral("gridToggle"));
  gridToggle_->setText(tr("8x8 grid"));
  gridToggle_->setToolTip(tr("Show the 8 x 8 intensity grid the engine sees"));
  gridToggle_->setCheckable(true);
  gridToggle_->setChecked(gridVisible_);
  gridToggle_->setAutoRaise(true);
  connect(gridToggle_, &QToolButton::toggled, this, &RobotCameraView::setGridVisible);
}

void RobotCameraView::setFaceBox(std::optional<QRectF> box) {
  faceBox_ = box;
  update();
}

void RobotCameraView::setFaceDetected(std::optional<bool> detected) {
  if (detected == faceDetected_) return;
  faceDetected_ = detected;
  // Only the line of text at the frame's top left (explore scrubbing sets it on every position).
  const QRectF frame = shownFrame();
  QFont bold = font();
  bold.setBold(true);
  update(QRectF(frame.left(), frame.top(), frame.width(), QFontMetricsF(bold).height() + 8).toAlignedRect());
}

void RobotCameraView::setGridCells(std::vector<double> intensities) {
  if (intensities.size() != static_cast<size_t>(kGrid * kGrid)) intensities.clear();
  if (intensities == gridCells_) return;
  const bool hadInset = !gridCells_.empty();
  gridCells_ = std::move(intensities);
  if (!gridVisible_ || (!hadInset && gridCells_.empty())) return;
  update(insetRect().adjusted(-2, -2, 2, 2).toAlignedRect());  // only the inset
}

QRectF RobotCameraView::shownFrame() const {
  return ImageView::imageToWidget().mapRect(
      QRectF(QPointF(0, 0), QSizeF(hasImage() ? image().size() : QSize(320, 240))));
}

QRectF RobotCameraView::insetRect() const {
  const QRectF frame = shownFrame();
  const double cell = std::clamp(frame.width() / 40.0, 4.0, 10.0);
  return QRectF(frame.left() + 6, frame.bottom() - kGrid * cell - 6, kGrid * cell, kGrid * cell);
}

void RobotCameraView::setGridVisible(bool visible) {
  if (visible == gridVisible_) return;
  gridVisible_ = visible;
  gridToggle_->setChecked(visible);
  update();
  emit gridVisibleChanged(visible);
}

void RobotCameraView::resizeEvent(QResizeEvent* event) {
  ImageView::resizeEvent(event);
  gridToggle_->adjustSize();
  gridToggle_->move(width() - gridToggle_->width() - 4, 4);
}

void RobotCameraView::paintOverlay(QPainter& painter, const QTransform& imageToWidget) {
  const QRectF frame = shownFrame();  // imageToWidget's image rectangle
  if (gridVisible_) {
    painter.setPen(QPen(QColor(255, 255, 255, 90), 1.0));
    for (int i = 1; i < kGrid; ++i) {
      const double x = frame.left() + frame.width() * i / kGrid;
      const double y = frame.top() + frame.height() * i / kGrid;
      painter.drawLine(QPointF(x, frame.top()), QPointF(x, frame.bottom()));
      painter.drawLine(QPointF(frame.left(), y), QPointF(frame.right(), y));
    }
    if (!gridCells_.empty()) {
      // Inset mosaic: what the engine's image_00..image_63 variables hold.
      const QRectF inset = insetRect();
      const double cell = inset.width() / kGrid;
      const QPointF origin = inset.topLeft();
      painter.setPen(Qt::NoPen);
      for (int row = 0; row < kGrid; ++row)
        for (int column = 0; column < kGrid; ++column) {
          const int level = std::clamp(static_cast<int>(gridCells_[static_cast<size_t>(row * kGrid + column)]), 0, 255);
          painter.fillRect(QRectF(origin.x() + column * cell, origin.y() + row * cell, cell, cell),
                           QColor(level, level, level));
        }
      painter.setPen(QPen(QColor(255, 255, 255, 200), 1.0));
      painter.setBrush(Qt::NoBrush);
      painter.drawRect(QRectF(origin, QSizeF(kGrid * cell, kGrid * cell)));
    }
  }
  QFont font = painter.font();
  font.setBold(true);
  painter.setFont(font);
  if (faceBox_) {
    const QRectF box = imageToWidget.mapRect(*faceBox_);
    painter.setPen(QPen(QColor(0x3c, 0xe0, 0x5a), 2.5));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(box);
    painter.drawText(box.topLeft() + QPointF(2, -4), tr("face"));
  } else if (hasImage() && faceDetected_ == true) {
    painter.setPen(QColor(0x3c, 0xe0, 0x5a));
    painter.drawText(frame.adjusted(6, 4, -6, -4), Qt::AlignLeft | Qt::AlignTop, tr("recorded: face_detected = 1"));
  } else if (hasImage()) {
    painter.setPen(QColor(0xff, 0xb0, 0x40));
    painter.drawText(frame.adjusted(6, 4, -6, -4), Qt::AlignLeft | Qt::AlignTop,
                     faceDetected_ == false ? tr("recorded: face_detected = 0") : tr("no face"));
  }
}

}  // namespace eiha::widgets
