// Seek latency of the Code mode's video decoding (CodeVideoSource) on a
// 10-minute trial video, as a coder uses it: random jumps (a click on the
// timeline), one frame back (Left) and one second on (Shift+Right). Prints
// p50 / p95 / max per kind and, as the baseline measured in the same run, the
// time to decode the next frame in order (what playback costs per frame).
//
// Videos: the recorder's Motion-JPEG AVI (every frame a keyframe) at the scene
// camera's 640 x 480, 10 frames/s; and an MPEG-4 Part 2 file (keyframes every
// 12 frames by default) as an external room video would be, 640 x 480 at 25 frames/s.

#include <QTemporaryDir>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <random>
#include <string>
#include <vector>

#include "app/workbench/code_video_source.h"
#include "sessions/video_file_writer.h"

namespace {

using Clock = std::chrono::steady_clock;

/// A frame that differs from its neighbours (moving bars and the frame number).
cv::Mat syntheticFrame(int index, int width, int height) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(40, 60, 80));
  const int x = (index * 7) % width;
  cv::rectangle(image, cv::Rect(x, 0, 40, height), cv::Scalar(200, 180, 60), cv::FILLED);
  cv::putText(image, std::to_string(index), cv::Point(20, height / 2), cv::FONT_HERSHEY_SIMPLEX, 2.0,
              cv::Scalar(255, 255, 255), 3);
  return image;
}

void writeMjpeg(const std::string& path, int frames, int width, int height, double fps) {
  eiha::sessions::VideoFileWriter writer;
  writer.open(path, width, height, fps);
  for (int i = 0; i < frames; ++i) {
    const cv::Mat frame = syntheticFrame(i, width, height);
    eiha::sessions::VideoImage image{width, height, std::vector<uint8_t>(frame.data, frame.data + frame.total() * 3)};
    writer.write(image);
  }
  writer.close();
}

bool writeMpeg4(const std::string& path, int frames, int width, int height, double fps) {
  cv::VideoWriter writer(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, cv::Size(width, height));
  if (!writer.isOpened()) return false;
  for (int i = 0; i < frames; ++i) writer.write(syntheticFrame(i, width, height));
  return true;
}

struct Figures {
  double p50_ms, p95_ms, max_ms;
};

Figures figures(std::vector<double> samples_ms) {
  std::sort(samples_ms.begin(), samples_ms.end());
  auto at = [&](double q) { return samples_ms[std::min(samples_ms.size() - 1, size_t(q * samples_ms.size()))]; };
  return {at(0.50), at(0.95), samples_ms.back()};
}

template <typename F>
double timed_ms(F&& f) {
  const auto start = Clock::now();
  f();
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void measure(const char* name, const std::string& path, int frames, double fps) {
  std::mt19937 random(20261216);
  std::uniform_int_distribution<int> anyFrame(0, frames - 1);
  const int second = int(fps);
  std::vector<double> sequential, jump, back, secondOn;
  {
    eiha::app::CodeVideoSource source(path, 1);  // cache of one: every request decodes
    for (int i = 0; i < 300; ++i) sequential.push_back(timed_ms([&] { source.frame(i); }));
  }
  eiha::app::CodeVideoSource source(path);
  int current = anyFrame(random);
  source.frame(current);
  int failures = 0;
  for (int trial = 0; trial < 200; ++trial) {
    current = anyFrame(random);
    jump.push_back(timed_ms([&] { failures += source.frame(current).isNull(); }));
    // Step back a few frames one at a time (Left), as when finding an event's first frame.
    for (int k = 0; k < 3 && current > 0; ++k) {
      --current;
      back.push_back(timed_ms([&] { failures += source.frame(current).isNull(); }));
    }
    if (current + second < frames) {
      current += second;
      secondOn.push_back(timed_ms([&] { failures += source.frame(current).isNull(); }));
    }
  }
  const Figures base = figures(sequential);
  std::printf("%s (%d frames, %.0f frames/s, %.1f min)%s\n", name, frames, fps, frames / fps / 60.0,
              failures ? " DECODE FAILURES" : "");
  std::printf("  %-28s p50 %7.2f ms  p95 %7.2f ms  max %7.2f ms\n", "next frame (baseline)", base.p50_ms, base.p95_ms,
              base.max_ms);
  for (const auto& [label, samples] : {std::pair{"random jump", jump}, std::pair{"one frame back (Left)", back},
                                       std::pair{"one second on (Shift+Right)", secondOn}}) {
    const Figures f = figures(samples);
    std::printf("  %-28s p50 %7.2f ms  p95 %7.2f ms  max %7.2f ms  p95 = %.1f x baseline p95  (%zu seeks)\n", label,
                f.p50_ms, f.p95_ms, f.max_ms, f.p95_ms / base.p95_ms, samples.size());
  }
}

}  // namespace

int main() {
  QTemporaryDir dir;
  constexpr int kWidth = 640, kHeight = 480;
  const std::string mjpeg = dir.filePath("trial-scene_camera.avi").toStdString();
  std::printf("writing a 10-minute Motion-JPEG trial video...\n");
  writeMjpeg(mjpeg, 6000, kWidth, kHeight, 10.0);
  measure("Motion-JPEG AVI (recorded trial video)", mjpeg, 6000, 10.0);
  const std::string mpeg4 = dir.filePath("room-camera.mp4").toStdString();
  std::printf("writing a 10-minute MPEG-4 room video...\n");
  if (writeMpeg4(mpeg4, 15000, kWidth, kHeight, 25.0))
    measure("MPEG-4 Part 2 MP4 (external video)", mpeg4, 15000, 25.0);
  else
    std::printf("MPEG-4 writer not available in this OpenCV build: external video not measured\n");
  return 0;
}
