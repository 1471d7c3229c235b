// Information-distance kernel and neighbour search throughput.
//
// BM_DistanceFast vs BM_DistanceReference: pairs of 107-variable, 20-frame windows per
// second for the integer-count kernel with cached marginals and for the plain
// probability/log2 implementation, measured in the same run (items_per_second).
// BM_DistanceKernel/<path>: the bit-sliced kernel (the query expanded once, the same 256
// windows packed in blocks of 8) on each instruction-set path this CPU has.
// BM_NeighbourQuery/N/threads: one current experience against N stored ones (k = 6,
// R = 3), exact, with the per-query p50 / p99 / max and the fraction the bound pruned.
// BM_AppendLatency, BM_IndexInsertLatency, BM_SearchInsertLatency: the worst single append
// to the packed storage and insertion into the search's index as the space grows, before
// (doubling arrays, a rehashing hash table) and now (chunks, chunked arrays, a map).

#include <benchmark/benchmark.h>

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <memory>
#include <random>
#include <unordered_map>

#include "core/chunked_array.h"
#include "core/distance_kernel.h"
#include "core/information_distance.h"
#include "core/neighbour_search.h"
#include "core/node_arena.h"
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

/// The packed storage as it grew before (std::vector, doubling), for the same-run baseline
/// of BM_AppendLatency: WindowBlocks::append of the previous build, its packing and its
/// three per-block resizes (overflow lists left out: these windows have none).
class DoublingWindowBlocks {
 public:
  DoublingWindowBlocks(size_t variables, size_t horizon) : variables_(variables), horizon_(horizon) {}
  void append(const ExperienceWindow& window) {
    if (count_ % kernel::kLanes == 0) {
      words_.resize(words_.size() + variables_ * kernel::kLanes, 0);
      quantised_.resize(quantised_.size() + variables_ * kernel::kLanes, 0);
      overflowStart_.resize(overflowStart_.size() + kernel::kLanes, 0xFFFFFFFFu);
    }
    const size_t block = count_ / kernel::kLanes, lane = count_ % kernel::kLanes;
    const double scale = kernel::quantisationScale(horizon_);
    for (size_t k = 0; k < variables_; ++k) {
      const size_t nb = window.maskCount(k);
      const uint64_t* m = window.masksBegin(k);
      uint64_t word = 0;
      for (size_t t = 0; t < nb; ++t) {
        if (t & 1u) word |= m[t];
        if (t & 2u) word |= m[t] << kernel::kHighPlaneShift;
        word |= uint64_t{1} << (kernel::kPresenceShift + window.at(k, static_cast<size_t>(__builtin_ctzll(m[t]))));
      }
      const size_t at = (block * variables_ + k) * kernel::kLanes + lane;
      words_[at] = word;
      quantised_[at] = static_cast<uint8_t>(std::lround(window.marginalTerm(k) * scale));
    }
    overflowStart_[count_] = 0xFFFFFFFFu;
    ++count_;
  }

 private:
  size_t variables_, horizon_, count_ = 0;
  std::vector<uint64_t> words_;
  std::vector<uint8_t> quantised_;
  std::vector<uint32_t> overflowStart_;
};

/// CPU time of the calling thread, ms (page faults included: they are system time).
double threadCpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

/// The median, the 99.9th percentile and the worst of `ms` (the worst's index as max_at) as
/// counters of `state`.
void latencyCounters(benchmark::State& state, const std::vector<double>& ms) {
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  state.counters["p50_us"] = 1e3 * sorted[sorted.size() / 2];
  state.counters["p999_us"] = 1e3 * sorted[std::min(sorted.size() - 1, sorted.size() * 999 / 1000)];
  state.counters["max_ms"] = sorted.back();
  const auto worst = std::max_element(ms.begin(), ms.end());
  state.counters["max_at"] = static_cast<double>(worst - ms.begin());
}

