// Information-distance kernel and neighbour search throughput.
//
// BM_DistanceFast vs BM_DistanceReference: pairs of 107-variable, 20-frame windows per
// second for the integer-count kernel with cached marginals and for the plain
// probability/log2 implementation, measured in the same run (items_per_second).
// BM_NeighbourQuery: one current experience against N stored ones (k = 6, R = 3).

#include <benchmark/benchmark.h>

#include <random>

#include "core/information_distance.h"
#include "core/neighbour_search.h"

using namespace eiha::core;

namespace {

constexpr size_t kVariables = 107;
constexpr size_t kHorizon = 20;

/// Windows shaped like real trial data: about a third of the variables constant in a
/// window (joints at rest, flags), the rest taking a few of the 8 bins.
std::vector<std::vector<uint8_t>> realisticSeries(std::mt19937& rng) {
  std::vector<std::vector<uint8_t>> s(kVariables, std::vector<uint8_t>(kHorizon));
  for (auto& v : s) {
    const unsigned kind = rng() % 3;
    const uint8_t base = static_cast<uint8_t>(rng() % 8);
    for (auto& x : v) x = kind == 0 ? base : static_cast<uint8_t>((base + rng() % (kind == 1 ? 2 : 4)) % 8);
  }
  return s;
}

ExperienceWindow toWindow(const std::vector<std::vector<uint8_t>>& s) {
  std::vector<uint8_t> bins;
  for (const auto& v : s) bins.insert(bins.end(), v.begin(), v.end());
  return ExperienceWindow(kVariables, kHorizon, bins);
}

struct Pool {
  std::vector<std::vector<std::vector<uint8_t>>> series;
  std::vector<ExperienceWindow> windows;
  explicit Pool(size_t n) {
    std::mt19937 rng(42);
    for (size_t i = 0; i < n; ++i) {
      series.push_back(realisticSeries(rng));
      windows.push_back(toWindow(series.back()));
    }
  }
};

const Pool& pool() {
  static const Pool p(256);
  return p;
}

void BM_DistanceFast(benchmark::State& state) {
  const Pool& p = pool();
  size_t i = 0;
  double sink = 0.0;
  for (auto _ : state) {
    sink += InformationDistance::distance(p.windows[i & 255], p.windows[(i * 7 + 3) & 255]);
    ++i;
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_DistanceFast);

void BM_DistanceReference(benchmark::State& state) {
  const Pool& p = pool();
  size_t i = 0;
  double sink = 0.0;
  for (auto _ : state) {
    sink += reference::distance(p.series[i & 255], p.series[(i * 7 + 3) & 255]);
    ++i;
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_DistanceReference);

void BM_NeighbourQuery(benchmark::State& state) {
  const size_t n = static_cast<size_t>(state.range(0));
  std::mt19937 rng(7);
  std::vector<std::unique_ptr<Experience>> experiences;
  LinearScanSearch search;
  for (size_t i = 0; i < n + 1; ++i) {
    auto e = std::make_unique<Experience>();
    e->id = static_cast<ExperienceId>(i + 1);
    e->window = toWindow(realisticSeries(rng));
    if (i < n) search.insert(e.get());
    experiences.push_back(std::move(e));
  }
  const Experience& query = *experiences.back();
  for (auto _ : state) benchmark::DoNotOptimize(search.nearest(query, 6, 3.0, nullptr));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.counters["stored"] = static_cast<double>(n);
}
BENCHMARK(BM_NeighbourQuery)->Arg(100)->Arg(1000)->Arg(10000);

}  // namespace

BENCHMARK_MAIN();
