#pragma once

#include <QString>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/runtime/experiment.h"
#include "core/engine_parameters.h"

namespace eiha::app {

/// A one-parameter sweep: the base preset with one dotted parameter set to
/// each value in turn, every value run as one condition of one experiment
/// (the same trial seeds deriveSeed(seed, i) for every value).
struct SweepConfig {
  std::string parameter;            ///< dotted key as in parametersToJson, e.g. "stm.mem_length_s"
  std::vector<std::string> values;  ///< as typed: JSON literals (0.5, true, "frame") or bare words (frame)
  std::string base = "stm";         ///< preset name or JSON file (loadPreset)
  int trials = 30;                  ///< per value
  double minutes = 10.0;            ///< time limit per trial
  uint64_t seed = 1;                ///< master seed
  int jobs = 1;                     ///< worker threads
  eiha::devices::SimulatedPartnerConfig partner;
  std::string robotProfile = "icub";
  /// Record every trial into this study database ("" = none), under the condition
  /// sweepCondition(parameter, value) with sweepTrialNotes() as its notes.
  std::string dbPath;
  /// Run only this part of the value-major trial list (value 1's trials 0..trials-1,
  /// then value 2's, ...), with the same seeds as the whole sweep.
  TrialShard shard;
  /// Called after each trial with (done, total) (ExperimentConfig::progress).
  std::function<void(int done, int total)> progress;
};

/// What the trials of one value gave.
struct SweepPoint {
  std::string value;             ///< as given
  std::optional<double> number;  ///< the value as a number (booleans 0 / 1), for plots
  int trials = 0;
  std::array<int, eiha::core::kBehaviourCount> learned{};                        ///< per core::Behaviour
  std::array<std::vector<double>, eiha::core::kBehaviourCount> learningTimes_s;  ///< of the successful trials
};

/// A sweep's results: one point per value, plus the underlying experiment
/// (its conditions are sweepCondition() of each value, in value order).
struct SweepResults {
  SweepConfig config;
  std::vector<SweepPoint> points;
  /// The trials, value-major; from a database only their condition, trial, seed,
  /// status, outcome, trial id and parameters are filled in.
  ExperimentResults experiment;
};

/// `base` with the dotted parameter `key` set to `valueText` (a JSON literal, or
/// a bare word taken as a string). Goes through parametersToJson /
/// parametersFromJson, so every key works. Throws std::runtime_error naming the
/// key when it is unknown, or the key and the value when the value is of the
/// wrong type or fails EngineParameters::validate().
eiha::core::EngineParameters withParameter(const eiha::core::EngineParameters& base, const std::string& key,
                                           const std::string& valueText);

/// Runs the sweep (parameter files in a temporary directory, removed afterwards), or
/// its config.shard part. Throws std::runtime_error for a bad parameter, value or
/// base preset or a value given twice (before any trial runs).
SweepResults runSweep(const SweepConfig& config);

/// The condition a recorded sweep trial carries: "KEY=VALUE", e.g. "stm.mem_length_s=2.5"
/// (so `eiha results` groups the trials by value).
std::string sweepCondition(const std::string& parameter, const std::string& value);
/// The notes a recorded sweep trial carries, one JSON object that names the sweep and
/// the trial's place in it: {"sweep": {"parameter", "values" (all, in order), "value",
/// "value_index" (0-based), "trial" (0-based, seed deriveSeed(seed, trial)), "trials"
/// (per value), "base", "minutes", "seed" (decimal text)}}.
std::string sweepTrialNotes(const SweepConfig& config, size_t valueIndex, int trial);

/// The sweep recorded in a study database (a whole run's, or merged shards'): every
/// ended trial whose notes are sweepTrialNotes(), in value order and trial order, so
/// formatSweepTable / sweepCsv print what the run printed. `parameter` picks one sweep
/// when the database holds several. Values without (all their) trials keep fewer trials.
/// Throws std::runtime_error naming the file when it is missing, or holds no such
/// sweep, several sweeps, or a trial twice.
SweepResults sweepFromDatabase(const std::string& dbPath, const std::optional<std::string>& parameter = {});
/// One line per value with fewer trials than the sweep has per value ("" when none),
/// e.g. "value 2.5: 1 of 2 trials recorded".
std::string missingSweepTrials(const SweepResults& results);

/// The table: value, peek-a-boo learned/trials and %, drumming learned/trials and %,
/// mean (SD) learning time of the successful trials per game.
std::string formatSweepTable(const SweepResults& results);
/// The same as CSV, header first, one row per value.
std::string sweepCsv(const SweepResults& results);
/// Plots success % of both games against the value (QCustomPlot) and saves a PNG.
/// Needs a QApplication (offscreen platform is fine). Throws std::runtime_error naming the file on failure.
void saveSweepPlot(const SweepResults& results, const QString& path, int width_px = 800, int height_px = 500);

}  // namespace eiha::app
