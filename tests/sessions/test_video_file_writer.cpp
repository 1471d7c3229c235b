// VideoFileWriter: every recorded frame is a complete JPEG that decodes to the
// image written. Each frame of the AVI is read back from the file itself (the
// RIFF chunks of its movi list) and decoded by libjpeg, which counts the
// warnings a damaged entropy-coded segment raises.

#include <gtest/gtest.h>
#include <jpeglib.h>

#include <QTemporaryDir>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "sessions/video_file_writer.h"

using eiha::sessions::VideoFileWriter;
using eiha::sessions::VideoImage;

namespace {

/// The JPEG of every video chunk ("00dc") of an AVI file, in file order.
std::vector<std::vector<uint8_t>> aviVideoChunks(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto u32 = [&](size_t at) {
    return uint32_t{file[at]} | uint32_t{file[at + 1]} << 8 | uint32_t{file[at + 2]} << 16 |
           uint32_t{file[at + 3]} << 24;
  };
  std::vector<std::vector<uint8_t>> chunks;
  // Walk RIFF/LIST containers and chunks: id, size, data padded to even.
  std::vector<std::pair<size_t, size_t>> ranges{{12, file.size()}};  // after "RIFF" size "AVI "
  while (!ranges.empty()) {
    auto [at, end] = ranges.back();
    ranges.pop_back();
    while (at + 8 <= end) {
      const std::string id(reinterpret_cast<const char*>(&file[at]), 4);
      const size_t size = u32(at + 4);
      if (at + 8 + size > file.size()) break;
      if (id == "LIST") {
        ranges.push_back({at + 12, at + 8 + size});
      } else if (id == "00dc") {
        chunks.emplace_back(file.begin() + static_cast<long>(at + 8), file.begin() + static_cast<long>(at + 8 + size));
      }
      at += 8 + size + (size & 1u);
    }
  }
  return chunks;
}

struct CountingErrorManager {
  jpeg_error_mgr base;
  int warnings = 0;
};

/// Decodes a JPEG with libjpeg: the BGR image (empty on a fatal error) and the warnings.
cv::Mat decodeJpeg(const std::vector<uint8_t>& data, int& warnings) {
  jpeg_decompress_struct info;
  CountingErrorManager errors;
  info.err = jpeg_std_error(&errors.base);
  errors.base.emit_message = [](j_common_ptr c, int level) {
    if (level < 0) ++reinterpret_cast<CountingErrorManager*>(c->err)->warnings;
  };
  errors.base.error_exit = [](j_common_ptr) { throw std::runtime_error("libjpeg: fatal error"); };
  cv::Mat image;
  try {
    jpeg_create_decompress(&info);
    jpeg_mem_src(&info, data.data(), static_cast<unsigned long>(data.size()));
    jpeg_read_header(&info, TRUE);
    info.out_color_space = JCS_RGB;
    jpeg_start_decompress(&info);
    cv::Mat rgb(static_cast<int>(info.output_height), static_cast<int>(info.output_width), CV_8UC3);
    while (info.output_scanline < info.output_height) {
      JSAMPROW row = rgb.ptr<uint8_t>(static_cast<int>(info.output_scanline));
      jpeg_read_scanlines(&info, &row, 1);
    }
    jpeg_finish_decompress(&info);
    cv::cvtColor(rgb, image, cv::COLOR_RGB2BGR);
  } catch (const std::exception&) {
    image.release();
  }
  jpeg_destroy_decompress(&info);
  warnings = errors.warnings;
  return image;
}

/// Frames that made OpenCV 4.6's own MJPEG encoder cut the data of some frames short:
/// a moving bar, the frame number, and a block of noise in the bottom-right corner.
cv::Mat testFrame(int index, cv::RNG& rng) {
  constexpr int kWidth = 640, kHeight = 480;
  cv::Mat m(kHeight, kWidth, CV_8UC3, cv::Scalar(40, 60, 80));
  cv::rectangle(m, cv::Rect((index * 37) % kWidth, 0, 40, kHeight), cv::Scalar(200, 180, 60), cv::FILLED);
  rng.fill(m(cv::Rect(kWidth - 32, kHeight - 32, 32, 32)), cv::RNG::UNIFORM, 0, 255);
  cv::putText(m, std::to_string(index), {20, kHeight / 2}, cv::FONT_HERSHEY_SIMPLEX, 2, {255, 255, 255}, 3);
  return m;
}

TEST(VideoFileWriter, EveryFrameIsACompleteJpegOfTheImageWritten) {
  QTemporaryDir dir;
  const std::string path = dir.filePath("camera.avi").toStdString();
  constexpr int kFrames = 60;
  std::vector<cv::Mat> written;
  {
    VideoFileWriter writer;
    writer.open(path, 640, 480, 10.0);
    cv::RNG rng(1);
    for (int i = 0; i < kFrames; ++i) {
      written.push_back(testFrame(i, rng));
      const cv::Mat& m = written.back();
      writer.write(VideoImage{m.cols, m.rows, std::vector<uint8_t>(m.data, m.data + m.total() * 3)});
    }
    writer.close();
  }
  const auto chunks = aviVideoChunks(path);
  ASSERT_EQ(chunks.size(), static_cast<size_t>(kFrames));
  const cv::Rect corner(640 - 32, 480 - 32, 32, 32), rest(0, 0, 640, 480 - 32);
  for (int i = 0; i < kFrames; ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    int warnings = 0;
    const cv::Mat decoded = decodeJpeg(chunks[static_cast<size_t>(i)], warnings);
    ASSERT_FALSE(decoded.empty());
    EXPECT_EQ(warnings, 0) << "libjpeg warned about the frame's data";
    ASSERT_EQ(decoded.size(), written[static_cast<size_t>(i)].size());
    // JPEG is lossy: flat areas come back within a few levels, the noise block within its
    // quantisation (the mean error of uniform noise at the writer's quality is ~45 levels;
    // a block decoded from cut-off data is far off).
    EXPECT_LT(cv::norm(decoded(rest), written[static_cast<size_t>(i)](rest), cv::NORM_L1) / (rest.area() * 3.0), 3.0);
    EXPECT_LT(cv::norm(decoded(corner), written[static_cast<size_t>(i)](corner), cv::NORM_L1) / (corner.area() * 3.0),
              60.0);
  }
}

}  // namespace
