// Soak: one long simulated trial at full speed with rendering and recording, as
// the workbench runs it (TrialRunner with rendered camera images, TrialRecording
// into a study database). Samples the process's resident memory every 10 s of wall
// time and prints it as a table, with the recorder's backlog (steps and video
// frames handed over but not yet committed) and what its back-pressure did to the
// camera frames beyond its bound: dropped (VIDEO = drop, the workbench's live
// setting, the default) or waited for the writer (VIDEO = wait, an offline run:
// counted as the hand-overs that took over 5 ms); at the end drains the recorder
// and runs PRAGMA integrity_check on the file. Exit status 1 when the check fails or
// memory passed MAX_RSS_MIB, where the trial is stopped (status complete) so that a
// growing process does not take a shared machine's memory; what was recorded is
// still drained and checked.
//
//   bench_soak [SIMULATED_MINUTES=60] [DATABASE=<temporary folder>/soak.sqlite] [MAX_RSS_MIB=8192] [VIDEO=drop|wait]
//
// Results: docs/reliability.md.

#include <QCoreApplication>
#include <QFileInfo>
#include <QSqlQuery>
#include <QVariant>
#include <QTemporaryDir>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "app/runtime/experiment.h"
#include "app/runtime/trial_runner.h"
#include "app/runtime/trial_recording.h"
#include "sessions/database.h"
#include "sessions/recorder.h"

using namespace eiha;
using Clock = std::chrono::steady_clock;

namespace {

/// VmRSS of this process in MiB (from /proc/self/status), or -1.
double residentMiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  }
  return -1.0;
}

