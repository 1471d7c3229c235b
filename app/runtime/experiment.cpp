#include "app/runtime/experiment.h"

#include <QString>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "app/runtime/parameters_json.h"
#include "app/runtime/trial_recording.h"

namespace eiha::app {

TrialRunnerConfig trialConfigFor(const std::string& condition, uint64_t seed, double minutes,
                                    eiha::devices::SimPerception perception) {
  TrialRunnerConfig config;
  config.parameters = loadPreset(QString::fromStdString(condition));
  const auto names = eiha::core::EngineParameters::presetNames();
  config.condition = std::find(names.begin(), names.end(), condition) != names.end() ? condition : "custom";
  config.seed = seed;
  config.timeLimit_s = minutes * 60.0;
  config.sensors.perception = perception;
  return config;
}

TrialResult runTrial(const TrialRunnerConfig& config, const std::string& dbPath,
                     const std::vector<TrialObserver*>& observers) {
  TrialRunner trial(config);
  std::unique_ptr<TrialObserver> recorder;
  if (!dbPath.empty()) {
    recorder = makeTrialRecorder(dbPath);
    trial.addObserver(recorder.get());
  }
  for (TrialObserver* o : observers) trial.addObserver(o);
  if (auto* recording = dynamic_cast<TrialRecording*>(recorder.get()))
    trial.setBeforeEnd(
        [recording](const TrialRunner& t) { recording->recordFinalExperiences(t.agent().experiences()); });
  trial.runToEnd();
  const TrialEnd& end = *trial.end();
  TrialResult result;
  result.condition = config.condition;
  result.seed = config.seed;
  result.status = end.status;
  result.outcomeJson = end.outcomeJson;
  result.outcomes = trial.turns().outcomes;
  result.steps = trial.agent().steps();
  result.experiences = trial.agent().experiences().size();
  result.duration_s = static_cast<double>(end.endedAt_ms) / 1000.0;
  result.parametersJson = trial.info().parametersJson;
  if (auto* recording = dynamic_cast<TrialRecording*>(recorder.get())) {
    result.trialId = recording->trialId();
    if (!recording->flush() || recording->failure())
      throw std::runtime_error("recording into " + dbPath +
                               " failed: " + recording->failure().value_or("unknown error"));
  }
  return result;
}

ExperimentResults runExperiment(const ExperimentConfig& config) {
  const auto wallStart = std::chrono::steady_clock::now();
  ExperimentResults results;
  results.config = config;
  std::vector<TrialRunnerConfig> configs;
  std::vector<int> indices;  // of each trial within its condition
  if (!config.conditionLabels.empty() && config.conditionLabels.size() != config.conditions.size())
    throw std::invalid_argument("experiment: " + std::to_string(config.conditionLabels.size()) + " labels for " +
                                std::to_string(config.conditions.size()) + " conditions");
  for (size_t k = 0; k < config.conditions.size(); ++k) {
    const std::string& condition = config.conditions[k];
    for (int i = 0; i < config.trials; ++i) {
      TrialRunnerConfig c = trialConfigFor(condition, eiha::core::deriveSeed(config.seed, static_cast<uint64_t>(i)),
                                              config.minutes, config.perception);
      c.partner = config.partner;
      c.robotProfile = config.robotProfile;
      c.condition = config.conditionLabels.empty() ? condition : config.conditionLabels[k];
      if (config.notes) c.notes = config.notes(k, i);
      configs.push_back(std::move(c));
      indices.push_back(i);
    }
  }
  const size_t first = config.shard.begin(configs.size()), last = config.shard.end(configs.size());
  configs = std::vector<TrialRunnerConfig>(configs.begin() + static_cast<std::ptrdiff_t>(first),
                                              configs.begin() + static_cast<std::ptrdiff_t>(last));
  indices = std::vector<int>(indices.begin() + static_cast<std::ptrdiff_t>(first),
                             indices.begin() + static_cast<std::ptrdiff_t>(last));
  results.trials.resize(configs.size());
  std::atomic<size_t> next{0};
  std::mutex progressMutex;
  int done = 0;
  std::exception_ptr failure;
  auto worker = [&] {
    for (size_t i = next++; i < configs.size(); i = next++) {
      try {
        DiagnosticsObserver diagnostics;
        std::vector<TrialObserver*> observers;
        if (config.diagnostics) observers.push_back(&diagnostics);
        TrialResult r = runTrial(configs[i], config.dbPath, observers);
        r.trial = indices[i];
        if (config.diagnostics && diagnostics.result()) {
          r.diagnostics = diagnostics.result();
          r.diagnostics->trial = r.trial;
        }
        results.trials[i] = std::move(r);
      } catch (...) {
        std::lock_guard lock(progressMutex);
        if (!failure) failure = std::current_exception();
        next = configs.size();
        return;
      }
      std::lock_guard lock(progressMutex);
      ++done;
      if (config.progress) config.progress(done, static_cast<int>(configs.size()));
    }
  };
  const int jobs = std::max(1, std::min<int>(config.jobs, static_cast<int>(configs.size())));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  results.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return results;
}

}  // namespace eiha::app
