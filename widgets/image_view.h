#pragma once

#include <QImage>
#include <QSize>
#include <QTransform>
#include <QWidget>

namespace eiha::widgets {

/// Base of the camera views: paints an image scaled to fit (aspect kept,
/// centred, letterboxed) and lets subclasses draw overlays in image pixel
/// coordinates. Before the first image it shows a placeholder text and lays
/// overlays out on a nominal image size. The image is scaled once per image
/// and widget size (kept for repaints of the overlay alone). GUI thread only.
class ImageView : public QWidget {
  Q_OBJECT
 public:
  explicit ImageView(QWidget* parent = nullptr);

  /// Shows `image` (implicitly shared, no pixel copy). A null image clears the view.
  void setImage(const QImage& image);
  const QImage& image() const { return image_; }
  bool hasImage() const { return !image_.isNull(); }
  /// Image size assumed for overlays while no image is shown (pixels; default 320 x 240).
  void setNominalImageSize(QSize size);
  /// Text shown while there is no image.
  void setPlaceholderText(const QString& text);
  /// Maps image pixel coordinates to widget coordinates for the current size.
  QTransform imageToWidget() const;
  QSize sizeHint() const override { return {320, 240}; }
  QSize minimumSizeHint() const override { return {160, 120}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  /// Draws on top of the image; the painter is in widget coordinates.
  virtual void paintOverlay(QPainter& painter, const QTransform& imageToWidget);

 private:
  QSize imageSize() const { return hasImage() ? image_.size() : nominalSize_; }
  QImage image_;
  QImage scaled_;  // image_ at the size shown, device pixels
  qint64 scaledKey_ = 0;
  QSize nominalSize_{320, 240};
  QString placeholder_;
};

}  // namespace eiha::widgets
