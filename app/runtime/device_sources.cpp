#include "app/runtime/device_sources.h"

#include <stdexcept>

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
