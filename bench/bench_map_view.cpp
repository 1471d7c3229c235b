// The experience map with many experiences: handing the view N points (setPoints) and
// rebuilding its cached dot layer (rebuildCache, what a repaint after a data change
// costs), for N within the 20 000-dot budget and beyond it (where an even sample is drawn).
// Offscreen (QT_QPA_PLATFORM=offscreen is set if no platform is given).

#include <benchmark/benchmark.h>

#include <QApplication>
#include <cstdlib>
#include <random>

#include "widgets/experience_map_view.h"

using eiha::widgets::ExperienceMapView;
using eiha::widgets::MapPoint;

namespace {

std::vector<MapPoint> cloud(size_t n) {
  std::mt19937 rng(3);
  std::normal_distribution<double> coordinate(0.0, 1.0);
  std::vector<MapPoint> points(n);
  for (size_t i = 0; i < n; ++i) {
    points[i].id = static_cast<int64_t>(i + 1);
    points[i].x = coordinate(rng);
    points[i].y = coordinate(rng);
    points[i].value = static_cast<double>(i % 200) / 100.0;
    points[i].mass = i % 12;
    points[i].dominantAction = static_cast<int>(i % 11);
  }
  return points;
}

void BM_MapSetPointsAndRebuild(benchmark::State& state) {
  const size_t n = static_cast<size_t>(state.range(0));
  const std::vector<MapPoint> points = cloud(n);
  ExperienceMapView view;
  view.resize(800, 700);
  for (auto _ : state) {
    view.setPoints(points);
    view.rebuildCache();
  }
  state.counters["drawn"] = static_cast<double>(view.drawnPointCount());
}
BENCHMARK(BM_MapSetPointsAndRebuild)->Arg(10000)->Arg(20000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
