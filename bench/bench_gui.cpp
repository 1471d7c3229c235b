// GUI responsiveness: the event loop's stalls during a simulated trial at 10x
// (against the same probe with no trial, measured in the same run), the
// repaint time of a 10,000-point experience map, the stalls while the window
// starts on a 200-trial study (against an empty study, and against reading
// that list on the GUI thread as the browser once did), and while Explore's
// slider scrubs a recorded trial with video. Offscreen platform.

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <ctime>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include <QSlider>

#include "app/workbench/explore_page.h"
#include "app/workbench/live_trial_controller.h"
#include "app/workbench/main_window.h"
#include "app/workbench/run_page.h"
#include "app/workbench/session_browser.h"
#include "app/workbench/trial_controls.h"
#include "app/workbench/trial_setup_panel.h"
#include "app/workbench/workbench_settings.h"
#include "sessions/database.h"
#include "sessions/recorder.h"
#include "sessions/trial_dao.h"
#include "tests/sessions/support_synthetic.h"
#include "widgets/action_timeline.h"
#include "widgets/experience_map_view.h"
#include "widgets/scores_plot.h"

namespace {

std::vector<eiha::widgets::MapPoint> randomPoints(size_t n) {
  std::mt19937 generator(42);
  std::normal_distribution<double> position(0.0, 1.0);
  std::uniform_real_distribution<double> value(0.0, 2.0);
  std::uniform_int_distribution<int> action(-1, 10);
  std::vector<eiha::widgets::MapPoint> points(n);
  for (size_t i = 0; i < n; ++i) {
    auto& p = points[i];
    p.id = static_cast<int64_t>(i + 1);
    p.x = position(generator);
    p.y = position(generator);
    p.value = value(generator);
    p.dominantAction = action(generator);
    p.mass = static_cast<uint64_t>(i % 20);
    if (p.dominantAction >= 0) p.actionCounts[static_cast<size_t>(p.dominantAction)] = static_cast<uint32_t>(p.mass);
  }
  return points;
}

// Full repaint after new data: the point layer is rebuilt and the widget painted.
void BM_MapRepaint10kNewData(benchmark::State& state) {
  eiha::widgets::ExperienceMapView map;
  map.resize(900, 700);
  const auto points = randomPoints(static_cast<size_t>(state.range(0)));
  QImage target(map.size(), QImage::Format_ARGB32_Premultiplied);
  for (auto _ : state) {
    map.setPoints(points);
    map.rebuildCache();  // the same points again would keep the cached layer
    map.setCurrent(5);
    map.setNeighbours({1, 2, 3, 4, 6, 7});
    QPainter painter(&target);
    map.render(&painter);
  }
  state.SetLabel("points=" + std::to_string(state.range(0)));
}
BENCHMARK(BM_MapRepaint10kNewData)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// Repaint with unchanged data (hover, highlight changes): the cached layer is blitted.
void BM_MapRepaint10kCached(benchmark::State& state) {
  eiha::widgets::ExperienceMapView map;
  map.resize(900, 700);
  map.setPoints(randomPoints(10000));
  QImage target(map.size(), QImage::Format_ARGB32_Premultiplied);
  int64_t current = 1;
  for (auto _ : state) {
    map.setCurrent(current++ % 10000 + 1);
    QPainter painter(&target);
    map.render(&painter);
  }
}
BENCHMARK(BM_MapRepaint10kCached)->Unit(benchmark::kMillisecond);

// Gaps between the ticks of a 5 ms timer on the GUI thread for `seconds` of
// wall time; a stall is gap - 5 ms. With a `trialSpeed` (1, 2, 5, 10 or 0 = as
// fast as possible) a simulated trial runs in the real window meanwhile, all
// views fed; without one the window is idle (the baseline).
struct Stalls {
  double max_ms = 0, p99_ms = 0, mean_ms = 0;
  int64_t samples = 0, steps = 0;
  double cpu_ms = 0;  ///< CPU time of the GUI thread during the probe (what a loaded machine cannot inflate)
};

/// CPU time of the calling thread, ms.
double threadCpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec * 1e3 + now.tv_nsec / 1e6;
}

