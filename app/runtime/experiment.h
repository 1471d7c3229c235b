#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/runtime/diagnostics.h"
#include "app/runtime/trial_runner.h"
#include "app/runtime/trial_shard.h"
#include "core/analysis/turn_analysis.h"

namespace eiha::app {

/// The paper's experiment in simulation: every condition x trial.
struct ExperimentConfig {
  std::vector<std::string> conditions = {"stm", "truncated", "none"};  ///< preset names or JSON files
  int trials = 5;                                                      ///< per condition (the paper: 5)
  double minutes = 10.0;                                               ///< time limit per trial
  uint64_t seed = 1;  ///< master seed; trial i of every condition uses deriveSeed(seed, i)
  int jobs = 1;       ///< worker threads
  eiha::devices::SimPerception perception = eiha::devices::SimPerception::Truth;
  std::string dbPath;                                 ///< record every trial into this study database ("" = none)
  eiha::devices::SimulatedPartnerConfig partner;  ///< the same for every condition (teacher by default)
  std::string robotProfile = "icub";               ///< robot timing profile (TrialRunnerConfig)
  /// Run only this part of the condition-major trial list (same seeds as the whole run).
  TrialShard shard;
  /// What each condition is recorded as (the trial row's condition and TrialResult::condition),
  /// in the order of `conditions`; empty = the condition texts themselves.
  std::vector<std::string> conditionLabels;
  /// The notes recorded with trial `trial` of condition `condition` (index into `conditions`); unset = none.
  std::function<std::string(size_t condition, int trial)> notes;
  /// Attach a DiagnosticsObserver to every trial (TrialResult::diagnostics).
  bool diagnostics = false;
  /// Called after each trial with (done, total), from the worker thread that finished it, serialised.
  std::function<void(int done, int total)> progress;
};

/// What one trial gave.
struct TrialResult {
  std::string condition;
  int trial = 0;  ///< 0-based index within the condition
  uint64_t seed = 0;
  std::string status;       ///< complete, aborted
  std::string outcomeJson;  ///< as sent to trialEnded
  std::array<eiha::core::BehaviourOutcome, eiha::core::kBehaviourCount> outcomes;
  int64_t steps = 0;               ///< agent steps (frames)
  size_t experiences = 0;          ///< experiences alive at the end
  double duration_s = 0.0;         ///< trial length on the session clock
  std::optional<int64_t> trialId;  ///< row in the study database when recorded
  std::string parametersJson;      ///< every engine parameter of the trial, JSON object text (TrialInfo)
  /// Log measurements, when ExperimentConfig::diagnostics.
  std::optional<TrialDiagnostics> diagnostics;
};

/// All trials (of the shard), condition-major in the order of ExperimentConfig::conditions.
struct ExperimentResults {
  ExperimentConfig config;
  std::vector<TrialResult> trials;
  double wall_s = 0.0;  ///< wall-clock time of the whole run
};

/// Runs one simulated trial to the end and summarises it (recording it into
/// `dbPath` when not empty). Throws std::runtime_error on a bad condition or database.
TrialResult runTrial(const TrialRunnerConfig& config, const std::string& dbPath = {},
                     const std::vector<TrialObserver*>& observers = {});

/// Runs the experiment on `jobs` threads. The results do not depend on `jobs`.
ExperimentResults runExperiment(const ExperimentConfig& config);

/// The trial configuration for a condition name ("stm", "truncated", "none" or a JSON file).
TrialRunnerConfig trialConfigFor(const std::string& condition, uint64_t seed, double minutes,
                                    eiha::devices::SimPerception perception);

}  // namespace eiha::app
