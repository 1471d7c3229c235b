#include "widgets/robot_camera_view.h"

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
  faceDetected_ = detected;
  update();
}

void RobotCameraView::setGridCells(std::vector<double> intensities) {
  if (intensities.size() != static_cast<size_t>(kGrid * kGrid)) intensities.clear();
  gridCells_ = std::move(intensities);
  update();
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
  const QRectF frame =
      imageToWidget.mapRect(QRectF(QPointF(0, 0), QSizeF(hasImage() ? image().size() : QSize(320, 240))));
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
      const double cell = std::clamp(frame.width() / 40.0, 4.0, 10.0);
      const QPointF origin(frame.left() + 6, frame.bottom() - kGrid * cell - 6);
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
