#pragma once

#include <cstdint>
#include <list>
#include <memory>
#include <string>
#include <unordered_map>

#include <QImage>

#include "widgets/video_player_view.h"

namespace cv {
class VideoCapture;
}

namespace eiha::app {

/// Frames of a video file by index, decoded with OpenCV's VideoCapture. Seeking
/// is keyframe-aware: a frame a little ahead of the decoder's position is
/// reached by decoding forward (no seek); a far one by seeking (FFmpeg seeks to
/// the keyframe before it and decodes forward to the exact frame). The last
/// frames decoded are kept (a small cache), so stepping back and forth is
/// immediate; a seek backwards decodes the few frames before its
/// target as well. GUI thread only.
class CodeVideoSource : public widgets::VideoFrameSource {
 public:
  /// Opens the file; throws std::runtime_error naming it when OpenCV cannot.
  explicit CodeVideoSource(const std::string& path, size_t cacheFrames = 48);
  ~CodeVideoSource() override;

  QImage frame(int64_t index) override;
  /// Frames in the file as the container reports them.
  int64_t reportedFrameCount() const;
  /// The container's frame rate (frames/s; 0 if unknown).
  double nominalFps() const;
  const std::string& path() const { return path_; }
  /// Frames decoded so far and seeks made (for the benchmark).
  int64_t decodedFrames() const { return decoded_; }
  int64_t seeks() const { return seeks_; }

  /// Frames ahead of the decoder's position reached by decoding forward instead of seeking.
  static constexpr int64_t kForwardDecodeLimit = 24;
  /// Frames before a frame reached by seeking backwards that are decoded with it.
  static constexpr int64_t kBackwardPrefetch = 8;

 private:
  QImage decodeAt(int64_t index);
  void remember(int64_t index, const QImage& image);

  std::string path_;
  std::unique_ptr<cv::VideoCapture> capture_;
  int64_t next_ = 0;  ///< index the next read() returns
  size_t cacheFrames_;
  std::list<int64_t> recent_;  ///< most recent first
  std::unordered_map<int64_t, std::pair<QImage, std::list<int64_t>::iterator>> cache_;
  int64_t decoded_ = 0;
  int64_t seeks_ = 0;
};

}  // namespace eiha::app