/// Event-loop gaps on the GUI thread, sampled by a 5 ms timer while `during` runs
/// on each tick (nothing when empty) until `done` holds or `seconds` pass.
struct Probe {
  std::vector<double> gaps_ms;
  double cpu_ms = 0;
  Stalls stalls() const {
    Stalls result;
    result.cpu_ms = cpu_ms;
    std::vector<double> stalls;
    for (double g : gaps_ms) stalls.push_back(std::max(0.0, g - 5.0));
    std::sort(stalls.begin(), stalls.end());
    if (!stalls.empty()) {
      result.max_ms = stalls.back();
      result.p99_ms = stalls[std::min(stalls.size() - 1, static_cast<size_t>(0.99 * stalls.size()))];
      double sum = 0;
      for (double v : stalls) sum += v;
      result.mean_ms = sum / stalls.size();
    }
    result.samples = static_cast<int64_t>(stalls.size());
    return result;
  }
};

Probe probeLoop(double seconds, const std::function<bool()>& done, const std::function<void()>& during = {}) {
  Probe probe;
  QElapsedTimer wall, sinceTick;
  wall.start();
  sinceTick.start();
  QTimer tick;
  tick.setTimerType(Qt::PreciseTimer);
  tick.setInterval(5);
  QEventLoop loop;
  QObject::connect(&tick, &QTimer::timeout, [&] {
    probe.gaps_ms.push_back(sinceTick.nsecsElapsed() / 1e6);
    sinceTick.restart();
    if (during) during();
    if (wall.elapsed() >= seconds * 1000 || (done && done())) loop.quit();
  });
  const double cpuStart_ms = threadCpu_ms();
  tick.start();
  loop.exec();
  probe.cpu_ms = threadCpu_ms() - cpuStart_ms;
  return probe;
}

Stalls probe(std::optional<double> trialSpeed, double seconds) {
  QTemporaryDir directory;
  eiha::app::MainWindow window;
  window.resize(1600, 1000);
  window.show();
  QApplication::processEvents();
  auto* controller = window.trialController();
  if (trialSpeed) {
    window.runPage()->setup()->setDatabasePath(directory.filePath(QStringLiteral("bench.sqlite")));
    window.runPage()->controls()->setSpeed(*trialSpeed);
    controller->start();
  }
  Stalls result = probeLoop(seconds, {}).stalls();
  result.steps = controller->stepsShown();
  if (controller->isRunning()) {
    QEventLoop done;
    QObject::connect(controller, &eiha::app::LiveTrialController::trialFinished, &done, &QEventLoop::quit);
    controller->stop();
    done.exec();
  }
  return result;
}

void report(benchmark::State& state, const Stalls& s) {
  state.counters["stall_max_ms"] = s.max_ms;
  state.counters["stall_p99_ms"] = s.p99_ms;
  state.counters["stall_mean_ms"] = s.mean_ms;
  state.counters["probe_samples"] = static_cast<double>(s.samples);
  state.counters["engine_steps"] = static_cast<double>(s.steps);
  state.counters["gui_cpu_ms"] = s.cpu_ms;
}

void BM_EventLoopStallIdleWindow(benchmark::State& state) {
  for (auto _ : state) report(state, probe(std::nullopt, 10.0));
}
BENCHMARK(BM_EventLoopStallIdleWindow)->Iterations(1)->Unit(benchmark::kSecond);

void BM_EventLoopStallTrialAt10x(benchmark::State& state) {
  for (auto _ : state) report(state, probe(10.0, 30.0));
}
BENCHMARK(BM_EventLoopStallTrialAt10x)->Iterations(1)->Unit(benchmark::kSecond);

void BM_EventLoopStallTrialAsFastAsPossible(benchmark::State& state) {
  for (auto _ : state) report(state, probe(0.0, 20.0));
}
BENCHMARK(BM_EventLoopStallTrialAsFastAsPossible)->Iterations(1)->Unit(benchmark::kSecond);

