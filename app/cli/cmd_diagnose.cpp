// eiha diagnose: the experiment's trials, measured from their logs (docs/experiment.md, "Diagnostics command").

#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/cli/run_options.h"
#include "app/runtime/diagnostics.h"
#include "app/runtime/experiment.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha diagnose [--conditions stm,truncated,none] [--trials N] [--minutes 10] [--seed S] [--jobs J]\n"
    "                     [--perception truth|real] [--partner teacher|naive] [--robot icub|fast] [--out DIR]";

int diagnoseCommand(const std::vector<std::string>& args) {
  Options options;
  declareRunOptions(options, {});
  options.value("out", "also write diagnostics_trials.csv, diagnostics_conditions.csv and diagnostics.txt here");
  if (!options.parse(args, kUsage)) return 0;

  eiha::app::ExperimentConfig config = experimentConfigFrom(options, {});
  config.diagnostics = true;
  config.progress = printTrialProgress;

  const eiha::app::ExperimentResults results = eiha::app::runExperiment(config);
  std::cout << eiha::app::formatDiagnostics(eiha::app::poolByCondition(results), eiha::app::trialDiagnostics(results));
  if (const auto out = options.optional("out")) eiha::app::writeDiagnosticsFiles(results, *out);
  std::cerr << "wall time " << results.wall_s << " s\n";
  return 0;
}

const CommandRegistration kRegistration{
    {"diagnose", "the experiment's trials measured from their logs: exploration, actions, turns, reward sources",
     diagnoseCommand}};

}  // namespace
}  // namespace eiha::cli
