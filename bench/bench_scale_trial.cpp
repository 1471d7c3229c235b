// A long simulated trial with forgetting and merging off: does exact EIHA stay real-time
// as the experience space grows to tens of thousands of experiences?
//
//   build/bench/bench_scale_trial [--minutes M] [--seed S]     (default 30 minutes)
//
// Runs one simulated trial (stm preset, teacher partner, truth perception) for M minutes,
// timing every 10 Hz step (simulated world + engine), then replays the recorded quantised
// frames through a bare ExperienceSpace with the same parameters, timing each addFrame
// (the engine's experience-space step, where the neighbour queries are), and prints both
// distributions per stretch of the trial, the fraction of candidates the lower bound
// pruned during the trial, and query times on the final recorded space. Step figures are
// CPU times of the stepping thread (the machine is shared); query figures are wall times.

#include <QCoreApplication>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/runtime/experiment.h"
#include "app/runtime/trial_runner.h"
#include "core/experience_space.h"

using namespace eiha::app;
using namespace eiha::core;

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// CPU time of the calling thread, ms (on a shared machine the wall time of a step mostly
/// measures the other processes; the CPU time is what the step costs).
double threadCpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

/// Keeps what the experience space was fed at every step.
struct FrameRecorder : TrialObserver {
  struct Fed {
    std::vector<uint8_t> quantised;
    double reward;
    ActionId executing;
  };
  std::vector<Fed> frames;
  void trialStarted(const TrialInfo&, const SensorLayout&) override {}
  void agentStepped(const AgentSnapshot& s) override { frames.push_back({s.quantised, s.reward, s.executing}); }
  void eventHappened(const TrialEvent&) override {}
  void trialEnded(const TrialEnd&) override {}
};

/// p50 / p99 / p99.9 / max of `ms`, printed on one line.
void printDistribution(const char* what, std::vector<double> ms) {
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  auto at = [&](double f) {
    return ms[std::min(ms.size() - 1, static_cast<size_t>(f * static_cast<double>(ms.size())))];
  };
  const size_t over = static_cast<size_t>(std::count_if(ms.begin(), ms.end(), [](double v) { return v >= 100.0; }));
  std::printf("  %-34s n %7zu  p50 %8.3f  p99 %8.3f  p99.9 %8.3f  max %8.3f ms  (>= 100 ms: %zu)\n", what, ms.size(),
              at(0.5), at(0.99), at(0.999), ms.back(), over);
}

/// How many steps fall in each band of cost (a coarse histogram of `ms`).
void printHistogram(const std::vector<double>& ms) {
  const double edges[] = {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0};
  constexpr size_t kBands = sizeof edges / sizeof edges[0] + 1;
  size_t counts[kBands] = {};
  for (double v : ms)
    counts[static_cast<size_t>(std::upper_bound(std::begin(edges), std::end(edges), v) - std::begin(edges))]++;
  std::printf("  histogram:");
  for (size_t b = 0; b < kBands; ++b) {
    if (b == 0)
      std::printf(" < %.1f ms: %zu", edges[0], counts[b]);
    else if (b + 1 == kBands)
      std::printf(", >= %.0f ms: %zu", edges[b - 1], counts[b]);
    else
      std::printf(", %.1f-%.1f: %zu", edges[b - 1], edges[b], counts[b]);
  }
  std::printf("\n");
}

