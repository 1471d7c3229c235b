// Seek latency of the Code mode on a 10-minute trial, in two parts.
//
// 1. The whole seek as the coder sees it: the real CodePage (offscreen) on a
//    recorded 10-minute simulated trial (robot and scene cameras side by side),
//    from setting the playhead (a click on the timeline: a random frame) or a
//    frame step (Left / Right, three in a row from a random frame) until every
//    visible video view has painted the frame of the new playhead (events
//    processed until then). p50 / p95 / max against the 100 ms p95 target, the
//    part spent in the seek call itself (decoding), and the same run's
//    decode-only figures of the same recorded videos as the baseline.
//
// 2. Decoding alone (CodeVideoSource) on synthetic 10-minute videos, as a coder
//    uses it: random jumps, one frame back (Left) and one second on
//    (Shift+Right). Prints p50 / p95 / max per kind and, as the baseline measured
//    in the same run, the time to decode the next frame in order (what playback
//    costs per frame).
//
// Videos: the recorder's Motion-JPEG AVI (every frame a keyframe) at the scene
// camera's 640 x 480, 10 frames/s; and an MPEG-4 Part 2 file (keyframes every
// 12 frames by default) as an external room video would be, 640 x 480 at 25 frames/s.

#include <QApplication>
#include <QEvent>
#include <QSettings>
#include <QTemporaryDir>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "app/workbench/code_page.h"
#include "app/workbench/code_video_source.h"
#include "sessions/video_file_writer.h"
#include "tests/app/support_code_trial.h"
#include "widgets/video_player_view.h"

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

/// Notes which watched widgets received a paint event.
class PaintWatch : public QObject {
 public:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Paint) painted.insert(watched);
    return false;
  }
  std::set<QObject*> painted;
};

/// One seek as seen: ms from its start until every view showed the new frame
/// (-1 when that took over 5 s), and ms until the seek call itself returned
/// (the views decode there; the paint follows from the event loop).
struct SeekTime {
  double shown_ms, call_ms;
};

template <typename F>
SeekTime seekAsSeen(eiha::app::CodePage& page, const std::vector<eiha::widgets::VideoPlayerView*>& views,
                    PaintWatch& watch, F&& seek) {
  QApplication::processEvents();  // nothing pending from before
  std::vector<std::optional<int64_t>> before;
  for (auto* view : views) before.push_back(view->shownFrame());
  watch.painted.clear();
  const auto start = Clock::now();
  seek();
  const double call_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  // Shown: every view holds the new playhead's frame and, where that frame changed, has painted it.
  auto shown = [&] {
    for (size_t i = 0; i < views.size(); ++i) {
      const std::optional<int64_t> frame = views[i]->frameAt(page.playhead());
      if (views[i]->shownFrame() != frame || (frame != before[i] && !watch.painted.count(views[i]))) return false;
    }
    return true;
  };
  while (!shown()) {
    QApplication::processEvents();
    if (Clock::now() - start > std::chrono::seconds(5)) return {-1, call_ms};
  }
  return {std::chrono::duration<double, std::milli>(Clock::now() - start).count(), call_ms};
}

void printFigures(const char* label, const std::vector<double>& samples, double target_ms) {
  const Figures f = figures(samples);
  std::printf("  %-34s p50 %7.2f ms  p95 %7.2f ms  max %7.2f ms  (%zu seeks)  p95 target %.0f ms: %s\n", label,
              f.p50_ms, f.p95_ms, f.max_ms, samples.size(), target_ms, f.p95_ms <= target_ms ? "met" : "NOT MET");
}

