#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

#include "core/agent.h"
#include "core/trial_event.h"

namespace eiha::app {

/// Facts about a trial known when it starts (what the store's trial row holds).
struct TrialInfo {
  std::string study;
  std::string participant;     ///< pseudonym
  std::string condition;       ///< preset name: stm, truncated, none (or "custom")
  std::string parametersJson;  ///< every engine parameter, JSON object text
  uint64_t seed = 0;
  std::string sourcesJson;     ///< which devices or simulation fed it, JSON object text
  std::string notes;
};

/// How a trial ended.
struct TrialEnd {
  std::string status;       ///< complete, aborted
  std::string outcomeJson;  ///< {"peekaboo": {"learned": b, "learning_time_s": x|null}, "drumming": {...}}
  int64_t endedAt_ms = 0;   ///< session clock at the end
};

/// Receives everything a running trial produces, in order, on the trial's
/// thread: the recorder, live views and the CLI summary are observers.
/// Implementations must not block for long (queue and return).
class TrialObserver {
 public:
  virtual ~TrialObserver() = default;
  virtual void trialStarted(const TrialInfo& info, const eiha::core::SensorLayout& layout) = 0;
  virtual void agentStepped(const eiha::core::AgentSnapshot& snapshot) = 0;
  virtual void eventHappened(const eiha::core::TrialEvent& event) = 0;
  virtual void trialEnded(const TrialEnd& end) = 0;
  /// A camera image (robot_camera or scene_camera), BGR 8-bit, at session time t_ms.
  /// Observers that do not record video ignore it.
  virtual void videoFrame(const std::string& kind, int64_t t_ms, const cv::Mat& bgr) {
    (void)kind;
    (void)t_ms;
    (void)bgr;
  }
};

}  // namespace eiha::app
