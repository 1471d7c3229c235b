// eiha run: one simulated trial, headless.

#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/cli/run_options.h"
#include "app/runtime/device_sources.h"
#include "app/runtime/experiment.h"
#include "app/runtime/outcome.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha run [--condition stm|truncated|none|FILE.json] [--minutes M] [--seed S]\n"
    "                [--perception truth|real] [--db FILE] [--events FILE.csv]\n"
    "                [--partner teacher|naive] [--robot icub|fast|yarp://NAMESERVER[/PREFIX]]\n"
    "                [--robot-camera PORT|none] [--yarp-dialect 3|4] [--real-time] [--keep-going]";

// ---- Options: declared here, in one place. Real device sources add their flags
// ---- to declareOptions() and build their FrameSource objects in extraSources().
void declareOptions(Options& options) {
  options.value("condition", "engine preset: stm (4 s memory), truncated (1 s), none (no STM), or a JSON file", "stm")
      .value("minutes", "time limit of the trial in minutes", "10")
      .value("seed", "seed of the trial (agent, partner and sensor noise derive from it)", "1")
      .value("perception", "truth: face/beat/gaze from the simulation; real: Haar detector on the rendered camera",
             "truth")
      .value("partner", "simulated partner: teacher (the paper's trained teacher) or naive", "teacher")
      .value("robot", "robot: icub or fast (simulated, the timing profile), or yarp://NAMESERVER[/PREFIX] (the real iCub)",
             "icub")
      .value("db", std::string("record the trial into this ") + kDatabaseHelp)
      .flag("real-time", "pace the trial with the wall clock (10 Hz) instead of running as fast as possible")
      .value("events", "write every trial event to this CSV file (t_ms,kind,value,detail)")
      .flag("keep-going", "run to the time limit even when both behaviours are learned");
  // Real devices (app/runtime/device_sources.h); anything not given stays simulated.
  options.value("camera", "real camera: device INDEX, video FILE or stream URL (face_detected, image_00..63)")
      .value("eye-tracker", "real eye tracker: pupil://HOST[:PORT] (Pupil Capture, attention)")
      .value("gaze-csv", "replayed eye tracker: Pupil Player gaze_positions.csv[,SCENE_VIDEO] (attention)")
      .value("drum", "real drum: midi:PORT_NAME, audio:DEVICE or file:PATH (beat_detected)");
  declareYarpOptions(options);
}

/// The real devices of this run (null when none); they send trial markers to the eye tracker.
/// (Owned by the trial's extra sources, which keep the devices running until the trial config goes.)
std::weak_ptr<eiha::app::DeviceSources> g_devices;

/// Live sources whose variables override the simulated ones.
std::vector<std::shared_ptr<eiha::devices::FrameSource>> extraSources(const Options& options) {
  eiha::app::DeviceSourceSpec spec{options.optional("camera"), options.optional("eye-tracker"),
                                   options.optional("gaze-csv"), options.optional("drum")};
  addYarpDevices(options, spec);
  if (!spec.any()) return {};
  std::shared_ptr<eiha::app::DeviceSources> devices;
  try {
    devices = std::make_shared<eiha::app::DeviceSources>(spec);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  g_devices = devices;
  return eiha::app::DeviceSources::sharedFrameSources(devices);
}
// ---- end of options

/// Writes every event as a CSV row; the detail JSON is quoted.
class EventCsvWriter : public eiha::app::TrialObserver {
 public:
  explicit EventCsvWriter(const std::string& path) : out_(path), path_(path) {
    if (!out_) throw std::runtime_error("cannot write " + path);
    out_ << "t_ms,kind,value,detail\n";
  }
  void trialStarted(const eiha::app::TrialInfo&, const eiha::core::SensorLayout&) override {}
  void agentStepped(const eiha::core::AgentSnapshot&) override {}
  void eventHappened(const eiha::core::TrialEvent& e) override {
    std::string detail;
    for (char c : e.detail) detail += c == '"' ? std::string("\"\"") : std::string(1, c);
    out_ << e.t_ms << "," << e.kind << "," << e.value << ",\"" << detail << "\"\n";
  }
  void trialEnded(const eiha::app::TrialEnd&) override {
    out_.flush();
    if (!out_) throw std::runtime_error("cannot write " + path_);
  }

 private:
  std::ofstream out_;
  std::string path_;
};

eiha::devices::SimPerception perceptionOf(const std::string& text) {
  if (text == "truth") return eiha::devices::SimPerception::Truth;
  if (text == "real") return eiha::devices::SimPerception::Real;
  throw UsageError("--perception must be truth or real (got '" + text + "')");
}

int runCommand(const std::vector<std::string>& args) {
  Options options;
  declareOptions(options);
  if (!options.parse(args, kUsage)) return 0;
  const double minutes = options.getDouble("minutes");
  if (!(minutes > 0)) throw UsageError("--minutes must be > 0 (got " + options.get("minutes") + ")");
  const uint64_t seed = parseSeed(options.get("seed"));

  eiha::app::TrialRunnerConfig config = eiha::app::trialConfigFor(
      options.get("condition"), static_cast<uint64_t>(seed), minutes, perceptionOf(options.get("perception")));
  config.partner.profile = partnerProfileOption(options);
  config.robotProfile = robotProfileOrReal(options);
  config.extraSources = extraSources(options);
  config.realTime = options.has("real-time") || !config.extraSources.empty();  // a real robot: real time only
  if (auto devices = g_devices.lock(); devices && devices->robotBody()) {
    confirmAndMoveToRest(*devices->robotBody(), std::cin, std::cout);
    config.robotBody = eiha::app::DeviceSources::sharedRobotBody(devices);
  }
  config.stopWhenBothLearned = !options.has("keep-going");
  std::unique_ptr<EventCsvWriter> eventCsv;
  std::vector<eiha::app::TrialObserver*> observers;
  if (auto devices = g_devices.lock()) observers.push_back(devices->markerObserver());  // real devices: Pupil annotations
  if (const auto path = options.optional("events")) {
    eventCsv = std::make_unique<EventCsvWriter>(*path);
    observers.push_back(eventCsv.get());
  }
  const eiha::app::TrialResult result = eiha::app::runTrial(config, databaseOption(options, ""), observers);
  std::cout << eiha::app::formatTrialSummary(result);
  return 0;
}

const CommandRegistration kRegistration{
    {"run", "one simulated trial (condition, minutes, seed); prints the outcome", runCommand}};

}  // namespace
}  // namespace eiha::cli