/// A study of `trials` synthetic trials of `steps` agent steps each (10 Hz), recorded
/// through the real recorder; built once per path.
QString studyWithTrials(const QString& path, int trials, int steps) {
  if (QFileInfo::exists(path)) return path;
  const auto layout = eiha::core::SensorLayout::paperDefault();
  for (int t = 0; t < trials; ++t) {
    eiha::sessions::Recorder recorder(path.toStdString());
    recorder.startTrial({"bench-study", "P" + std::to_string(t % 20), "stm", "{}", static_cast<uint64_t>(t), "{}", ""},
                        layout);
    for (int step = 0; step < steps; ++step) recorder.step(eiha::testing::syntheticSnapshot(layout, step));
    recorder.endTrial({"complete", R"({"peekaboo":{"learned":false},"drumming":{"learned":false}})",
                       static_cast<int64_t>(steps) * 100});
  }
  return path;
}

QTemporaryDir& benchDirectory() {
  static QTemporaryDir directory;
  return directory;
}

/// Window start on a study: the constructor (before any event loop: a stall by
/// definition) and the event loop's gaps until the session browser lists the trials.
void windowStart(benchmark::State& state, const QString& databasePath, int expectedTrials) {
  for (auto _ : state) {
    eiha::app::WorkbenchSettings::setValue(eiha::app::WorkbenchSettings::DatabasePath, databasePath);
    QElapsedTimer constructing;
    constructing.start();
    eiha::app::MainWindow window;
    window.resize(1600, 1000);
    window.show();
    const double construct_ms = constructing.nsecsElapsed() / 1e6;
    eiha::app::SessionBrowser* browser = window.explorePage()->browser();
    QElapsedTimer listing;
    listing.start();
    const Probe probe = probeLoop(30.0, [&] { return !browser->isLoading(); });
    const double listed_ms = listing.nsecsElapsed() / 1e6;
    if (browser->trialCount() != expectedTrials)
      state.SkipWithError(("listed " + std::to_string(browser->trialCount()) + " trials").c_str());
    report(state, probe.stalls());
    state.counters["construct_ms"] = construct_ms;
    state.counters["listed_after_ms"] = listed_ms;
    state.counters["trials"] = browser->trialCount();
  }
}

constexpr int kStudyTrials = 200, kStudySteps = 600;  // 200 trials of 60 s

void BM_WindowStartEmptyStudy(benchmark::State& state) {
  windowStart(state, benchDirectory().filePath(QStringLiteral("empty.sqlite")), 0);
}
BENCHMARK(BM_WindowStartEmptyStudy)->Iterations(3)->Unit(benchmark::kMillisecond);

void BM_WindowStart200TrialStudy(benchmark::State& state) {
  const QString path =
      studyWithTrials(benchDirectory().filePath(QStringLiteral("study-200.sqlite")), kStudyTrials, kStudySteps);
  windowStart(state, path, kStudyTrials);
}
BENCHMARK(BM_WindowStart200TrialStudy)->Iterations(3)->Unit(benchmark::kMillisecond);

// What the browser did on the GUI thread before it had a loader: open with the
// integrity check, then one query per trial. Each iteration is one such stall.
void BM_TrialListReadOnTheGuiThread200Trials(benchmark::State& state) {
  const QString path =
      studyWithTrials(benchDirectory().filePath(QStringLiteral("study-200.sqlite")), kStudyTrials, kStudySteps);
  for (auto _ : state) {
    eiha::sessions::Database database;
    eiha::sessions::StoreOptions options;
    options.recoverInterrupted = false;
    if (!database.open(path.toStdString(), options).ok()) state.SkipWithError("cannot open the study");
    benchmark::DoNotOptimize(eiha::sessions::TrialDao(database.connection()).summaries());
  }
}
BENCHMARK(BM_TrialListReadOnTheGuiThread200Trials)->Iterations(3)->Unit(benchmark::kMillisecond);

