#include "app/cli/run_options.h"

#include <iostream>
#include <sstream>

#include "app/runtime/trial_progress.h"

namespace eiha::cli {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

void declareRunOptions(Options& options, const RunOptionSet& set) {
  if (set.conditions)
    options.value("conditions", "comma-separated presets or JSON files (the first is the reference for the tests)",
                  "stm,truncated,none");
  options.value("trials", "trials per condition", set.trialsDefault)
      .value("minutes", "time limit per trial in minutes", "10")
      .value("seed", "master seed (trial i of every condition gets the same derived seed)", "1")
      .value("jobs", "trials run in parallel", "1");
  if (set.perception) options.value("perception", "truth or real (Haar detector on the rendered camera)", "truth");
  options.value("partner", "simulated partner: teacher (the paper's trained teacher) or naive", "teacher")
      .value("robot", "robot timing: icub (the original's durations) or fast", "icub");
}

eiha::app::ExperimentConfig experimentConfigFrom(const Options& options, const RunOptionSet& set) {
  eiha::app::ExperimentConfig config;
  if (set.conditions) {
    config.conditions = splitList(options.get("conditions"));
    if (config.conditions.empty()) throw UsageError("--conditions is empty");
  }
  config.trials = options.getInt("trials");
  if (config.trials < 1) throw UsageError("--trials must be >= 1 (got " + options.get("trials") + ")");
  config.minutes = options.getDouble("minutes");
  if (!(config.minutes > 0)) throw UsageError("--minutes must be > 0 (got " + options.get("minutes") + ")");
  config.seed = parseSeed(options.get("seed"));
  config.jobs = options.getInt("jobs");
  if (config.jobs < 1) throw UsageError("--jobs must be >= 1 (got " + options.get("jobs") + ")");
  if (set.perception) {
    const std::string perception = options.get("perception");
    if (perception == "real")
      config.perception = eiha::devices::SimPerception::Real;
    else if (perception != "truth")
      throw UsageError("--perception must be truth or real (got '" + perception + "')");
  }
  config.partner.profile = partnerProfileOption(options);
  config.robotProfile = robotProfileOption(options);
  return config;
}

void declareYarpOptions(Options& options) {
  options.value("robot-camera", "with --robot yarp://...: the eye camera's YARP port (default <prefix>/cam/left; none = simulated)")
      .value("yarp-dialect", "YARP wire dialect of the robot: 3 (YARP 3.x, what iCubs run) or 4", "3");
}

bool realRobotSelected(const Options& options) { return eiha::app::isYarpRobotSpec(options.get("robot")); }

std::string robotProfileOrReal(const Options& options) { return realRobotSelected(options) ? "icub" : robotProfileOption(options); }

void addYarpDevices(const Options& options, eiha::app::DeviceSourceSpec& spec) {
  namespace y = eiha::devices::yarp;
  const auto camera = options.optional("robot-camera");
  if (!realRobotSelected(options)) {
    if (camera) throw UsageError("--robot-camera needs --robot yarp://NAMESERVER[/ROBOT_PREFIX]");
    return;
  }
  try {
    const y::YarpDialect dialect = y::parseDialect(options.get("yarp-dialect"));
    spec.robot = eiha::app::parseYarpRobotSpec(options.get("robot"), dialect);
    if (camera && *camera == "none") return;
    y::YarpCameraConfig cameraConfig;
    cameraConfig.nameServer = spec.robot->nameServer;
    cameraConfig.dialect = dialect;
    cameraConfig.port = camera.value_or(spec.robot->robotPrefix + "/cam/left");
    if (cameraConfig.port.empty() || cameraConfig.port[0] != '/')
      throw std::invalid_argument("--robot-camera '" + cameraConfig.port + "': a YARP port name starts with /");
    spec.robotCamera = cameraConfig;
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
}

void confirmAndMoveToRest(eiha::devices::yarp::YarpRobotBody& body, std::istream& in, std::ostream& out) {
  const auto& config = body.config();
  out << "Connecting to " << config.robotPrefix << " via " << config.nameServer.text() << " (YARP "
      << eiha::devices::yarp::dialectName(config.dialect) << ".x)...\n";
  eiha::app::waitForRobot(body);
  out << "The robot will move to the rest pose at " << config.restSpeed_deg_s << " deg/s. Clear the space around it.\n"
      << "Move now? [y/N] " << std::flush;
  std::string answer;
  std::getline(in, answer);
  if (answer != "y" && answer != "yes") throw std::runtime_error("the robot was not moved (answer '" + answer + "'); no trial run");
  eiha::app::moveRobotToRest(body);
  out << "At the rest pose.\n";
}

void printTrialProgress(int done, int total) {
  static eiha::app::TrialProgress progress(std::cerr, eiha::app::TrialProgress::stderrIsTerminal(),
                                           eiha::app::TrialProgress::Style::Count);
  progress(done, total);
}

}  // namespace eiha::cli