/// BM_AppendLatency/N/chunked: the CPU time of each of N appends of a 107-variable window to
/// the packed storage, growing by doubling as before (chunked = 0: a copy of the previous
/// class) or in chunks (1: WindowBlocks); N just past a power of two windows, so that the
/// doubling run crosses its largest growth point last. max_ms is the worst single append,
/// max_at its index; growth_max_ms the worst append at a growth point (doubling: the first
/// window of block 2^i, where the arrays reallocate; chunked: the first window of a chunk).
void BM_AppendLatency(benchmark::State& state) {
  const size_t n = static_cast<size_t>(state.range(0));
  const bool chunked = state.range(1) != 0;
  state.SetLabel(chunked ? "chunked" : "doubling");
  const Pool& p = pool();
  std::vector<double> ms(n);
  for (auto _ : state) {
    std::unique_ptr<DoublingWindowBlocks> doubling;
    std::unique_ptr<kernel::WindowBlocks> chunks;
    if (chunked)
      chunks = std::make_unique<kernel::WindowBlocks>(kVariables, kHorizon);
    else
      doubling = std::make_unique<DoublingWindowBlocks>(kVariables, kHorizon);
    for (size_t i = 0; i < n; ++i) {
      const ExperienceWindow& w = p.windows[i & 255];
      const double t0 = threadCpu_ms();
      if (chunked)
        chunks->append(w);
      else
        doubling->append(w);
      ms[i] = threadCpu_ms() - t0;
    }
    state.PauseTiming();
    doubling.reset();
    chunks.reset();
    state.ResumeTiming();
  }
  latencyCounters(state, ms);
  double growthMax = 0.0;
  for (size_t i = 0; i < n; i += kernel::kLanes) {
    const size_t block = i / kernel::kLanes;
    const bool growth = chunked ? i % (kernel::kChunkBlocks * kernel::kLanes) == 0 : (block & (block - 1)) == 0;
    if (growth) growthMax = std::max(growthMax, ms[i]);
  }
  state.counters["growth_max_ms"] = growthMax;
  state.counters["stored"] = static_cast<double>(n);
}
BENCHMARK(BM_AppendLatency)
    ->ArgsProduct({{65536 + 8, 131072 + 8, 262144 + 8, 524288 + 8, 1048576 + 8}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

/// BM_IndexInsertLatency/N/kind: the CPU time of each of N insertions into the search's
/// per-experience index, as before (kind 0: two std::vectors and an unordered_map id -> slot,
/// which doubles and rehashes) and now (1: two ChunkedArrays and a std::map with its nodes
/// in a NodeArena).
void BM_IndexInsertLatency(benchmark::State& state) {
  const size_t n = static_cast<size_t>(state.range(0));
  const bool now = state.range(1) != 0;
  state.SetLabel(now ? "chunked+map" : "vector+unordered_map");
  std::vector<double> ms(n);
  std::vector<Experience> experiences(1);
  for (auto _ : state) {
    std::vector<const Experience*> slotsBefore;
    std::vector<ExperienceId> idsBefore;
    std::unordered_map<ExperienceId, size_t> slotOfBefore;
    ChunkedArray<const Experience*> slots;
    ChunkedArray<ExperienceId> ids;
    NodeArena nodes;
    using Allocator = ArenaAllocator<std::pair<const ExperienceId, size_t>>;
    std::map<ExperienceId, size_t, std::less<ExperienceId>, Allocator> slotOf{Allocator(&nodes)};
    for (size_t i = 0; i < n; ++i) {
      const ExperienceId id = static_cast<ExperienceId>(i + 1);
      const double t0 = threadCpu_ms();
      if (now) {
        slotOf[id] = slots.size();
        slots.push_back(&experiences[0]);
        ids.push_back(id);
      } else {
        slotOfBefore[id] = slotsBefore.size();
        slotsBefore.push_back(&experiences[0]);
        idsBefore.push_back(id);
      }
      ms[i] = threadCpu_ms() - t0;
    }
    state.PauseTiming();
    slotOfBefore.clear();
    slotOf.clear();
    state.ResumeTiming();
  }
  latencyCounters(state, ms);
  state.counters["stored"] = static_cast<double>(n);
}
BENCHMARK(BM_IndexInsertLatency)
    ->ArgsProduct({{131072 + 8, 1048576 + 8}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

/// BM_SearchInsertLatency/N: the CPU time of each of N LinearScanSearch::insert calls (the
/// packing, the chunked storage and the index together), experiences made beforehand.
void BM_SearchInsertLatency(benchmark::State& state) {
  const size_t n = static_cast<size_t>(state.range(0));
  const Pool& p = pool();
  std::vector<double> ms(n);
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<std::unique_ptr<Experience>> stored;
    stored.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      auto e = std::make_unique<Experience>();
      e->id = static_cast<ExperienceId>(i + 1);
      e->window = p.windows[i & 255];
      stored.push_back(std::move(e));
    }
    LinearScanSearch search;
    state.ResumeTiming();
    for (size_t i = 0; i < n; ++i) {
      const double t0 = threadCpu_ms();
      search.insert(stored[i].get());
      ms[i] = threadCpu_ms() - t0;
    }
  }
  latencyCounters(state, ms);
  state.counters["stored"] = static_cast<double>(n);
}
BENCHMARK(BM_SearchInsertLatency)->Arg(131072 + 8)->Iterations(1)->Unit(benchmark::kMillisecond);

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
