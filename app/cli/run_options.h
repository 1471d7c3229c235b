#pragma once

#include <string>
#include <vector>

#include "app/cli/options.h"
#include "app/runtime/experiment.h"

namespace eiha::cli {

/// What a command that runs simulated trials asks for besides trials, minutes, seed,
/// jobs, partner and robot.
struct RunOptionSet {
  bool conditions = true;  ///< --conditions (a sweep builds its own)
  bool perception = true;  ///< --perception
  std::string trialsDefault = "5";
};

/// Declares the shared options of `eiha experiment`, `diagnose` and `sweep`, in one place.
void declareRunOptions(Options& options, const RunOptionSet& set);

/// Reads the shared options into an experiment configuration; UsageError naming the option
/// and the value for anything out of range.
eiha::app::ExperimentConfig experimentConfigFrom(const Options& options, const RunOptionSet& set);

/// "a,b,,c" -> {"a", "b", "c"}.
std::vector<std::string> splitList(const std::string& text);

/// Progress on stderr as "done/total trials": redrawn in place on a terminal, plain lines otherwise (TrialProgress).
void printTrialProgress(int done, int total);

}  // namespace eiha::cli
