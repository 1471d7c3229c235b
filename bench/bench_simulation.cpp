// Speed of the simulated trial: a 10-minute trial in truth mode against real time,
// the paper-sized experiment with 2 jobs, and where a frame's time goes.
#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <chrono>

#include "app/runtime/experiment.h"
#include "app/runtime/trial_runner.h"

using namespace eiha::app;

namespace {

/// Counts selections drawn from the roulette's random candidate (exploration).
struct SelectionCounter : TrialObserver {
  int64_t selections = 0, random = 0;
  void trialStarted(const TrialInfo&, const eiha::core::SensorLayout&) override {}
  void agentStepped(const eiha::core::AgentSnapshot& s) override {
    if (!s.selection) return;
    ++selections;
    random += s.selection->neighbourIndex < 0;
  }
  void eventHappened(const eiha::core::TrialEvent&) override {}
  void trialEnded(const TrialEnd&) override {}
};

void BM_TruthTrial10Minutes(benchmark::State& state) {
  const std::string condition = state.range(0) == 0 ? "stm" : state.range(0) == 1 ? "truncated" : "none";
  double wall = 0.0;
  SelectionCounter counter;
  for (auto _ : state) {
    TrialRunnerConfig config = trialConfigFor(condition, 1, 10.0, eiha::devices::SimPerception::Truth);
    config.stopWhenBothLearned = false;  // always the full 10 minutes
    TrialRunner trial(config);
    trial.addObserver(&counter);
    const auto t0 = std::chrono::steady_clock::now();
    trial.runToEnd();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.counters["experiences"] = static_cast<double>(trial.agent().experiences().size());
  }
  state.counters["realtime_factor"] = 600.0 * static_cast<double>(state.iterations()) / wall;
  state.counters["random_selection_fraction"] =
      counter.selections ? static_cast<double>(counter.random) / counter.selections : 0.0;
  state.SetLabel(condition);
}
BENCHMARK(BM_TruthTrial10Minutes)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

/// Runs the default experiment (stm, truncated, none; teacher; iCub timing) with
/// `state.range(0)` jobs and reports its wall time and simulated seconds.
void runExperimentBenchmark(benchmark::State& state, int trials, uint64_t seed) {
  for (auto _ : state) {
    ExperimentConfig config;
    config.trials = trials;
    config.minutes = 10.0;
    config.seed = seed;
    config.jobs = static_cast<int>(state.range(0));
    const ExperimentResults r = runExperiment(config);
    state.counters["wall_s"] = r.wall_s;
    int64_t frames = 0;
    for (const auto& t : r.trials) frames += t.steps;
    state.counters["simulated_s"] = static_cast<double>(frames) / 10.0;
  }
}

/// The paper-sized experiment: 3 conditions x 5 trials x 10 min.
void BM_PaperExperimentJobs(benchmark::State& state) { runExperimentBenchmark(state, 5, 1); }
BENCHMARK(BM_PaperExperimentJobs)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

/// The evaluation-sized experiment (docs/experiment.md): 3 conditions x 30 trials x 10 min,
/// with 1 and 2 jobs (target: < 60 s with 2 jobs on 2 cores).
void BM_EvaluationExperimentJobs(benchmark::State& state) { runExperimentBenchmark(state, 30, 20261217); }
BENCHMARK(BM_EvaluationExperimentJobs)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

/// One frame of the world alone (robot, partner, rendering, perception), truth vs real.
void BM_WorldSample(benchmark::State& state) {
  eiha::devices::SimSensorParameters sensors;
  sensors.perception = state.range(0) ? eiha::devices::SimPerception::Real : eiha::devices::SimPerception::Truth;
  eiha::devices::SimulatedWorld world(eiha::devices::ActionLibrary::load(), eiha::devices::SimulatedPartnerConfig{}, sensors, 1);
  const auto layout = eiha::core::SensorLayout::paperDefault();
  eiha::core::SensorimotorFrame frame;
  frame.values.assign(layout.size(), 0.0);
  std::vector<eiha::core::TrialEvent> events;
  int64_t t = 0;
  for (auto _ : state) {
    events.clear();
    world.sample(t, layout, frame, events);
    if (world.robot().actionFinished()) world.startAction(t, eiha::core::ActionId::RightArmWave, events);
    t += 100;
  }
  state.SetLabel(state.range(0) ? "real (320x240 render + Haar)" : "truth (64x48 render)");
}
BENCHMARK(BM_WorldSample)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);  // Qt resources (actions.json, the face photograph)
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
