// eiha experiment: the paper's experiment in simulation, headless.

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/cli/run_options.h"
#include "app/runtime/diagnostics.h"
#include "app/runtime/experiment.h"
#include "app/runtime/outcome.h"
#include "app/runtime/trial_progress.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha experiment [--conditions stm,truncated,none] [--trials N] [--minutes 10] [--seed S]\n"
    "                       [--jobs J] [--perception truth|real] [--partner teacher|naive] [--robot icub|fast]\n"
    "                       [--db FILE] [--csv FILE] [--samples 1000] [--diagnostics DIR]\n"
    "                       [--shard I/N]";

int experimentCommand(const std::vector<std::string>& args) {
  Options options;
  declareRunOptions(options, {});
  options.value("samples", "permutation-test samples", "1000")
      .value("db", std::string("record every trial into this ") + kDatabaseHelp)
      .value("csv", "write one row per trial to this CSV file")
      .value("shard", "run only part I of N of the trial list (same seeds as the whole run); merge with eiha merge")
      .value("diagnostics",
             "write the log measurements (diagnostics_trials.csv, diagnostics_conditions.csv, "
             "diagnostics.txt) into this directory");
  if (!options.parse(args, kUsage)) return 0;

  eiha::app::ExperimentConfig config = experimentConfigFrom(options, {});
  const int samples = options.getInt("samples");
  if (samples < 1) throw UsageError("--samples must be >= 1");
  config.dbPath = databaseOption(options, "");
  const std::optional<std::string> diagnosticsDir = options.optional("diagnostics");
  config.diagnostics = diagnosticsDir.has_value();
  if (const auto shard = options.optional("shard")) {
    try {
      config.shard = eiha::app::TrialShard::parse(*shard);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--shard: ") + e.what());
    }
  }
  // A bar redrawn in place on a terminal; plain lines into a pipe or log file.
  eiha::app::TrialProgress progress(std::cerr, eiha::app::TrialProgress::stderrIsTerminal());
  config.progress = [&progress](int done, int total) { progress(done, total); };
  const size_t all = static_cast<size_t>(config.trials) * config.conditions.size();
  progress(0, static_cast<int>(config.shard.end(all) - config.shard.begin(all)));

  const eiha::app::ExperimentResults results = eiha::app::runExperiment(config);
  std::cout << eiha::app::formatExperimentTables(results, samples, config.seed);
  if (const auto csv = options.optional("csv")) {
    std::ofstream file(*csv);
    if (!file) throw std::runtime_error("cannot write " + *csv);
    file << eiha::app::experimentCsv(results);
    if (!file) throw std::runtime_error("cannot write " + *csv);
  }
  if (diagnosticsDir) eiha::app::writeDiagnosticsFiles(results, *diagnosticsDir);
  std::cerr << "wall time " << results.wall_s << " s\n";
  return 0;
}

const CommandRegistration kRegistration{
    {"experiment", "the paper's experiment: conditions x trials, success rates, learning times, statistics",
     experimentCommand}};

}  // namespace
}  // namespace eiha::cli
