#include "sessions/video_file_writer.h"

#include <sys/stat.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace eiha::sessions {

struct VideoFileWriter::Impl {
  cv::VideoWriter writer;
};

VideoFileWriter::VideoFileWriter() : impl_(std::make_unique<Impl>()) {}
VideoFileWriter::~VideoFileWriter() { close(); }

void VideoFileWriter::open(const std::string& path, int width, int height, double nominalFps) {
  close();
  if (width <= 0 || height <= 0) throw std::runtime_error("cannot record video of size 0 to " + path);
  const int fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  // FFmpeg's Motion-JPEG encoder first: OpenCV's own one (4.6) ends the entropy-coded data
  // of some frames early (the last 16 x 16 block is lost; libjpeg reports "premature end of
  // data segment"), depending on the image. It remains the fallback where OpenCV was built
  // without FFmpeg.
  const cv::Size size(width, height);
  if (!impl_->writer.open(path, cv::CAP_FFMPEG, fourcc, nominalFps, size, true) &&
      !impl_->writer.open(path, cv::CAP_OPENCV_MJPEG, fourcc, nominalFps, size, true))
    throw std::runtime_error("cannot write video file " + path);
  ::chmod(path.c_str(), 0600);
  path_ = path;
  width_ = width;
  height_ = height;
  frames_ = 0;
}

void VideoFileWriter::write(const VideoImage& image) {
  if (!isOpen()) throw std::runtime_error("video file is not open");
  if (image.bgr.size() != static_cast<size_t>(image.width) * image.height * 3)
    throw std::runtime_error("video frame of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                             " has " + std::to_string(image.bgr.size()) + " bytes, not 3 per pixel");
  cv::Mat frame(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.bgr.data()));
  if (image.width != width_ || image.height != height_) {
    cv::Mat resized;
    cv::resize(frame, resized, cv::Size(width_, height_));
    impl_->writer.write(resized);
  } else {
    impl_->writer.write(frame);
  }
  ++frames_;
}

void VideoFileWriter::close() {
  if (impl_ && impl_->writer.isOpened()) impl_->writer.release();
}

bool VideoFileWriter::isOpen() const { return impl_ && impl_->writer.isOpened(); }

}  // namespace eiha::sessions
