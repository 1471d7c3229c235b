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
/// (its conditions are the temporary parameter files, in value order).
struct SweepResults {
  SweepConfig config;
  std::vector<SweepPoint> points;
  ExperimentResults experiment;
};

/// `base` with the dotted parameter `key` set to `valueText` (a JSON literal, or
/// a bare word taken as a string). Goes through parametersToJson /
/// parametersFromJson, so every key works. Throws std::runtime_error naming the
/// key when it is unknown, or the key and the value when the value is of the
/// wrong type or fails EngineParameters::validate().
eiha::core::EngineParameters withParameter(const eiha::core::EngineParameters& base, const std::string& key,
                                           const std::string& valueText);

/// Runs the sweep (parameter files in a temporary directory, removed afterwards).
/// Throws std::runtime_error for a bad parameter, value or base preset (before any trial runs).
SweepResults runSweep(const SweepConfig& config);

/// The table: value, peek-a-boo learned/trials and %, drumming learned/trials and %,
/// mean (SD) learning time of the successful trials per game.
std::string formatSweepTable(const SweepResults& results);
/// The same as CSV, header first, one row per value.
std::string sweepCsv(const SweepResults& results);
/// Plots success % of both games against the value (QCustomPlot) and saves a PNG.
/// Needs a QApplication (offscreen platform is fine). Throws std::runtime_error naming the file on failure.
void saveSweepPlot(const SweepResults& results, const QString& path, int width_px = 800, int height_px = 500);

}  // namespace eiha::app
