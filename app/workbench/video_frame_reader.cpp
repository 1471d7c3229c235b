#include "app/workbench/video_frame_reader.h"

#include <pthread.h>

#include <opencv2/core/mat.hpp>
#include <opencv2/videoio.hpp>

namespace eiha::app {

VideoFrameReader::VideoFrameReader(const QString& path, QObject* parent) : QObject(parent) {
  thread_ = std::thread([this, path] { run(path); });
}

VideoFrameReader::~VideoFrameReader() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void VideoFrameReader::request(size_t index) {
  {
    std::lock_guard lock(mutex_);
    requested_ = index;
  }
  wake_.notify_all();
}

void VideoFrameReader::run(const QString& path) {
  pthread_setname_np(pthread_self(), "video-reader");
  cv::VideoCapture video(path.toStdString());
  if (!video.isOpened()) emit failed(tr("cannot open the video %1").arg(path));
  std::optional<size_t> decoded;  // index of the frame last read
  while (true) {
    size_t index = 0;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || requested_.has_value(); });
      if (stopping_) return;
      index = *requested_;
      requested_.reset();
    }
    if (!video.isOpened()) continue;
    if (!decoded || *decoded + 1 != index) video.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(index));
    cv::Mat bgr;
    if (!video.read(bgr) || bgr.empty()) {
      decoded.reset();
      emit failed(tr("cannot read frame %1 of %2").arg(index).arg(path));
      continue;
    }
    decoded = index;
    emit frameDecoded(index, QImage(bgr.data, bgr.cols, bgr.rows, static_cast<qsizetype>(bgr.step),
                                    QImage::Format_BGR888)
                                 .copy());
  }
}

}  // namespace eiha::app