/// Counts the camera images the trial hands to its observers.
struct VideoCounter : app::TrialObserver {
  int64_t frames = 0;
  void trialStarted(const app::TrialInfo&, const core::SensorLayout&) override {}
  void agentStepped(const core::AgentSnapshot&) override {}
  void eventHappened(const core::TrialEvent&) override {}
  void trialEnded(const app::TrialEnd&) override {}
  void videoFrame(const std::string&, int64_t, const cv::Mat&) override { ++frames; }
};

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// Forwards everything to the recording and times each camera frame's hand-over:
/// with VIDEO = wait a frame beyond the recorder's bound waits there for the writer.
struct TimedHandover : app::TrialObserver {
  explicit TimedHandover(app::TrialObserver& recording) : to(recording) {}
  app::TrialObserver& to;
  int64_t slow = 0;     // hand-overs that took over 5 ms
  double slow_s = 0.0;  // their total time
  void trialStarted(const app::TrialInfo& info, const core::SensorLayout& layout) override {
    to.trialStarted(info, layout);
  }
  void agentStepped(const core::AgentSnapshot& snapshot) override { to.agentStepped(snapshot); }
  void eventHappened(const core::TrialEvent& event) override { to.eventHappened(event); }
  void trialEnded(const app::TrialEnd& end) override { to.trialEnded(end); }
  void videoFrame(const std::string& kind, int64_t t_ms, const cv::Mat& bgr) override {
    const auto start = Clock::now();
    to.videoFrame(kind, t_ms, bgr);
    const double took_s = secondsSince(start);
    if (took_s > 0.005) {
      ++slow;
      slow_s += took_s;
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication application(argc, argv);
  const double minutes = argc > 1 ? std::stod(argv[1]) : 60.0;
  QTemporaryDir dir;
  const std::string dbPath = argc > 2 && *argv[2] ? argv[2] : dir.filePath("soak.sqlite").toStdString();
  const double maxRss_MiB = argc > 3 ? std::stod(argv[3]) : 8192.0;
  const bool waitForVideo = argc > 4 && std::string(argv[4]) == "wait";

  app::TrialRunnerConfig config = app::trialConfigFor("stm", 1, minutes, devices::SimPerception::Truth);
  config.stopWhenBothLearned = false;  // the whole time, never stopping early
  config.realTime = false;             // full speed
  app::TrialRunner trial(config);
  auto recording = std::make_unique<app::TrialRecording>(dbPath, waitForVideo);
  TimedHandover handover(*recording);
  VideoCounter video;
  trial.addObserver(&handover);
  trial.addObserver(&video);
  trial.setBeforeEnd([&](const app::TrialRunner& t) { recording->recordFinalExperiences(t.agent().experiences()); });
  trial.setRenderImages(true);

  std::printf(
      "soak: %.0f simulated minutes of condition stm (truth perception, rendered cameras), recorded into %s, camera "
      "frames beyond the recorder's bound %s\n",
      minutes, dbPath.c_str(), waitForVideo ? "wait for the writer" : "dropped");
  std::printf("%8s %9s %9s %9s %11s %9s %9s %11s %9s %9s\n", "wall_s", "trial_s", "rss_MiB", "steps", "committed",
              "backlog", "video", "video_queue", "dropped", "waited");
  const double rssStart = residentMiB();
  std::printf("%8.0f %9.0f %9.1f %9d %11d %9d %9d %11d %9d %9d\n", 0.0, 0.0, rssStart, 0, 0, 0, 0, 0, 0, 0);
  double rssFirst = -1.0, rssPeak = rssStart;
  bool overMemory = false;
  auto row = [&](double wall_s) {
    const auto stats = recording->recorder().stats();
    const int64_t steps = trial.agent().steps();
    const double rss = residentMiB();
    if (rssFirst < 0) rssFirst = rss;
    rssPeak = std::max(rssPeak, rss);
    overMemory = overMemory || rss > maxRss_MiB;
    std::printf("%8.0f %9.0f %9.1f %9lld %11lld %9lld %9lld %11lld %9lld %9lld\n", wall_s, steps / 10.0, rss,
                static_cast<long long>(steps), static_cast<long long>(stats.frames),
                static_cast<long long>(steps - stats.frames), static_cast<long long>(video.frames),
                static_cast<long long>(video.frames - stats.videoFrames - stats.videoFramesDropped),
                static_cast<long long>(stats.videoFramesDropped), static_cast<long long>(handover.slow));
    std::fflush(stdout);
  };

  const auto start = Clock::now();
  double nextSample_s = 10.0;
  trial.start();
  while (trial.stepFrame()) {
    if (secondsSince(start) >= nextSample_s) {
      row(nextSample_s);
      nextSample_s += 10.0;
      if (overMemory) {
        std::printf("stopped: resident memory passed %.0f MiB\n", maxRss_MiB);
        trial.stop();
      }
    }
  }
  const double run_s = secondsSince(start);
  row(run_s);
  const bool flushed = recording->recorder().flush(std::chrono::minutes(30));
  const double drained_s = secondsSince(start);
  std::printf("drained: the recorder committed everything %.1f s after the trial ended%s\n", drained_s - run_s,
              flushed ? "" : " (flush FAILED)");
  row(drained_s);
  const auto failure = recording->failure();
  const auto stats = recording->recorder().stats();
  recording.reset();

  sessions::Database db;
  sessions::StoreOptions options;
  options.fullIntegrityCheck = true;
  const auto opened = db.open(dbPath, options);
  const std::string integrity = opened.ok() ? db.integrityCheck() : opened.message;
  // The drops are documented in the file: one event per run of drops, value = frames dropped.
  long long dropEvents = -1, droppedInFile = -1;
  if (opened.ok()) {
    QSqlQuery drops(db.connection());
    if (drops.exec("SELECT count(*), coalesce(sum(value), 0) FROM event WHERE kind = 'video_frames_dropped'") &&
        drops.next()) {
      dropEvents = drops.value(0).toLongLong();
      droppedInFile = drops.value(1).toLongLong();
    }
  }
  const double fileMiB = QFileInfo(QString::fromStdString(dbPath)).size() / (1024.0 * 1024.0);
  std::printf(
      "trial: %.0f simulated s in %.1f wall s (%.1fx real time), %lld frames, %lld video frames handed over: %lld "
      "committed, %lld dropped by the back-pressure, %lld hand-overs over 5 ms (%.1f s in all)\n",
      trial.agent().steps() / 10.0, run_s, trial.agent().steps() / 10.0 / run_s, static_cast<long long>(stats.frames),
      static_cast<long long>(video.frames), static_cast<long long>(stats.videoFrames),
      static_cast<long long>(stats.videoFramesDropped), static_cast<long long>(handover.slow), handover.slow_s);
  std::printf("memory: %.1f MiB at start, %.1f MiB at the first sample (10 s), %.1f MiB peak (%.2fx the first sample)\n",
              rssStart, rssFirst, rssPeak, rssFirst > 0 ? rssPeak / rssFirst : 0.0);
  std::printf("file: %.1f MiB, PRAGMA integrity_check: %s%s\n", fileMiB, integrity.c_str(),
              failure ? (", recording failed: " + *failure).c_str() : "");
  std::printf("drops in the file: %lld video_frames_dropped events, %lld frames in all\n", dropEvents, droppedInFile);
  return flushed && !failure && integrity == "ok" && !overMemory ? 0 : 1;
}
