#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "app/runtime/trial_observer.h"
#include "core/agent.h"
#include "core/analysis/interaction_log.h"
#include "core/analysis/turn_analysis.h"
#include "core/engine_parameters.h"
#include "devices/frame_source.h"
#include "devices/robot_body.h"
#include "devices/sim/sim_world.h"

namespace eiha::app {

/// Everything that defines one trial (simulated, or with real devices). Plain data.
struct TrialRunnerConfig {
  std::string condition = "stm";  ///< preset name, or "custom"
  eiha::core::EngineParameters parameters = *eiha::core::EngineParameters::preset("stm");
  uint64_t seed = 1;           ///< the one seed of the trial (agent, partner, sensor noise derive from it)
  double timeLimit_s = 600.0;  ///< the paper's 10 minutes
  bool stopWhenBothLearned = true;
  eiha::devices::SimulatedPartnerConfig partner;  ///< teacher by default (docs/simulation.md)
  /// Robot timing profile: "icub" (resources/actions.json, the original's durations) or "fast".
  std::string robotProfile = "icub";
  eiha::devices::SimSensorParameters sensors;
  eiha::core::TurnCriterion criterion;
  /// Real sources (camera, eye tracker, drum): sampled after the simulation each
  /// frame, so their variables override the simulated ones.
  std::vector<std::shared_ptr<eiha::devices::FrameSource>> extraSources;
  /// A real robot body (the iCub over YARP): the agent's actions also go to it and the agent
  /// waits for it (not for the simulated body). Requires realTime. Its joint variables and
  /// device_lost come through extraSources. The trial's action_end events are then the real
  /// robot's (the frame it finished, at its robot_motion_end time when it reports one); the
  /// simulated body's ends, which the simulated partner reacts to, are kept as sim_action_end.
  std::shared_ptr<eiha::devices::RobotBody> robotBody;
  /// runToEnd() paces frames with the wall clock (10 Hz) instead of running as fast as possible.
  bool realTime = false;
  std::string study = "simulation";
  std::string participant = "simulated-partner";
  std::string notes;
};

/// Runs one trial of the paper's experiment, simulated or with real devices:
/// owns the simulated world (SimulatedICub, the partner and their sensors),
/// the real sources and robot body given in its config (camera, eye tracker,
/// drum, the iCub over YARP), and the EIHA agent, and steps them on a 10 Hz
/// clock (virtual, or the wall clock when realTime), deterministically from
/// one seed when everything is simulated.
///
/// Per frame at t = 100 ms * k: the world advances to t and is sampled, extra
/// sources override their variables, events go to the observers
/// (eventHappened), the agent steps (agentStepped), a chosen action starts on
/// the robot (action_start event), rendered camera images go out
/// (videoFrame), and the learning criterion is checked. The trial ends when
/// both behaviours are learned (if stopWhenBothLearned) or at the time limit;
/// trialEnded carries the outcome JSON from the turn analysis.
///
/// Thread affinity: one thread (the GUI thread when it drives stepFrame from a
/// timer, or a worker); observers are called on that thread.
class TrialRunner {
 public:
  /// Loads the action definitions from the resources; throws std::runtime_error
  /// (missing resources, invalid parameters, face cascade missing in real perception).
  explicit TrialRunner(TrialRunnerConfig config);
  ~TrialRunner();

  /// Adds an observer (not owned; must outlive the trial). Call before start().
  void addObserver(TrialObserver* observer);
  /// Called once just before trialEnded goes out (e.g. to record the final experience space).
  void setBeforeEnd(std::function<void(const TrialRunner&)> hook) { beforeEnd_ = std::move(hook); }
  /// Sends trialStarted. Called by the first stepFrame() if not called before.
  void start();
  /// Advances one 10 Hz frame. Returns false once the trial has ended.
  bool stepFrame();
  /// Steps until the end (pacing with the wall clock in real-time mode) and returns how it ended.
  TrialEnd runToEnd();
  /// Ends the trial now with status "aborted" (no-op when already ended).
  void abort();
  /// Ends the trial now with status "complete", outcome computed as usual: a
  /// researcher's stop before the limit (no-op when already ended).
  void stop();

  bool started() const { return started_; }
  bool finished() const { return end_.has_value(); }
  const std::optional<TrialEnd>& end() const { return end_; }
  /// Session time of the last frame, ms.
  int64_t now_ms() const { return lastFrame_ms_; }
  int64_t framesStepped() const { return frame_; }
  const TrialInfo& info() const { return info_; }
  const TrialRunnerConfig& config() const { return config_; }
  /// The turn analysis as of the last check (updated when a human turn starts and at the end).
  const eiha::core::TurnAnalysis& turns() const { return turns_; }
  /// Every event so far, in order.
  const std::vector<eiha::core::TrialEvent>& events() const { return events_; }

  // For views (valid after the first frame).
  const eiha::core::Agent& agent() const { return *agent_; }
  const eiha::devices::SimulatedWorld& world() const { return *world_; }
  /// Renders full-resolution camera images every frame (and sends videoFrame) from now on.
  void setRenderImages(bool on) { world_->setRenderImages(on); }
  const cv::Mat& robotCameraImage() const { return world_->robotCameraImage(); }
  const cv::Mat& sceneImage() const { return world_->sceneImage(); }
  /// Gaze point and robot-face box in 640 x 480 scene pixels.
  std::optional<cv::Point2d> gazePoint() const { return world_->sceneGeometry().gaze; }
  std::optional<cv::Rect> robotFaceBox() const { return world_->sceneGeometry().robotFaceBox; }
  /// 38 joint angles, degrees, SensorLayout joint order.
  std::vector<double> jointAngles_deg() const { return body().jointAngles_deg(); }
  std::optional<eiha::core::ActionId> currentAction() const { return body().currentAction(); }
  /// The body the agent drives: the real robot when there is one, else the simulated iCub.
  const eiha::devices::RobotBody& body() const {
    return config_.robotBody ? *config_.robotBody : static_cast<const eiha::devices::RobotBody&>(world_->robot());
  }

 private:
  void publish(const eiha::core::TrialEvent& event);
  /// With a real robot: the simulated body's action_end becomes sim_action_end, and
  /// action_end is published when the real body finishes (at its robot_motion_end).
  void publishWithRealRobot(int64_t t_ms);
  void finish(const std::string& status);
  void checkCriterion();

  TrialRunnerConfig config_;
  TrialInfo info_;
  std::unique_ptr<eiha::core::Agent> agent_;
  std::unique_ptr<eiha::devices::SimulatedWorld> world_;
  std::vector<TrialObserver*> observers_;
  eiha::core::SensorimotorFrame frame_values_;
  std::vector<eiha::core::TrialEvent> scratch_;
  std::vector<eiha::devices::SourceImage> images_;  // camera images of the real sources this frame
  std::set<std::string> realImageKinds_;             // camera kinds the real sources replace (fixed at construction)
  std::vector<eiha::core::TrialEvent> events_;
  eiha::core::InteractionLogBuilder log_;
  eiha::core::TurnAnalysis turns_;
  bool started_ = false;
  bool humanTurnStarted_ = false;
  int64_t frame_ = 0;
  int64_t lastFrame_ms_ = 0;
  std::optional<TrialEnd> end_;
  std::optional<eiha::core::ActionId> realAction_;  // started on the real robot, its end not yet published
  std::chrono::steady_clock::time_point wallStart_;
  std::function<void(const TrialRunner&)> beforeEnd_;
};

}  // namespace eiha::app
