// The experience map at scale: placing one new experience (its distances to the
// landmarks, then the triangulation) and re-embedding 5 000 experiences (landmark
// distances, fit, every point's distances, projection), with the packed kernel
// (LandmarkWindows) against InformationDistance one pair at a time (same run).
// Windows: 107 variables, h = 20, shaped like trial data (see bench_core_distance).

#include <benchmark/benchmark.h>

#include <random>

#include "core/analysis/landmark_mds.h"
#include "core/information_distance.h"

using namespace eiha::core;

namespace {

constexpr size_t kVariables = 107;
constexpr size_t kHorizon = 20;
constexpr int kLandmarks = 24;  // the workbench's projector default

ExperienceWindow realisticWindow(std::mt19937& rng) {
  std::vector<uint8_t> bins(kVariables * kHorizon);
  for (size_t k = 0; k < kVariables; ++k) {
    const unsigned kind = rng() % 3;
    const uint8_t base = static_cast<uint8_t>(rng() % 8);
    for (size_t j = 0; j < kHorizon; ++j)
      bins[k * kHorizon + j] =
          kind == 0 ? base : static_cast<uint8_t>((base + rng() % (kind == 1 ? 2 : 4)) % 8);
  }
  return ExperienceWindow(kVariables, kHorizon, bins);
}

struct MapData {
  std::vector<ExperienceWindow> landmarks, points;
  MapData() {
    std::mt19937 rng(11);
    for (int i = 0; i < kLandmarks; ++i) landmarks.push_back(realisticWindow(rng));
    for (int i = 0; i < 5000; ++i) points.push_back(realisticWindow(rng));
  }
};

const MapData& data() {
  static const MapData d;
  return d;
}

Eigen::VectorXd pairwiseDistancesFrom(const ExperienceWindow& w, const std::vector<ExperienceWindow>& landmarks) {
  Eigen::VectorXd d(static_cast<Eigen::Index>(landmarks.size()));
  for (size_t i = 0; i < landmarks.size(); ++i) d(static_cast<Eigen::Index>(i)) = InformationDistance::distance(w, landmarks[i]);
  return d;
}

/// arg 0: InformationDistance per pair; 1: packed landmarks.
void BM_MapPlaceNewPoint(benchmark::State& state) {
  const MapData& m = data();
  LandmarkWindows packed;
  for (const auto& w : m.landmarks) packed.add(w);
  const auto mds = LandmarkMds::fit(packed.distanceMatrix());
  size_t i = 0;
  for (auto _ : state) {
    const ExperienceWindow& w = m.points[i++ % m.points.size()];
    const Eigen::VectorXd d = state.range(0) ? packed.distancesFrom(w) : pairwiseDistancesFrom(w, m.landmarks);
    benchmark::DoNotOptimize(mds->project(d));
  }
  state.SetLabel(state.range(0) ? "packed landmarks" : "InformationDistance per pair");
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_MapPlaceNewPoint)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_MapReEmbed5000(benchmark::State& state) {
  const MapData& m = data();
  for (auto _ : state) {
    LandmarkWindows packed;
    for (const auto& w : m.landmarks) packed.add(w);
    const auto mds = LandmarkMds::fit(packed.distanceMatrix());
    Eigen::MatrixXd d(static_cast<Eigen::Index>(m.points.size()), kLandmarks);
    for (size_t i = 0; i < m.points.size(); ++i)
      d.row(static_cast<Eigen::Index>(i)) =
          (state.range(0) ? packed.distancesFrom(m.points[i]) : pairwiseDistancesFrom(m.points[i], m.landmarks))
              .transpose();
    benchmark::DoNotOptimize(mds->projectAll(d));
  }
  state.SetLabel(state.range(0) ? "packed landmarks" : "InformationDistance per pair");
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * m.points.size()));
}
BENCHMARK(BM_MapReEmbed5000)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