/// Per stretch of `stretchSteps` steps: the distribution of that stretch.
void printByStretch(const char* title, const std::vector<double>& ms, size_t stretchSteps) {
  std::printf("%s\n", title);
  for (size_t begin = 0; begin < ms.size(); begin += stretchSteps) {
    const size_t end = std::min(ms.size(), begin + stretchSteps);
    char label[64];
    std::snprintf(label, sizeof label, "minutes %5.1f - %5.1f", begin / 600.0, end / 600.0);
    printDistribution(label, std::vector<double>(ms.begin() + static_cast<std::ptrdiff_t>(begin),
                                                 ms.begin() + static_cast<std::ptrdiff_t>(end)));
  }
  printDistribution("whole trial", ms);
  printHistogram(ms);
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  double minutes = 30.0;
  uint64_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--minutes") && i + 1 < argc) {
      minutes = std::stod(argv[++i]);
    } else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      seed = std::stoull(argv[++i]);
    } else {
      std::fprintf(stderr, "Usage: %s [--minutes M] [--seed S]\n", argv[0]);
      return 2;
    }
  }
  if (!(minutes > 0.0)) {
    std::fprintf(stderr, "--minutes must be positive\n");
    return 2;
  }

  TrialRunnerConfig config = trialConfigFor("stm", seed, minutes, eiha::devices::SimPerception::Truth);
  config.stopWhenBothLearned = false;
  config.parameters.experience.forgetEnabled = false;
  config.parameters.experience.mergeEnabled = false;
  TrialRunner trial(config);
  FrameRecorder recorder;
  trial.addObserver(&recorder);
  std::vector<double> stepMs, stepCpuMs;
  const auto trialStart = Clock::now();
  for (;;) {
    const auto t0 = Clock::now();
    const double c0 = threadCpu_ms();
    if (!trial.stepFrame()) break;
    stepCpuMs.push_back(threadCpu_ms() - c0);
    stepMs.push_back(msSince(t0));
  }
  const double trialWall_s = msSince(trialStart) / 1000.0;
  const ExperienceSpace& recorded = trial.agent().experiences();
  std::printf("simulated trial: %.1f minutes, %zu steps, %zu experiences at the end, %.1f s wall (%.1fx real time)\n",
              minutes, stepMs.size(), recorded.size(), trialWall_s, minutes * 60.0 / trialWall_s);
  std::printf("distance kernel: %s\n", kernel::pathName(kernel::selectedPath()));
  const size_t stretch = std::max<size_t>(600, static_cast<size_t>(minutes * 600.0 / 6.0));
  printByStretch("step CPU time (simulated world + engine):", stepCpuMs, stretch);
  printByStretch("step wall time (simulated world + engine):", stepMs, stretch);
  if (const auto* search = dynamic_cast<const LinearScanSearch*>(&recorded.search())) {
    const SearchStatistics& s = search->statistics();
    std::printf("queries during the trial: %llu, candidates %llu, pruned by the lower bound %.1f %%\n",
                static_cast<unsigned long long>(s.queries), static_cast<unsigned long long>(s.candidates),
                100.0 * s.prunedFraction());
    std::printf("packed window storage: %.0f bytes per experience\n", search->packedBytesPerExperience());
  }

  // Replay: the experience-space step alone, on the frames the trial fed it.
  ExperienceSpace replay(config.parameters.experience,
                         recorder.frames.empty() ? 0 : recorder.frames[0].quantised.size());
  std::vector<double> spaceMs;
  for (size_t step = 0; step < recorder.frames.size(); ++step) {
    const auto& f = recorder.frames[step];
    const double c0 = threadCpu_ms();
    replay.addFrame(static_cast<int64_t>(step), f.quantised, f.reward, f.executing);
    spaceMs.push_back(threadCpu_ms() - c0);
  }
  std::printf("replayed experience space: %zu experiences (trial: %zu)\n", replay.size(), recorded.size());
  printByStretch("experience-space step, CPU time (engine, one thread):", spaceMs, stretch);

  // Queries on the final recorded space: random members as queries, k = 6, R = 3.
  const std::vector<const Experience*> all = recorded.experiences();
  if (all.empty()) return 0;
  std::mt19937 rng(5);
  std::vector<const Experience*> queries;
  for (int i = 0; i < 200; ++i) queries.push_back(all[rng() % all.size()]);
  std::printf("queries on the recorded space (%zu experiences, k = 6, R = 3):\n", all.size());
  for (int threads : {1, 2}) {
    for (bool bound : {false, true}) {
      LinearScanSearch search(LinearScanOptions{threads, bound, kernel::selectedPath()});
      for (const Experience* e : all) search.insert(e);
      std::vector<double> ms;
      for (const Experience* q : queries) {
        const auto t0 = Clock::now();
        const auto hits = search.nearest(*q, 6, 3.0, nullptr);
        ms.push_back(msSince(t0));
        if (hits.size() > 6) return 1;
      }
      // Wall time: with two threads the helper's CPU time is not the calling thread's.
      char label[80];
      std::snprintf(label, sizeof label, "%d thread%s, bound %s, pruned %4.1f %%", threads, threads > 1 ? "s" : "",
                    bound ? "on " : "off", 100.0 * search.statistics().prunedFraction());
      printDistribution(label, ms);
    }
  }
  return 0;
}
