#include "app/runtime/trial_runner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "app/runtime/parameters_json.h"
#include "core/analysis/interaction_log.h"
#include "devices/action_library.h"

namespace eiha::app {

namespace {
constexpr int64_t kFrame_ms = 100;  // the 10 Hz control loop

std::string compact(const QJsonObject& o) { return QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString(); }
}  // namespace

TrialRunner::TrialRunner(TrialRunnerConfig config) : config_(std::move(config)) {
  if (config_.parameters.frameRate_hz != 10.0)
    throw std::invalid_argument("simulated trial: the simulation runs at 10 Hz (frame_rate_hz is " +
                                std::to_string(config_.parameters.frameRate_hz) + ")");
  if (config_.robotBody && !config_.realTime)
    throw std::invalid_argument("a trial on a real robot runs in real time only");
  agent_ = std::make_unique<eiha::core::Agent>(config_.parameters, eiha::core::deriveSeed(config_.seed, 0));
  world_ = std::make_unique<eiha::devices::SimulatedWorld>(eiha::devices::ActionLibrary::loadProfile(config_.robotProfile), config_.partner,
                                                           config_.sensors, eiha::core::deriveSeed(config_.seed, 1));
  frame_values_.values.assign(agent_->layout().size(), eiha::core::SensorimotorFrame::missing());
  for (const auto& source : config_.extraSources)
    for (const std::string& kind : source->replacesImageKinds()) realImageKinds_.insert(kind);

  info_.study = config_.study;
  info_.participant = config_.participant;
  info_.condition = config_.condition;
  info_.parametersJson = compact(parametersToJson(config_.parameters));
  info_.seed = config_.seed;
  QJsonObject sources;
  QJsonObject simulation;
  simulation["perception"] = config_.sensors.perception == eiha::devices::SimPerception::Real ? "real" : "truth";
  simulation["partner"] = eiha::devices::partnerProfileName(config_.partner.profile);
  simulation["robot_profile"] = QString::fromStdString(config_.robotProfile);
  simulation["time_limit_s"] = config_.timeLimit_s;
  sources["simulation"] = simulation;
  QJsonArray extra;
  for (const auto& source : config_.extraSources) extra.append(QString::fromStdString(source->name()));
  sources["extra"] = extra;
  sources["real_time"] = config_.realTime;
  if (config_.robotBody) sources["robot"] = "real";
  info_.sourcesJson = compact(sources);
  info_.notes = config_.notes;
}

TrialRunner::~TrialRunner() = default;

void TrialRunner::addObserver(TrialObserver* observer) {
  if (observer) observers_.push_back(observer);
}

void TrialRunner::start() {
  if (started_) return;
  started_ = true;
  wallStart_ = std::chrono::steady_clock::now();
  for (TrialObserver* o : observers_) o->trialStarted(info_, agent_->layout());
}

void TrialRunner::publish(const eiha::core::TrialEvent& event) {
  events_.push_back(event);
  log_.add(event);
  if (event.kind == "partner_hide_start" || event.kind == "partner_drum_start") humanTurnStarted_ = true;
  for (TrialObserver* o : observers_) o->eventHappened(event);
}

bool TrialRunner::stepFrame() {
  if (end_) return false;
  start();
  const int64_t t = frame_ * kFrame_ms;
  lastFrame_ms_ = t;

  // Sensors: the simulation, then real sources on top.
  scratch_.clear();
  std::fill(frame_values_.values.begin(), frame_values_.values.end(), eiha::core::SensorimotorFrame::missing());
  frame_values_.t_ms = t;
  world_->sample(t, agent_->layout(), frame_values_, scratch_);
  for (const auto& source : config_.extraSources) source->sample(t, agent_->layout(), frame_values_, scratch_);
  if (config_.robotBody)
    publishWithRealRobot(t);
  else
    for (const auto& e : scratch_) publish(e);

  // The agent.
  const bool idle = body().actionFinished();
  const std::optional<eiha::core::ActionId> chosen = agent_->step(frame_values_, idle);
  for (TrialObserver* o : observers_) o->agentStepped(agent_->snapshot());
  if (chosen) {
    scratch_.clear();
    world_->startAction(t, *chosen, scratch_);
    if (config_.robotBody) {
      config_.robotBody->execute(*chosen);
      realAction_ = *chosen;
    }
    for (const auto& e : scratch_) publish(e);
  }
  // Camera images: a real source's images replace the rendered ones of the same kind.
  images_.clear();
  for (const auto& source : config_.extraSources) source->takeImages(images_);
  for (TrialObserver* o : observers_) {
    for (const auto& image : images_) o->videoFrame(image.kind, t, image.bgr);
    if (!world_->rendersImages()) continue;
    if (!world_->robotCameraImage().empty() && !realImageKinds_.count("robot_camera"))
      o->videoFrame("robot_camera", t, world_->robotCameraImage());
    if (!world_->sceneImage().empty() && !realImageKinds_.count("scene_camera"))
      o->videoFrame("scene_camera", t, world_->sceneImage());
  }
  ++frame_;

  if (humanTurnStarted_) {
    humanTurnStarted_ = false;
    checkCriterion();
  }
  if (config_.stopWhenBothLearned && turns_.allLearned()) {
    finish("complete");
  } else if (static_cast<double>(t) >= config_.timeLimit_s * 1000.0 - 0.5) {
    finish("complete");
  }
  return !end_;
}

void TrialRunner::publishWithRealRobot(int64_t t_ms) {
  std::optional<int64_t> motionEnd_ms;
  for (eiha::core::TrialEvent& e : scratch_) {
    if (e.kind == "action_end") e.kind = "sim_action_end";
    if (e.kind == "robot_motion_end") motionEnd_ms = std::min(e.t_ms, t_ms);
  }
  for (const auto& e : scratch_) publish(e);
  if (realAction_ && config_.robotBody->actionFinished()) {
    publish({motionEnd_ms.value_or(t_ms), "action_end", 0.0, eiha::core::actionEventDetail(*realAction_)});
    realAction_.reset();
  }
}

void TrialRunner::checkCriterion() {
  turns_ = eiha::core::analyseTurns(log_.closedAt(lastFrame_ms_), config_.criterion);
}

void TrialRunner::finish(const std::string& status) {
  if (end_) return;
  start();
  checkCriterion();
  TrialEnd end;
  end.status = status;
  end.outcomeJson = eiha::core::outcomeJson(turns_);
  end.endedAt_ms = lastFrame_ms_;
  if (beforeEnd_) beforeEnd_(*this);
  end_ = end;
  for (TrialObserver* o : observers_) o->trialEnded(end);
}

void TrialRunner::abort() { finish("aborted"); }

void TrialRunner::stop() { finish("complete"); }

TrialEnd TrialRunner::runToEnd() {
  start();
  while (stepFrame()) {
    if (config_.realTime) std::this_thread::sleep_until(wallStart_ + std::chrono::milliseconds(frame_ * kFrame_ms));
  }
  return *end_;
}

}  // namespace eiha::app
