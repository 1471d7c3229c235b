#include "app/workbench/code_video_source.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace eiha::app {

CodeVideoSource::CodeVideoSource(const std::string& path, size_t cacheFrames)
    : path_(path), capture_(std::make_unique<cv::VideoCapture>(path)), cacheFrames_(std::max<size_t>(1, cacheFrames)) {
  if (!capture_->isOpened()) throw std::runtime_error("cannot open the video " + path);
}

CodeVideoSource::~CodeVideoSource() = default;

int64_t CodeVideoSource::reportedFrameCount() const {
  return static_cast<int64_t>(capture_->get(cv::CAP_PROP_FRAME_COUNT));
}

double CodeVideoSource::nominalFps() const { return capture_->get(cv::CAP_PROP_FPS); }

QImage CodeVideoSource::frame(int64_t index) {
  if (index < 0) return {};
  if (const auto it = cache_.find(index); it != cache_.end()) {
    recent_.splice(recent_.begin(), recent_, it->second.second);
    return it->second.first;
  }
  if (index < next_ && index > 0) {
    // Going back (Left): one seek decodes the frames before it too, so the
    // next steps back come from the cache.
    const int64_t first = std::max<int64_t>(0, index - std::min<int64_t>(kBackwardPrefetch, cacheFrames_ / 2));
    for (int64_t i = first; i < index; ++i)
      if (!cache_.count(i)) {
        QImage before = decodeAt(i);
        if (before.isNull()) break;
        remember(i, before);
      }
  }
  QImage image = decodeAt(index);
  if (!image.isNull()) remember(index, image);
  return image;
}

QImage CodeVideoSource::decodeAt(int64_t index) {
  if (index < next_ || index - next_ > kForwardDecodeLimit) {
    capture_->set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(index));
    next_ = index;
    ++seeks_;
  }
  // Decode forward: frames on the way are only grabbed (not converted).
  while (next_ < index) {
    if (!capture_->grab()) return {};
    ++next_;
    ++decoded_;
  }
  cv::Mat bgr;
  if (!capture_->read(bgr) || bgr.empty()) return {};
  ++next_;
  ++decoded_;
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<qsizetype>(rgb.step), QImage::Format_RGB888).copy();
}

void CodeVideoSource::remember(int64_t index, const QImage& image) {
  recent_.push_front(index);
  cache_[index] = {image, recent_.begin()};
  while (cache_.size() > cacheFrames_) {
    cache_.erase(recent_.back());
    recent_.pop_back();
  }
}

}  // namespace eiha::app
