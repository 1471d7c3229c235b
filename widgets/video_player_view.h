#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QString>

#include "widgets/image_view.h"

namespace eiha::widgets {

/// Decoded frames of one video file by frame index (0-based, file order).
/// Implemented outside the widgets layer (the decoder); GUI thread only.
class VideoFrameSource {
 public:
  virtual ~VideoFrameSource() = default;
  /// Frame `index` as an image; a null image when it cannot be decoded.
  virtual QImage frame(int64_t index) = 0;
};

/// One video of a trial shown frame-exact on the trial's session clock: the
/// frame shown at trial time t is the last frame captured at or before t
/// (capture times from the recording's frame list, never from a frame rate),
/// shifted by the video's offset. Captioned with its name, the shown frame's
/// time (mm:ss.mmm) and index. GUI thread only.
class VideoPlayerView : public ImageView {
  Q_OBJECT
 public:
  explicit VideoPlayerView(QWidget* parent = nullptr);

  /// The video to show: its decoder, the capture time of each frame (ms of the
  /// video's own clock, ascending) and the offset added to reach trial time (ms).
  void setVideo(std::shared_ptr<VideoFrameSource> source, std::vector<int64_t> frameTimes_ms, const QString& name,
                int64_t offset_ms = 0);
  void clearVideo();
  void setOffset(int64_t offset_ms);
  int64_t offset() const { return offset_ms_; }
  const QString& name() const { return name_; }
  bool hasVideo() const { return source_ != nullptr; }
  /// Capture times of the frames on the trial clock (offset applied), ms.
  std::vector<int64_t> trialFrameTimes() const;
  int64_t frameCount() const { return static_cast<int64_t>(frameTimes_ms_.size()); }

  /// Index of the frame shown at trial time t_ms (nullopt before the first frame or without video).
  std::optional<int64_t> frameAt(int64_t t_ms) const;
  /// Trial time (ms) of frame `index`.
  int64_t frameTime(int64_t index) const { return frameTimes_ms_.at(static_cast<size_t>(index)) + offset_ms_; }
  /// Shows the frame at trial time t_ms (decodes only when the index changes).
  void showTime(int64_t t_ms);
  std::optional<int64_t> shownFrame() const { return shown_; }

 protected:
  void paintOverlay(QPainter& painter, const QTransform& imageToWidget) override;

 private:
  std::shared_ptr<VideoFrameSource> source_;
  std::vector<int64_t> frameTimes_ms_;
  QString name_;
  int64_t offset_ms_ = 0;
  std::optional<int64_t> shown_;
};

}  // namespace eiha::widgets
