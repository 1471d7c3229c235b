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
    "                  [--csv FILE] [--png FILE]";

int sweepCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("parameter", "dotted engine parameter, e.g. stm.mem_length_s (keys as in the preset JSON files)")
      .value("values", "comma-separated values, each one condition (numbers, true/false or words)")
      .value("base", "preset or JSON file the parameter is changed in", "stm");
  const RunOptionSet shared{false, false, "30"};
  declareRunOptions(options, shared);
  options.value("csv", "write the table as CSV (one row per value) to this file")
      .value("png", "plot success % of both games against the value into this PNG file");
  if (!options.parse(args, kUsage)) return 0;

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
  const std::optional<std::string> png = options.optional("png");
  const std::unique_ptr<QApplication> application = png ? app::plotApplication() : nullptr;
  config.progress = printTrialProgress;

  const eiha::app::SweepResults results = eiha::app::runSweep(config);
  std::cout << eiha::app::formatSweepTable(results);
  if (const auto csv = options.optional("csv")) {
    std::ofstream file(*csv);
    if (!file) throw std::runtime_error("cannot write " + *csv);
    file << eiha::app::sweepCsv(results);
    if (!file) throw std::runtime_error("cannot write " + *csv);
  }
  if (png) eiha::app::saveSweepPlot(results, QString::fromStdString(*png));
  std::cerr << "wall time " << results.experiment.wall_s << " s\n";
  return 0;
}

const CommandRegistration kRegistration{
    {"sweep", "one engine parameter over a list of values: success rates and learning times per value", sweepCommand}};

}  // namespace
}  // namespace eiha::cli
