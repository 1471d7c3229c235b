// Information-distance kernel and neighbour search throughput.
//
// BM_DistanceFast vs BM_DistanceReference: pairs of 107-variable, 20-frame windows per
// second for the integer-count kernel with cached marginals and for the plain
// probability/log2 implementation, measured in the same run (items_per_second).
// BM_DistanceKernel/<path>: the bit-sliced kernel (the query expanded once, the same 256
// windows packed in blocks of 8) on each instruction-set path this CPU has.
// BM_NeighbourQuery/N/threads: one current experience against N stored ones (k = 6,
// R = 3), exact, with the per-query p50 / p99 / max and the fraction the bound pruned.

#include <benchmark/benchmark.h>

#include <malloc.h>

#include <algorithm>
#include <ctime>
#include <random>

#include "core/distance_kernel.h"
#include "core/information_distance.h"
#include "core/neighbour_search.h"
#include "tests/support/reference_distance.h"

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

void BM_DistanceKernel(benchmark::State& state) {
  const auto path = static_cast<kernel::Path>(state.range(0));
  state.SetLabel(kernel::pathName(path));
  if (!kernel::unsupportedReason(path).empty()) {
    state.SkipWithError(kernel::unsupportedReason(path).c_str());
    return;
  }
  // The pool's 256 windows packed in 32 blocks; each query (expanded once) against all of them.
  const Pool& p = pool();
  kernel::WindowBlocks blocks(kVariables, kHorizon);
  for (const ExperienceWindow& w : p.windows) blocks.append(w);
  std::vector<kernel::ExpandedQuery> queries;
  for (const ExperienceWindow& w : p.windows) queries.emplace_back(w);
  const kernel::WindowBlocks::View view = blocks.view();
  std::vector<double> scratch(2 * kernel::kLanes * kVariables);
  double out[kernel::kLanes];
  size_t i = 0;
  double sink = 0.0;
  for (auto _ : state) {
    const kernel::ExpandedQuery& q = queries[(i / blocks.blocks()) & 255];
    kernel::blockDistances(path, q, view, i % blocks.blocks(), out, scratch.data());
    sink += out[0];
    ++i;
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kernel::kLanes));
}
BENCHMARK(BM_DistanceKernel)
    ->Arg(static_cast<int>(kernel::Path::Portable))
    ->Arg(static_cast<int>(kernel::Path::Popcnt))
    ->Arg(static_cast<int>(kernel::Path::Avx2))
    ->Arg(static_cast<int>(kernel::Path::Avx512));

/// Heap bytes in use (glibc: allocated chunks plus mmapped blocks), so that memory freed by
/// an earlier benchmark and reused does not hide the growth.
double heapBytesInUse() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks) + static_cast<double>(m.hblkhd);
}

/// N stored experiences (inserted into the search, which packs their windows: the packed
/// record is then an experience's only window) and 64 queries. Beyond 4 096 the windows
/// repeat (setting up a million distinct ones takes minutes); the scan's work does not
/// depend on that. `heapPerExperience`: the growth of the heap in use while the N
/// experiences were made and inserted, per experience (everything: the Experience objects,
/// their packed windows, the search's index).
struct StoredSpace {
  std::vector<std::unique_ptr<Experience>> stored;
  std::vector<std::unique_ptr<Experience>> queries;
  LinearScanSearch search;
  double heapPerExperience = 0.0;
  StoredSpace(size_t n, int threads) : search(LinearScanOptions{threads, true, kernel::selectedPath()}) {
    std::mt19937 rng(7);
    std::vector<ExperienceWindow> distinct;
    for (size_t i = 0; i < 4096; ++i) distinct.push_back(toWindow(realisticSeries(rng)));
    stored.reserve(n);
    const double before = heapBytesInUse();
    for (size_t i = 0; i < n; ++i) {
      auto e = std::make_unique<Experience>();
      e->id = static_cast<ExperienceId>(i + 1);
      e->window = distinct[i % distinct.size()];  // 4 096 distinct windows, repeated beyond
      search.insert(e.get());
      stored.push_back(std::move(e));
    }
    heapPerExperience = (heapBytesInUse() - before) / static_cast<double>(n);
    for (size_t i = 0; i < 64; ++i) {
      auto e = std::make_unique<Experience>();
      e->id = static_cast<ExperienceId>(n + i + 1);
      e->window = toWindow(realisticSeries(rng));
      queries.push_back(std::move(e));
    }
  }
};

/// CPU time of the whole process so far, ms (all threads).
double processCpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// Per-query percentiles are of CPU time (the machine is shared, so wall time mostly
// measures the other builds); with two threads, of the CPU time of both divided by two,
// which is the query's latency when the two threads run side by side.
void BM_NeighbourQuery(benchmark::State& state) {
  const size_t n = static_cast<size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  StoredSpace space(n, threads);
  std::vector<double> ms;
  size_t q = 0;
  for (auto _ : state) {
    const double t0 = processCpu_ms();
    benchmark::DoNotOptimize(space.search.nearest(*space.queries[q++ % 64], 6, 3.0, nullptr));
    ms.push_back((processCpu_ms() - t0) / (n >= 2 * LinearScanOptions::kMinPerThread ? threads : 1));
  }
  std::sort(ms.begin(), ms.end());
  auto at = [&](double f) {
    return ms[std::min(ms.size() - 1, static_cast<size_t>(f * static_cast<double>(ms.size())))];
  };
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.counters["stored"] = static_cast<double>(n);
  state.counters["p50_ms"] = at(0.50);
  state.counters["p99_ms"] = at(0.99);
  state.counters["max_ms"] = ms.back();
  const SearchStatistics& statistics = space.search.statistics();
  state.counters["pruned"] = statistics.prunedFraction();
  state.counters["blocks_skipped"] =
      statistics.blocks ? static_cast<double>(statistics.blocksSkipped) / static_cast<double>(statistics.blocks) : 0.0;
  state.counters["bytes_per_exp"] = space.search.packedBytesPerExperience();
  state.counters["heap_per_exp"] = space.heapPerExperience;
}
BENCHMARK(BM_NeighbourQuery)
    ->Args({100, 1})
    ->Args({1000, 1})
    ->Args({10000, 1})
    ->Args({100000, 1})
    ->Args({100000, 2})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

/// The previous search (InformationDistance on every stored window) as the same-run baseline.
void BM_NeighbourQueryUnpacked(benchmark::State& state) {
  const size_t n = static_cast<size_t>(state.range(0));
  std::mt19937 rng(7);
  std::vector<std::unique_ptr<Experience>> experiences;
  for (size_t i = 0; i < n + 1; ++i) {
    auto e = std::make_unique<Experience>();
    e->id = static_cast<ExperienceId>(i + 1);
    e->window = toWindow(realisticSeries(rng));
    experiences.push_back(std::move(e));
  }
  const Experience& query = *experiences.back();
  for (auto _ : state) {
    std::vector<SearchHit> hits;
    for (size_t i = 0; i < n; ++i) {
      const double d = InformationDistance::distance(*query.window.held(), *experiences[i]->window.held());
      if (d < 3.0) hits.push_back({experiences[i].get(), d});
    }
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_NeighbourQueryUnpacked)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
