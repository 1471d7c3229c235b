#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace eiha::sessions {

/// A camera image as plain data: 8-bit BGR, rows top to bottom, no padding.
struct VideoImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> bgr;  ///< width * height * 3 bytes
};

/// Writes recorded camera frames to a Motion-JPEG AVI file (OpenCV
/// VideoWriter through FFmpeg; MJPG/AVI plays in VLC, ELAN, BORIS and ffmpeg). The real
/// capture time of each frame goes to `media_frame`, so the nominal frame rate
/// only matters for players. The file is created readable by its owner only.
/// One thread at a time.
class VideoFileWriter {
 public:
  VideoFileWriter();
  ~VideoFileWriter();
  /// Opens `path` for frames of width x height pixels at nominalFps; throws
  /// std::runtime_error naming the file when OpenCV cannot write it.
  void open(const std::string& path, int width, int height, double nominalFps);
  /// Appends a frame (resized when its size differs from the file's); throws on a write error.
  void write(const VideoImage& image);
  void close();
  bool isOpen() const;
  int64_t framesWritten() const { return frames_; }

  static constexpr const char* kMimeType = "video/x-msvideo";
  static constexpr const char* kExtension = ".avi";

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0, height_ = 0;
  int64_t frames_ = 0;
  std::string path_;
};

}  // namespace eiha::sessions