/// A trial of at least `steps` steps run in the window as fast as possible (rendered,
/// recorded with its video), then stopped; its id.
int64_t trialRecordedInTheWindow(const QString& path, int64_t steps) {
  eiha::app::MainWindow window;
  window.runPage()->setup()->setDatabasePath(path);
  window.runPage()->controls()->setSpeed(0.0);
  auto* controller = window.trialController();
  int64_t trialId = 0;
  QEventLoop done;
  QObject::connect(controller, &eiha::app::LiveTrialController::stepsShownChanged, [&](qint64 shown) {
    if (shown >= steps && controller->isRunning()) controller->stop();
  });
  QObject::connect(controller, &eiha::app::LiveTrialController::trialFinished,
                   [&](const QString&, const QString&, qint64 id) {
                     trialId = id;
                     done.quit();
                   });
  controller->start();
  done.exec();
  return trialId;
}

// Scrubbing: the slider moved by 0.7 s of trial time on every 5 ms tick (a fast
// drag, 140 s of trial per second) over a 5-minute trial with video, back and forth.
void BM_ExploreSliderScrub(benchmark::State& state) {
  const QString path = benchDirectory().filePath(QStringLiteral("explore.sqlite"));
  static const int64_t trialId = trialRecordedInTheWindow(path, 3000);
  for (auto _ : state) {
    eiha::app::WorkbenchSettings::setValue(eiha::app::WorkbenchSettings::DatabasePath, path);
    eiha::app::MainWindow window;
    window.resize(1600, 1000);
    window.show();
    window.setMode(eiha::app::MainWindow::Mode::Explore);
    eiha::app::ExplorePage* explore = window.explorePage();
    probeLoop(30.0, [&] { return !explore->browser()->isLoading(); });
    bool loaded = false;
    QObject::connect(explore, &eiha::app::ExplorePage::trialLoaded, [&] { loaded = true; });
    explore->openTrial(trialId);
    probeLoop(60.0, [&] { return loaded; });
    if (!loaded) state.SkipWithError("the trial did not load");
    QSlider* slider = explore->slider();
    int direction = 1;
    int64_t moves = 0;
    slider->setValue(0);
    const int64_t shownBefore = explore->positionsShown();
    const Probe probe = probeLoop(10.0, {}, [&] {
      int next = slider->value() + 7 * direction;
      if (next > slider->maximum() || next < 0) {
        direction = -direction;
        next = slider->value() + 7 * direction;
      }
      slider->setValue(next);
      ++moves;
    });
    report(state, probe.stalls());
    const int64_t shown = explore->positionsShown() - shownBefore;
    state.counters["positions_shown"] = static_cast<double>(shown);
    state.counters["gui_cpu_per_position_ms"] = shown > 0 ? probe.cpu_ms / static_cast<double>(shown) : 0.0;
    // One full paint of each view at the last position, ms (what a shown position costs).
    const auto paint_ms = [](QWidget* widget) {
      QElapsedTimer painting;
      painting.start();
      benchmark::DoNotOptimize(widget->grab());
      return painting.nsecsElapsed() / 1e6;
    };
    state.counters["paint_window_ms"] = paint_ms(&window);
    state.counters["paint_map_ms"] = paint_ms(explore->map());
    state.counters["paint_scores_ms"] = paint_ms(explore->scores());
    state.counters["paint_timeline_ms"] = paint_ms(explore->timeline());
    QElapsedTimer showing;
    showing.start();
    explore->setTime(explore->time_s() / 2);
    state.counters["set_time_ms"] = showing.nsecsElapsed() / 1e6;
    state.counters["slider_moves"] = static_cast<double>(moves);
    state.counters["experiences"] = static_cast<double>(explore->data() ? explore->data()->experiences.size() : 0);
    state.counters["video_frames"] =
        static_cast<double>(explore->data() ? explore->data()->robotVideoFrameTimes.size() : 0);
  }
}
BENCHMARK(BM_ExploreSliderScrub)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication application(argc, argv);
  QTemporaryDir settings;
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings.path());
  QApplication::setOrganizationName(QStringLiteral("eiha-bench-gui"));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
