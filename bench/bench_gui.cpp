// GUI responsiveness: the event loop's stalls during a simulated trial at 10x
// (against the same probe with no trial, measured in the same run), and the
// repaint time of a 10,000-point experience map. Offscreen platform.

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <optional>
#include <random>
#include <vector>

#include "app/workbench/live_trial_controller.h"
#include "app/workbench/main_window.h"
#include "app/workbench/run_page.h"
#include "app/workbench/trial_controls.h"
#include "app/workbench/trial_setup_panel.h"
#include "widgets/experience_map_view.h"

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
};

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
  std::vector<double> gaps;
  QElapsedTimer wall, sinceTick;
  wall.start();
  sinceTick.start();
  QTimer tick;
  tick.setTimerType(Qt::PreciseTimer);
  tick.setInterval(5);
  QEventLoop loop;
  QObject::connect(&tick, &QTimer::timeout, [&] {
    gaps.push_back(sinceTick.nsecsElapsed() / 1e6);
    sinceTick.restart();
    if (wall.elapsed() >= seconds * 1000) loop.quit();
  });
  tick.start();
  loop.exec();
  Stalls result;
  result.steps = controller->stepsShown();
  if (controller->isRunning()) {
    QEventLoop done;
    QObject::connect(controller, &eiha::app::LiveTrialController::trialFinished, &done, &QEventLoop::quit);
    controller->stop();
    done.exec();
  }
  std::vector<double> stalls;
  for (double g : gaps) stalls.push_back(std::max(0.0, g - 5.0));
  std::sort(stalls.begin(), stalls.end());
  if (!stalls.empty()) {
    result.max_ms = stalls.back();
    result.p99_ms = stalls[std::min(stalls.size() - 1, static_cast<size_t>(0.99 * stalls.size()))];
    double sum = 0;
    for (double s : stalls) sum += s;
    result.mean_ms = sum / stalls.size();
  }
  result.samples = static_cast<int64_t>(stalls.size());
  return result;
}

void report(benchmark::State& state, const Stalls& s) {
  state.counters["stall_max_ms"] = s.max_ms;
  state.counters["stall_p99_ms"] = s.p99_ms;
  state.counters["stall_mean_ms"] = s.mean_ms;
  state.counters["probe_samples"] = static_cast<double>(s.samples);
  state.counters["engine_steps"] = static_cast<double>(s.steps);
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
