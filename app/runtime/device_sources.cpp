#include "app/runtime/device_sources.h"

#include <chrono>
#include <stdexcept>
#include <thread>

#include <QCoreApplication>

#include "devices/pupil_address.h"

namespace eiha::app {

void ensureQtApplication() {
  if (QCoreApplication::instance()) return;
  static int argc = 1;
  static char name[] = "eiha";
  static char* argv[] = {name, nullptr};
  static QCoreApplication* application = new QCoreApplication(argc, argv);
  (void)application;
}

eiha::devices::CameraConfig parseCameraSpec(const std::string& text) {
  if (text.empty()) throw std::invalid_argument("--camera: empty source (give an index, a file or a URL)");
  eiha::devices::CameraConfig config;
  config.source = text;
  return config;
}

eiha::devices::PupilConfig parsePupilSpec(const std::string& text) {
  try {
    return eiha::devices::parsePupilAddress(text);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string("--eye-tracker: ") + error.what());
  }
}

eiha::devices::GazeReplayConfig parseGazeCsvSpec(const std::string& text) {
  if (text.empty()) throw std::invalid_argument("--gaze-csv: empty path");
  eiha::devices::GazeReplayConfig config;
  const auto comma = text.find(',');
  config.csvPath = text.substr(0, comma);
  if (comma != std::string::npos) config.sceneVideoPath = text.substr(comma + 1);
  return config;
}

eiha::devices::DrumConfig parseDrumSpec(const std::string& text) {
  eiha::devices::DrumConfig config;
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const std::string name = colon == std::string::npos ? std::string() : text.substr(colon + 1);
  if (kind == "midi") {
    config.kind = eiha::devices::DrumConfig::Kind::Midi;
  } else if (kind == "audio") {
    config.kind = eiha::devices::DrumConfig::Kind::Audio;
  } else if (kind == "file") {
    config.kind = eiha::devices::DrumConfig::Kind::File;
    if (name.empty()) throw std::invalid_argument("--drum '" + text + "': file: needs a path");
  } else {
    throw std::invalid_argument("--drum '" + text + "': expected midi:PORT_NAME, audio:DEVICE or file:PATH");
  }
  config.name = name;
  return config;
}

