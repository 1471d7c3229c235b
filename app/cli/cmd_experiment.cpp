// eiha experiment: the paper's experiment in simulation, headless.

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/runtime/diagnostics.h"
#include "app/runtime/experiment.h"
#include "app/runtime/outcome.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha experiment [--conditions stm,truncated,none] [--trials N] [--minutes 10] [--seed S]\n"
    "                       [--jobs J] [--perception truth|real] [--partner teacher|naive] [--robot icub|fast]\n"
    "                       [--db FILE] [--csv FILE] [--samples 1000] [--diagnostics DIR]";

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

void drawProgress(int done, int total) {
  const int width = 30, filled = total ? done * width / total : width;
  std::cerr << "\r[" << std::string(static_cast<size_t>(filled), '#')
            << std::string(static_cast<size_t>(width - filled), '.') << "] " << done << "/" << total << " trials"
            << std::flush;
  if (done == total) std::cerr << "\n";
}

int experimentCommand(const std::vector<std::string>& args) {
  Options options;
  options
      .value("conditions", "comma-separated presets (the first is the reference for the tests)", "stm,truncated,none")
      .value("trials", "trials per condition", "5")
      .value("minutes", "time limit per trial in minutes", "10")
      .value("seed", "master seed (trial i of every condition gets the same derived seed)", "1")
      .value("jobs", "trials run in parallel", "1")
      .value("perception", "truth or real (Haar detector on the rendered camera)", "truth")
      .value("samples", "permutation-test samples", "1000")
      .value("partner", "simulated partner: teacher (the paper's trained teacher) or naive", "teacher")
      .value("robot", "robot timing: icub (the original's durations) or fast", "icub")
      .value("db", "record every trial into this study database (SQLite)")
      .value("csv", "write one row per trial to this CSV file")
      .value("diagnostics",
             "write the log measurements (diagnostics_trials.csv, diagnostics_conditions.csv, "
             "diagnostics.txt) into this directory");
  if (!options.parse(args, kUsage)) return 0;

  eiha::app::ExperimentConfig config;
  config.conditions = split(options.get("conditions"));
  if (config.conditions.empty()) throw UsageError("--conditions is empty");
  config.trials = options.getInt("trials");
  if (config.trials < 1) throw UsageError("--trials must be >= 1 (got " + options.get("trials") + ")");
  config.minutes = options.getDouble("minutes");
  if (!(config.minutes > 0)) throw UsageError("--minutes must be > 0 (got " + options.get("minutes") + ")");
  const long long seed = std::stoll(options.get("seed"));
  if (seed < 0) throw UsageError("--seed must be >= 0 (got " + options.get("seed") + ")");
  config.seed = static_cast<uint64_t>(seed);
  config.jobs = options.getInt("jobs");
  if (config.jobs < 1) throw UsageError("--jobs must be >= 1 (got " + options.get("jobs") + ")");
  const std::string perception = options.get("perception");
  if (perception == "real")
    config.perception = eiha::devices::SimPerception::Real;
  else if (perception != "truth")
    throw UsageError("--perception must be truth or real (got '" + perception + "')");
  const int samples = options.getInt("samples");
  if (samples < 1) throw UsageError("--samples must be >= 1");
  config.dbPath = options.optional("db").value_or("");
  config.partner.profile = partnerProfileOption(options);
  config.robotProfile = robotProfileOption(options);
  const std::optional<std::string> diagnosticsDir = options.optional("diagnostics");
  config.diagnostics = diagnosticsDir.has_value();
  config.progress = drawProgress;
  drawProgress(0, config.trials * static_cast<int>(config.conditions.size()));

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
