#pragma once

#include <memory>
#include <optional>
#include <string>

#include "app/runtime/trial_observer.h"
#include "core/experience_space.h"

namespace eiha::sessions {
class Recorder;
}

namespace eiha::app {

/// The trial observer that records a trial into the study database (through a
/// sessions::Recorder on its own thread). Every TrialObserver call only queues,
/// except trialStarted, which waits until the trial row exists (trialId()).
/// Destroying it writes everything queued and waits for the recorder thread.
/// Called from the trial's thread.
class TrialRecording : public TrialObserver {
 public:
  /// Opens (creating or upgrading, with crash recovery) the database; throws std::runtime_error.
  /// waitForVideo: camera frames the writer cannot keep up with make the trial wait
  /// (an offline run with no real-time clock) instead of being dropped (a live trial).
  explicit TrialRecording(const std::string& dbPath, bool waitForVideo = false);
  ~TrialRecording() override;

  void trialStarted(const TrialInfo& info, const eiha::core::SensorLayout& layout) override;
  void agentStepped(const eiha::core::AgentSnapshot& snapshot) override;
  void eventHappened(const eiha::core::TrialEvent& event) override;
  void trialEnded(const TrialEnd& end) override;
  void videoFrame(const std::string& kind, int64_t t_ms, const cv::Mat& bgr) override;

  /// Records the value, mass and action counts of every live experience (call
  /// before trialEnded; snapshots carry only the neighbours' values).
  void recordFinalExperiences(const eiha::core::ExperienceSpace& space);

  /// The id of the trial row once trialStarted returned.
  std::optional<int64_t> trialId() const;
  /// Why recording stopped early (disk full, ...), if it did.
  std::optional<std::string> failure() const;
  /// Blocks until everything so far is committed; false on failure.
  bool flush();
  sessions::Recorder& recorder() { return *recorder_; }

 private:
  std::unique_ptr<sessions::Recorder> recorder_;
};

/// Opens (creating or upgrading it, with crash recovery) the study database at dbPath
/// and returns an observer that records one trial into it on the recorder thread.
/// The object is a TrialRecording (dynamic_cast for trialId(), recordFinalExperiences()).
std::unique_ptr<TrialObserver> makeTrialRecorder(const std::string& dbPath,
                                                 bool waitForVideo = false);  // throws std::runtime_error

/// ~/.local/share/eiha-workbench/sessions.sqlite ($XDG_DATA_HOME honoured); creates
/// the folder (owner-only, 0700) when missing.
std::string defaultDatabasePath();

}  // namespace eiha::app
