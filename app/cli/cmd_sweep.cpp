// eiha sweep: one engine parameter over a list of values, each value one condition of the experiment.

#include <QApplication>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/runtime/sweep.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha sweep --parameter KEY --values V1,V2,... [--base stm|truncated|none|FILE.json] [--trials 30]\n"
    "                  [--minutes 10] [--seed S] [--jobs J] [--partner teacher|naive] [--robot icub|fast]\n"
    "                  [--csv FILE] [--png FILE]";

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

/// A QApplication for the plot (QCustomPlot is a widget). Without a display the
/// offscreen platform is used, so no environment setting is needed.
std::unique_ptr<QApplication> plotApplication() {
  if (QCoreApplication::instance()) return nullptr;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
      qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "eiha";
  static char* argv[] = {name, nullptr};
  return std::make_unique<QApplication>(argc, argv);
}

int sweepCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("parameter", "dotted engine parameter, e.g. stm.mem_length_s (keys as in the preset JSON files)")
      .value("values", "comma-separated values, each one condition (numbers, true/false or words)")
      .value("base", "preset or JSON file the parameter is changed in", "stm")
      .value("trials", "trials per value", "30")
      .value("minutes", "time limit per trial in minutes", "10")
      .value("seed", "master seed (trial i of every value gets the same derived seed)", "1")
      .value("jobs", "trials run in parallel", "1")
      .value("partner", "simulated partner: teacher (the paper's trained teacher) or naive", "teacher")
      .value("robot", "robot timing: icub (the original's durations) or fast", "icub")
      .value("csv", "write the table as CSV (one row per value) to this file")
      .value("png", "plot success % of both games against the value into this PNG file");
  if (!options.parse(args, kUsage)) return 0;

  eiha::app::SweepConfig config;
  config.parameter = options.get("parameter");
  config.values = split(options.get("values"));
  if (config.values.empty()) throw UsageError("--values is empty");
  config.base = options.get("base");
  config.trials = options.getInt("trials");
  if (config.trials < 1) throw UsageError("--trials must be >= 1 (got " + options.get("trials") + ")");
  config.minutes = options.getDouble("minutes");
  if (!(config.minutes > 0)) throw UsageError("--minutes must be > 0 (got " + options.get("minutes") + ")");
  config.seed = parseSeed(options.get("seed"));
  config.jobs = options.getInt("jobs");
  if (config.jobs < 1) throw UsageError("--jobs must be >= 1 (got " + options.get("jobs") + ")");
  config.partner.profile = partnerProfileOption(options);
  config.robotProfile = robotProfileOption(options);
  const std::optional<std::string> png = options.optional("png");
  const std::unique_ptr<QApplication> application = png ? plotApplication() : nullptr;
  config.progress = [](int done, int total) {
    std::cerr << "\r" << done << "/" << total << " trials" << (done == total ? "\n" : "") << std::flush;
  };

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
