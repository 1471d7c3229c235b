#include "widgets/image_view.h"

#include <QPainter>

namespace eiha::widgets {

ImageView::ImageView(QWidget* parent) : QWidget(parent), placeholder_(tr("no image")) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ImageView::setImage(const QImage& image) {
  image_ = image;
  update();
}

void ImageView::setNominalImageSize(QSize size) {
  if (size.isValid()) nominalSize_ = size;
  update();
}

void ImageView::setPlaceholderText(const QString& text) {
  placeholder_ = text;
  update();
}

QTransform ImageView::imageToWidget() const {
  const QSize source = imageSize();
  if (source.isEmpty() || width() <= 0 || height() <= 0) return {};
  const double scale = std::min(width() / double(source.width()), height() / double(source.height()));
  const double dx = (width() - scale * source.width()) / 2.0;
  const double dy = (height() - scale * source.height()) / 2.0;
  return QTransform(scale, 0, 0, scale, dx, dy);
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(0x20, 0x22, 0x25));
  const QTransform transform = imageToWidget();
  const QRectF target = transform.mapRect(QRectF(QPointF(0, 0), QSizeF(imageSize())));
  if (hasImage()) {
    // Scaled once per image and size: an overlay change (explore scrubbing) only blits it.
    const qreal ratio = devicePixelRatioF();
    const QSize scaledSize = (target.size() * ratio).toSize();
    if (scaledKey_ != image_.cacheKey() || scaled_.size() != scaledSize) {
      scaled_ = image_.scaled(scaledSize, Qt::IgnoreAspectRatio,
                              image_.width() < target.width() ? Qt::SmoothTransformation : Qt::FastTransformation);
      scaled_.setDevicePixelRatio(ratio);
      scaledKey_ = image_.cacheKey();
    }
    painter.drawImage(target.topLeft(), scaled_);
  } else {
    painter.fillRect(target, QColor(0x30, 0x33, 0x37));
    painter.setPen(QColor(0xa0, 0xa0, 0xa0));
    painter.drawText(target, Qt::AlignCenter, placeholder_);
  }
  painter.setRenderHint(QPainter::Antialiasing);
  paintOverlay(painter, transform);
}

void ImageView::paintOverlay(QPainter&, const QTransform&) {}

}  // namespace eiha::widgets
