// eiha diagnose: the experiment's trials, measured from their logs (docs/experiment.md, "Diagnostics command").

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/runtime/diagnostics.h"
#include "app/runtime/experiment.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha diagnose [--conditions stm,truncated,none] [--trials N] [--minutes 10] [--seed S] [--jobs J]\n"
    "                     [--perception truth|real] [--partner teacher|naive] [--robot icub|fast] [--out DIR]";

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

int diagnoseCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("conditions", "comma-separated presets or JSON files", "stm,truncated,none")
      .value("trials", "trials per condition", "5")
      .value("minutes", "time limit per trial in minutes", "10")
      .value("seed", "master seed (trial i of every condition gets the same derived seed)", "1")
      .value("jobs", "trials run in parallel", "1")
      .value("perception", "truth or real (Haar detector on the rendered camera)", "truth")
      .value("partner", "simulated partner: teacher (the paper's trained teacher) or naive", "teacher")
      .value("robot", "robot timing: icub (the original's durations) or fast", "icub")
      .value("out", "also write diagnostics_trials.csv, diagnostics_conditions.csv and diagnostics.txt here");
  if (!options.parse(args, kUsage)) return 0;

  eiha::app::ExperimentConfig config;
  config.conditions = split(options.get("conditions"));
  if (config.conditions.empty()) throw UsageError("--conditions is empty");
  config.trials = options.getInt("trials");
  if (config.trials < 1) throw UsageError("--trials must be >= 1 (got " + options.get("trials") + ")");
  config.minutes = options.getDouble("minutes");
  if (!(config.minutes > 0)) throw UsageError("--minutes must be > 0 (got " + options.get("minutes") + ")");
  config.seed = parseSeed(options.get("seed"));
  config.jobs = options.getInt("jobs");
  if (config.jobs < 1) throw UsageError("--jobs must be >= 1 (got " + options.get("jobs") + ")");
  const std::string perception = options.get("perception");
  if (perception == "real")
    config.perception = eiha::devices::SimPerception::Real;
  else if (perception != "truth")
    throw UsageError("--perception must be truth or real (got '" + perception + "')");
  config.partner.profile = partnerProfileOption(options);
  config.robotProfile = robotProfileOption(options);
  config.diagnostics = true;
  config.progress = [](int done, int total) {
    std::cerr << "\r" << done << "/" << total << " trials" << (done == total ? "\n" : "") << std::flush;
  };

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
