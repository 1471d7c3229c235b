#include "widgets/video_player_view.h"

#include <QPainter>

#include <algorithm>

#include "widgets/coding_timeline.h"

namespace eiha::widgets {

VideoPlayerView::VideoPlayerView(QWidget* parent) : ImageView(parent) { setPlaceholderText(tr("no video")); }

void VideoPlayerView::setVideo(std::shared_ptr<VideoFrameSource> source, std::vector<int64_t> frameTimes_ms,
                               const QString& name, int64_t offset_ms) {
  source_ = std::move(source);
  frameTimes_ms_ = std::move(frameTimes_ms);
  name_ = name;
  offset_ms_ = offset_ms;
  shown_.reset();
  setImage({});
}

void VideoPlayerView::clearVideo() {
  source_.reset();
  frameTimes_ms_.clear();
  shown_.reset();
  setImage({});
}

void VideoPlayerView::setOffset(int64_t offset_ms) {
  offset_ms_ = offset_ms;
  shown_.reset();
}

std::vector<int64_t> VideoPlayerView::trialFrameTimes() const {
  std::vector<int64_t> times(frameTimes_ms_);
  for (int64_t& t : times) t += offset_ms_;
  return times;
}

std::optional<int64_t> VideoPlayerView::frameAt(int64_t t_ms) const {
  if (!source_ || frameTimes_ms_.empty()) return std::nullopt;
  const auto it = std::upper_bound(frameTimes_ms_.begin(), frameTimes_ms_.end(), t_ms - offset_ms_);
  if (it == frameTimes_ms_.begin()) return std::nullopt;
  return static_cast<int64_t>(it - frameTimes_ms_.begin()) - 1;
}

void VideoPlayerView::showTime(int64_t t_ms) {
  const std::optional<int64_t> index = frameAt(t_ms);
  if (index == shown_) return;
  shown_ = index;
  setImage(index ? source_->frame(*index) : QImage());
}

void VideoPlayerView::paintOverlay(QPainter& painter, const QTransform&) {
  if (!source_) return;
  const QString caption = shown_ ? tr("%1   %2   frame %3 / %4")
                                       .arg(name_, formatTime_ms(frameTime(*shown_)))
                                       .arg(*shown_)
                                       .arg(frameCount() - 1)
                                 : tr("%1   before the first frame").arg(name_);
  QFont font = painter.font();
  font.setBold(true);
  painter.setFont(font);
  const QRectF box(4, 4, painter.fontMetrics().horizontalAdvance(caption) + 12, painter.fontMetrics().height() + 6);
  painter.fillRect(box, QColor(0, 0, 0, 160));
  painter.setPen(Qt::white);
  painter.drawText(box, Qt::AlignCenter, caption);
}

}  // namespace eiha::widgets
