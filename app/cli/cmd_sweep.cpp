// eiha sweep: one engine parameter over a list of values, each value one condition of the experiment.

#include <QApplication>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/cli/run_options.h"
#include "app/runtime/results_plots.h"
#include "app/runtime/sweep.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha sweep --parameter KEY --values V1,V2,... [--base stm|truncated|none|FILE.json] [--trials 30]\n"
    "                  [--minutes 10] [--seed S] [--jobs J] [--partner teacher|naive] [--robot icub|fast]\n"
    "                  [--db FILE] [--shard I/N] [--csv FILE] [--png FILE]\n"
    "       eiha sweep --from-db FILE [--parameter KEY] [--csv FILE] [--png FILE]";

/// The table on stdout, and the CSV and plot when asked for (the plot needs the QApplication).
void writeSweep(const eiha::app::SweepResults& results, const Options& options) {
  std::cout << eiha::app::formatSweepTable(results);
  if (const auto csv = options.optional("csv")) {
    std::ofstream file(*csv);
    if (!file) throw std::runtime_error("cannot write " + *csv);
    file << eiha::app::sweepCsv(results);
    if (!file) throw std::runtime_error("cannot write " + *csv);
  }
  if (const auto png = options.optional("png")) eiha::app::saveSweepPlot(results, QString::fromStdString(*png));
}

int sweepCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("parameter", "dotted engine parameter, e.g. stm.mem_length_s (keys as in the preset JSON files)")
      .value("values", "comma-separated values, each one condition (numbers, true/false or words)")
      .value("base", "preset or JSON file the parameter is changed in", "stm");
  const RunOptionSet shared{false, false, "30"};
  declareRunOptions(options, shared);
  options.value("db", "record every trial into this study database (condition KEY=VALUE, the sweep in its notes)")
      .value("shard",
             "run only part I of N of the value-major trial list (same seeds as the whole sweep); merge "
             "with eiha merge, print with --from-db")
      .value("from-db",
             "print the tables of the sweep recorded in this database (a whole run or merged shards) "
             "instead of running one")
      .value("csv", "write the table as CSV (one row per value) to this file")
      .value("png", "plot success % of both games against the value into this PNG file");
  if (!options.parse(args, kUsage)) return 0;
  const std::unique_ptr<QApplication> application = options.has("png") ? app::plotApplication() : nullptr;

  if (const auto recorded = options.optional("from-db")) {
    for (const char* running :
         {"values", "base", "trials", "minutes", "seed", "jobs", "partner", "robot", "db", "shard"})
      if (options.has(running))
        throw UsageError(std::string("--from-db prints a recorded sweep: --") + running + " does not go with it");
    const eiha::app::SweepResults results = eiha::app::sweepFromDatabase(*recorded, options.optional("parameter"));
    std::cerr << eiha::app::missingSweepTrials(results);
    writeSweep(results, options);
    return 0;
  }

  eiha::app::SweepConfig config;
  config.parameter = options.get("parameter");
  config.values = splitList(options.get("values"));
  if (config.values.empty()) throw UsageError("--values is empty");
  config.base = options.get("base");
  const eiha::app::ExperimentConfig run = experimentConfigFrom(options, shared);
  config.trials = run.trials;
  config.minutes = run.minutes;
  config.seed = run.seed;
  config.jobs = run.jobs;
  config.partner = run.partner;
  config.robotProfile = run.robotProfile;
  config.dbPath = options.optional("db").value_or("");
  if (const auto shard = options.optional("shard")) {
    try {
      config.shard = eiha::app::TrialShard::parse(*shard);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--shard: ") + e.what());
    }
  }
  config.progress = printTrialProgress;

  const eiha::app::SweepResults results = eiha::app::runSweep(config);
  writeSweep(results, options);
  std::cerr << "wall time " << results.experiment.wall_s << " s\n";
  return 0;
}

const CommandRegistration kRegistration{
    {"sweep", "one engine parameter over a list of values: success rates and learning times per value", sweepCommand}};

}  // namespace
}  // namespace eiha::cli