/// Part 1: CodePage on a recorded 10-minute trial; returns false when it could not be measured.
bool measureCodePage(const QString& folder) {
  const QString database = folder + "/seek.sqlite";
  std::printf("recording a 10-minute simulated trial with rendered camera video...\n");
  std::fflush(stdout);
  const auto recordStart = Clock::now();
  const int64_t trial = eiha::app::testing::recordCodeTrial(database, 6000);
  std::printf("  recorded in %.0f s\n",
              std::chrono::duration<double>(Clock::now() - recordStart).count());
  eiha::app::CodePage page;
  page.resize(1400, 900);
  page.show();
  if (!page.openTrial(database, trial)) {
    std::printf("cannot open the trial: %s\n", page.lastError().toStdString().c_str());
    return false;
  }
  for (int i = 0; i < 20; ++i) QApplication::processEvents();  // shown and laid out
  PaintWatch watch;
  std::vector<eiha::widgets::VideoPlayerView*> views;
  for (auto which : {eiha::app::CodePage::VideoLayout::RobotCamera, eiha::app::CodePage::VideoLayout::SceneCamera}) {
    auto* view = page.player(which);
    if (view && view->hasVideo() && view->isVisibleTo(&page)) {
      view->installEventFilter(&watch);
      views.push_back(view);
    }
  }
  const std::vector<int64_t> times = page.stepTimes();
  if (views.empty() || times.size() < 100) {
    std::printf("the trial has no video to seek in\n");
    return false;
  }
  std::mt19937 random(20261222);
  std::uniform_int_distribution<size_t> anyFrame(10, times.size() - 10);
  std::vector<double> jump, back, on, jumpCall, backCall, onCall;
  int lost = 0;
  auto keep = [&](std::vector<double>& samples, std::vector<double>& calls, SeekTime t) {
    if (t.shown_ms < 0) {
      ++lost;
      return;
    }
    samples.push_back(t.shown_ms);
    calls.push_back(t.call_ms);
  };
  // Each run of frame steps starts at a new random frame, so a step back first
  // seeks (and decodes the frames before it) and a step on decodes the next frame.
  for (int trialSeek = 0; trialSeek < 200; ++trialSeek) {
    for (const int direction : {1, -1}) {
      const int64_t target = times[anyFrame(random)];
      keep(jump, jumpCall, seekAsSeen(page, views, watch, [&] { page.setPlayhead(target); }));
      for (int k = 0; k < 3; ++k)
        keep(direction > 0 ? on : back, direction > 0 ? onCall : backCall,
             seekAsSeen(page, views, watch, [&] { page.stepFrames(direction); }));
    }
  }
  std::printf("CodePage seek to the frame painted (%zu frames, %zu video view(s) side by side, %d x %d window)%s\n",
              times.size(), views.size(), page.width(), page.height(), lost ? " SEEKS NOT SHOWN WITHIN 5 s" : "");
  printFigures("random frame (timeline click)", jump, 100);
  printFigures("one frame back (Left)", back, 100);
  printFigures("one frame on (Right)", on, 100);
  std::printf("  of which the seek call (decoding every view), before the repaint:\n");
  for (const auto& [label, samples] : {std::pair{"random frame", jumpCall}, std::pair{"one frame back", backCall},
                                       std::pair{"one frame on", onCall}}) {
    const Figures f = figures(samples);
    std::printf("  %-34s p50 %7.2f ms  p95 %7.2f ms  max %7.2f ms\n", label, f.p50_ms, f.p95_ms, f.max_ms);
  }
  // The same run's decode-only baseline on the same recorded video.
  page.close();
  for (auto* view : views) {
    const std::string kind = view == page.player(eiha::app::CodePage::VideoLayout::RobotCamera) ? "robot_camera"
                                                                                                 : "scene_camera";
    const std::string name = "decode only: recorded " + kind + " (same trial)";
    measure(name.c_str(), eiha::app::testing::recordedVideoPath(database, trial, kind).toStdString(),
            static_cast<int>(view->frameCount()), 10.0);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication application(argc, argv);
  QTemporaryDir dir;
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
  QApplication::setOrganizationName(QStringLiteral("eiha-bench-gui-seek"));
  const bool decodeOnly = argc > 1 && std::string(argv[1]) == "--decode-only";
  if (!decodeOnly) measureCodePage(dir.path());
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
