#pragma once

#include <optional>
#include <vector>

#include "widgets/image_view.h"

class QToolButton;

namespace eiha::widgets {

/// The robot's eye camera: the image, the face box the detector found, and
/// (toggleable) the 8 x 8 sensor grid the engine sees, drawn as grid lines
/// over the image plus the 64 cell intensities as an inset mosaic. New cell
/// intensities or a new recorded face_detected repaint only the inset or the
/// line of text they change. GUI thread only.
class RobotCameraView : public ImageView {
  Q_OBJECT
 public:
  explicit RobotCameraView(QWidget* parent = nullptr);

  /// Detected face box in image pixels, or nullopt when no face is detected.
  void setFaceBox(std::optional<QRectF> box);
  std::optional<QRectF> faceBox() const { return faceBox_; }
  /// The engine's face_detected value for the image when its box is not
  /// known (recorded trials keep the value, not the box): true, false, or
  /// nullopt (unknown / missing). Only shown while there is no face box.
  void setFaceDetected(std::optional<bool> detected);
  std::optional<bool> faceDetected() const { return faceDetected_; }
  /// The 64 grid intensities (0..255, row-major, image_00 = top left); other sizes clear the inset.
  void setGridCells(std::vector<double> intensities);
  const std::vector<double>& gridCells() const { return gridCells_; }
  bool gridVisible() const { return gridVisible_; }
  /// The checkable button in the top-right corner that toggles the grid.
  QToolButton* gridToggle() const { return gridToggle_; }

 public slots:
  void setGridVisible(bool visible);

 signals:
  void gridVisibleChanged(bool visible);

 protected:
  void paintOverlay(QPainter& painter, const QTransform& imageToWidget) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// The image's place in the widget (the nominal 320 x 240 before the first image).
  QRectF shownFrame() const;
  /// The 8 x 8 inset mosaic's place (bottom left of the frame).
  QRectF insetRect() const;
  std::optional<QRectF> faceBox_;
  std::optional<bool> faceDetected_;
  std::vector<double> gridCells_;
  bool gridVisible_ = true;
  QToolButton* gridToggle_;
};

}  // namespace eiha::widgets
