#include "app/runtime/trial_recording.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "sessions/recorder.h"

namespace eiha::app {

TrialRecording::TrialRecording(const std::string& dbPath, bool waitForVideo) {
  sessions::Recorder::Options options;
  if (waitForVideo) options.videoBackPressure = sessions::Recorder::Options::VideoBackPressure::WaitForWriter;
  options.onFailure = [dbPath](const std::string& message) {
    std::cerr << "eiha: recording into " << dbPath << " stopped: " << message << "\n";
  };
  recorder_ = std::make_unique<sessions::Recorder>(dbPath, std::move(options));
}

TrialRecording::~TrialRecording() = default;

void TrialRecording::trialStarted(const TrialInfo& info, const core::SensorLayout& layout) {
  sessions::TrialStart start;
  start.study = info.study;
  start.participant = info.participant;
  start.condition = info.condition;
  start.parametersJson = info.parametersJson;
  start.seed = info.seed;
  start.sourcesJson = info.sourcesJson;
  start.notes = info.notes;
  recorder_->startTrial(start, layout);
}

void TrialRecording::agentStepped(const core::AgentSnapshot& snapshot) { recorder_->step(snapshot); }

void TrialRecording::eventHappened(const core::TrialEvent& event) { recorder_->event(event); }

void TrialRecording::trialEnded(const TrialEnd& end) {
  sessions::TrialFinish finish;
  finish.status = end.status;
  finish.outcomeJson = end.outcomeJson;
  finish.endedAt_ms = end.endedAt_ms;
  recorder_->endTrial(finish);
}

void TrialRecording::videoFrame(const std::string& kind, int64_t t_ms, const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return;
  sessions::VideoImage image;
  image.width = bgr.cols;
  image.height = bgr.rows;
  image.bgr.resize(static_cast<size_t>(bgr.cols) * bgr.rows * 3);
  const size_t rowBytes = static_cast<size_t>(bgr.cols) * 3;
  for (int y = 0; y < bgr.rows; ++y) std::memcpy(image.bgr.data() + y * rowBytes, bgr.ptr(y), rowBytes);
  recorder_->videoFrame(kind, t_ms, std::move(image));
}

void TrialRecording::recordFinalExperiences(const core::ExperienceSpace& space) {
  std::vector<sessions::ExperienceRow> rows;
  for (const core::Experience* e : space.experiences()) {
    sessions::ExperienceRow row;
    row.id = e->id;
    row.createdStep = e->createdStep;
    row.value = e->value;
    row.valueStep = space.lastStep();
    row.mass = static_cast<int64_t>(e->mass());
    row.actionCounts = e->actionCounts;
    rows.push_back(row);
  }
  recorder_->finalExperiences(std::move(rows));
}

std::optional<int64_t> TrialRecording::trialId() const { return recorder_->trialId(); }
std::optional<std::string> TrialRecording::failure() const { return recorder_->failure(); }
bool TrialRecording::flush() { return recorder_->flush(); }

std::unique_ptr<TrialObserver> makeTrialRecorder(const std::string& dbPath, bool waitForVideo) {
  return std::make_unique<TrialRecording>(dbPath, waitForVideo);
}

std::string defaultDatabasePath() {
  std::string dataHome;
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) {
    dataHome = xdg;
  } else {
    const char* home = std::getenv("HOME");
    if (!home || !*home) throw std::runtime_error("cannot find the default database: HOME is not set (use --db FILE)");
    dataHome = std::string(home) + "/.local/share";
  }
  // mkdir -p with owner-only permissions for the folders we create.
  std::string path;
  const std::string folder = dataHome + "/eiha-workbench";
  for (size_t pos = 1; pos != std::string::npos;) {
    pos = folder.find('/', pos + 1);
    path = folder.substr(0, pos);
    if (::mkdir(path.c_str(), 0700) != 0 && errno != EEXIST)
      throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  }
  return folder + "/sessions.sqlite";
}

}  // namespace eiha::app