void waitForRobot(const eiha::devices::yarp::YarpRobotBody& body, int timeout_ms) {
  using eiha::devices::DeviceState;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (body.state() != DeviceState::Live && body.state() != DeviceState::Lost && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (body.state() != DeviceState::Live)
    throw std::runtime_error("the robot " + body.config().robotPrefix + " at " + body.config().nameServer.text() +
                             " is not reachable: " + body.lastReason());
}

void moveRobotToRest(eiha::devices::yarp::YarpRobotBody& body) {
  body.moveToRest();
  while (!body.actionFinished()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (body.state() != eiha::devices::DeviceState::Live)
    throw std::runtime_error("the robot was lost on its way to the rest pose: " + body.lastReason());
}

bool isYarpRobotSpec(const std::string& text) { return text.rfind("yarp://", 0) == 0; }

eiha::devices::yarp::YarpRobotConfig parseYarpRobotSpec(const std::string& text, eiha::devices::yarp::YarpDialect dialect) {
  namespace y = eiha::devices::yarp;
  if (!isYarpRobotSpec(text)) throw std::invalid_argument("--robot '" + text + "': expected yarp://NAMESERVER[/ROBOT_PREFIX]");
  y::YarpRobotConfig config;
  config.dialect = dialect;
  const std::string rest = text.substr(7);
  const size_t slash = rest.find('/');
  const std::string server = rest.substr(0, slash);
  if (slash != std::string::npos) {
    config.robotPrefix = rest.substr(slash);
    while (config.robotPrefix.size() > 1 && config.robotPrefix.back() == '/') config.robotPrefix.pop_back();
    if (config.robotPrefix == "/") config.robotPrefix = "/icub";
  }
  if (!server.empty()) {
    config.nameServer = y::parseNameServerAddress(server);
  } else if (const auto fromFile = y::nameServerFromConfig()) {
    config.nameServer = *fromFile;
  } else {
    throw std::invalid_argument("--robot '" + text + "': no name server given and no " + y::yarpConfigDirectory() +
                                "/yarp.conf (give yarp://HOST[:PORT])");
  }
  return config;
}

/// Trial start/stop and robot actions as Pupil annotations.
class DeviceSources::MarkerObserver : public TrialObserver {
 public:
  explicit MarkerObserver(eiha::devices::PupilSource* pupil) : pupil_(pupil) {}
  void trialStarted(const TrialInfo&, const eiha::core::SensorLayout&) override { send("trial_start"); }
  void agentStepped(const eiha::core::AgentSnapshot&) override {}
  void eventHappened(const eiha::core::TrialEvent& event) override {
    if (event.kind == "action_start") send("action " + event.detail);
  }
  void trialEnded(const TrialEnd& end) override { send("trial_stop " + end.status); }

 private:
  void send(const std::string& label) {
    if (pupil_) pupil_->sendAnnotation(label);
  }
  eiha::devices::PupilSource* pupil_;
};

DeviceSources::DeviceSources(const DeviceSourceSpec& spec) {
  ensureQtApplication();
  if (spec.eyeTracker && spec.gazeCsv) {
    throw std::invalid_argument("give either --eye-tracker or --gaze-csv, not both");
  }
  manager_ = std::make_unique<eiha::devices::DeviceManager>();
  if (spec.camera) {
    auto config = parseCameraSpec(*spec.camera);
    config.realTime = spec.realTimeFiles;
    config.loopFile = spec.loopFiles;
    manager_->add(std::make_unique<eiha::devices::CameraSource>(config));
  }
  if (spec.eyeTracker) {
    auto pupil = std::make_unique<eiha::devices::PupilSource>(parsePupilSpec(*spec.eyeTracker));
    pupil_ = pupil.get();
    manager_->add(std::move(pupil));
  }
  if (spec.gazeCsv)
    manager_->add(std::make_unique<eiha::devices::GazeCsvReplaySource>(parseGazeCsvSpec(*spec.gazeCsv)));
  if (spec.drum) manager_->add(std::make_unique<eiha::devices::DrumSource>(parseDrumSpec(*spec.drum)));
  if (spec.camera && spec.robotCamera) throw std::invalid_argument("give either --camera or --robot-camera, not both");
  if (spec.robot) {
    auto body = std::make_unique<eiha::devices::yarp::YarpRobotBody>(*spec.robot, eiha::devices::ActionLibrary::load());
    robot_ = body.get();
    manager_->add(std::move(body));
  }
  if (spec.robotCamera) manager_->add(std::make_unique<eiha::devices::yarp::YarpCamera>(*spec.robotCamera));
  markers_ = std::make_unique<MarkerObserver>(pupil_);
  manager_->start(eiha::devices::SessionClock());
}

DeviceSources::~DeviceSources() {
  if (manager_) manager_->stop();
}

std::vector<std::shared_ptr<eiha::devices::FrameSource>> DeviceSources::frameSources() const {
  std::vector<std::shared_ptr<eiha::devices::FrameSource>> result;
  for (eiha::devices::LiveSource* source : manager_->sources()) {
    result.emplace_back(source, [](eiha::devices::FrameSource*) {});  // owned by the manager
  }
  return result;
}

std::vector<std::shared_ptr<eiha::devices::FrameSource>> DeviceSources::sharedFrameSources(
    const std::shared_ptr<DeviceSources>& devices) {
  std::vector<std::shared_ptr<eiha::devices::FrameSource>> result;
  for (eiha::devices::LiveSource* source : devices->manager_->sources()) result.emplace_back(devices, source);
  return result;
}

std::shared_ptr<eiha::devices::RobotBody> DeviceSources::sharedRobotBody(const std::shared_ptr<DeviceSources>& devices) {
  if (!devices || !devices->robot_) return nullptr;
  return {devices, devices->robot_};
}

TrialObserver* DeviceSources::markerObserver() { return markers_.get(); }

std::string DeviceSources::stateSummary() const {
  std::string summary;
  for (eiha::devices::LiveSource* source : manager_->sources()) {
    if (!summary.empty()) summary += ", ";
    summary += source->name() + "=" + eiha::devices::deviceStateName(source->state());
    const std::string reason = source->lastReason();
    if (!reason.empty()) summary += " (" + reason + ")";
  }
  return summary;
}

}  // namespace eiha::app
