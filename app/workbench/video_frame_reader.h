#pragma once

#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <optional>
#include <thread>

#include <QImage>
#include <QObject>
#include <QString>

namespace eiha::app {

/// Decodes frames of one recorded video on its own thread ("video-reader"),
/// so that scrubbing never waits for a seek or a decode on the GUI thread.
/// request() replaces any request not yet served: while the slider moves,
/// only the latest position is decoded. The next frame after the last one
/// decoded is read on; any other is sought first. frameDecoded() is emitted
/// from the reader thread (receivers on other threads get it queued).
/// request() is thread safe; construct and destroy on one thread.
class VideoFrameReader : public QObject {
  Q_OBJECT
 public:
  explicit VideoFrameReader(const QString& path, QObject* parent = nullptr);
  /// Stops the thread (a decode under way finishes first).
  ~VideoFrameReader() override;

  /// Asks for frame `index` (0-based); replaces a pending request.
  void request(size_t index);

 signals:
  /// Frame `index` as an RGB image (a copy: the reader goes on).
  void frameDecoded(qulonglong index, const QImage& image);
  /// The file cannot be opened or the frame cannot be read.
  void failed(const QString& message);

 private:
  void run(const QString& path);

  std::mutex mutex_;              // guards the two below
  std::condition_variable wake_;  // a request or the stop
  std::optional<size_t> requested_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace eiha::app
