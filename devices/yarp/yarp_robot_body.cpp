#include "devices/yarp/yarp_robot_body.h"

#include <unistd.h>

#include <QLoggingCategory>
#include <QMetaObject>

#include "core/action_repertoire.h"
#include "core/sensor_layout.h"

Q_LOGGING_CATEGORY(lc_yarp_body, "eiha.devices.yarp.body")

namespace eiha::devices::yarp {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::string> jointVariables() {
  std::vector<std::string> names;
  for (const auto& joint : eiha::core::icubJointLimits()) names.push_back(joint.name);
  return names;
}

std::string actionName(const std::optional<eiha::core::ActionId>& action) {
  return action ? std::string(eiha::core::ActionRepertoire::name(*action)) : std::string("rest-pose");
}

std::string detail(const std::optional<eiha::core::ActionId>& action, const std::string& more = {}) {
  return R"({"action":")" + actionName(action) + "\"" + more + "}";
}

}  // namespace

PartJoint partJointOf(int layoutJoint) {
  if (layoutJoint < 6) return {"head", layoutJoint};
  if (layoutJoint < 22) return {"left_arm", layoutJoint - 6};
  return {"right_arm", layoutJoint - 22};
}

int jointsNeeded(const std::string& part) {
  if (part == "head") return 6;
  if (part == "left_arm" || part == "right_arm") return 16;
  return 0;
}

std::string checkJointLimits(const ActionBlock& block) {
  const auto& limits = eiha::core::icubJointLimits();
  for (const JointTarget& t : block.targets) {
    if (t.joint < 0 || static_cast<size_t>(t.joint) >= limits.size())
      return "joint index " + std::to_string(t.joint) + " out of range";
    const auto& limit = limits[static_cast<size_t>(t.joint)];
    if (!(t.target_deg >= limit.lo_deg && t.target_deg <= limit.hi_deg))
      return limit.name + " target " + std::to_string(t.target_deg) + " deg is outside the iCub limits [" +
             std::to_string(limit.lo_deg) + ", " + std::to_string(limit.hi_deg) + "]";
    if (!(t.speed_deg_s > 0.0))
      return limit.name + " speed " + std::to_string(t.speed_deg_s) + " deg/s is not positive";
  }
  return {};
}

std::string defaultOwnPrefix() { return "/eiha/" + std::to_string(::getpid()); }

namespace {
YarpRobotConfig withOwnPrefix(YarpRobotConfig config) {
  if (config.ownPrefix.empty()) config.ownPrefix = defaultOwnPrefix();
  return config;
}
}  // namespace

// --- YarpBodyWorker ---

YarpBodyWorker::YarpBodyWorker(YarpRobotConfig config, ActionLibrary library, YarpRobotBody* sink)
    : config_(std::move(config)), library_(std::move(library)), sink_(sink) {}

YarpBodyWorker::~YarpBodyWorker() { close(); }

int64_t YarpBodyWorker::now_ms() const { return sink_->clock().nowMs(); }

YarpBodyWorker::Part& YarpBodyWorker::part(const std::string& name) {
  for (auto& p : parts_)
    if (p->name == name) return *p;
  throw YarpError(YarpError::Kind::UnknownPort, "robot part " + name + " is not connected");
}

void YarpBodyWorker::open() {
  if (!timer_) {
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &YarpBodyWorker::tick);
  }
  names_ = std::make_unique<YarpNameClient>(config_.nameServer, config_.rpcTimeout_ms);
  std::vector<std::pair<std::string, int>> axes;
  try {
    for (const std::string& name : config_.parts) {
      auto p = std::make_unique<Part>();
      p->name = name;
      const std::string own = config_.ownPrefix + "/" + name;
      p->board = std::make_unique<YarpControlBoard>(*names_, config_.robotPrefix, name, own + "/rpc", config_.dialect,
                                                    config_.rpcTimeout_ms);
      p->axes = p->board->axes();
      if (p->axes < jointsNeeded(name))
        throw YarpError(YarpError::Kind::Refused, p->board->rpcPort() + " has " + std::to_string(p->axes) +
                                                      " joints, " + std::to_string(jointsNeeded(name)) + " needed");
      for (int j = 0; j < jointsNeeded(name); ++j) p->board->setPositionMode(j);
      const std::string statePort = config_.robotPrefix + "/" + name + "/state:o";
      p->state = std::make_unique<YarpConnection>(names_->query(statePort), own + "/state:i", config_.dialect,
                                                  config_.rpcTimeout_ms);
      p->state->reverse();
      p->lastState = Clock::now();
      axes.emplace_back(name, p->axes);
      parts_.push_back(std::move(p));
      if (config_.registerPorts) {
        for (const std::string& mine : {own + "/rpc", own + "/state:i"}) {
          names_->registerPort(mine);
          registered_.push_back(mine);
        }
      }
    }
  } catch (const YarpError& error) {
    lose(error.what());
    return;
  }
  sink_->setPartAxes(axes);
  sink_->setState(DeviceState::Live, "connected to " + config_.robotPrefix + " via " + config_.nameServer.text());
  timer_->start(config_.pollInterval_ms);
}

void YarpBodyWorker::reopen() {
  close();
  open();
}

void YarpBodyWorker::close() {
  if (timer_) timer_->stop();
  if (motion_) {
    try {
      stopAndHold();
    } catch (const YarpError& error) {
      qCWarning(lc_yarp_body) << "stop on close failed:" << error.what();
    }
    finishMotion("stopped");
  }
  for (auto& p : parts_) {
    try {
      if (p->state) p->state->close();
      if (p->board) p->board.reset();
    } catch (const YarpError&) {
      // already gone
    }
  }
  parts_.clear();
  if (names_) {
    for (const std::string& mine : registered_) {
      try {
        names_->unregisterPort(mine);
      } catch (const YarpError& error) {
        qCWarning(lc_yarp_body) << "cannot unregister" << mine.c_str() << ":" << error.what();
        break;  // the name server is gone: the rest would fail too
      }
    }
  }
  registered_.clear();
}

void YarpBodyWorker::stopAll() {
  try {
    stopAndHold();
  } catch (const YarpError& error) {
    lose(error.what());
    return;
  }
  if (motion_) finishMotion("emergency stop");
  sink_->publishEvent({now_ms(), "robot_stop", 0.0, R"({"reason":"emergency stop"})"});
}

void YarpBodyWorker::stopAndHold() {
  std::optional<YarpError> first;
  for (auto& p : parts_) {
    try {
      p->board->stopAll();
      const std::vector<double> now = p->board->encoders();
      for (int j = 0; j < static_cast<int>(now.size()) && j < jointsNeeded(p->name); ++j)
        p->board->positionMove(j, now[static_cast<size_t>(j)]);
    } catch (const YarpError& error) {
      if (!first) first = error;  // try the other parts before reporting
    }
  }
  if (first) throw *first;
}

void YarpBodyWorker::lose(const std::string& reason) {
  if (timer_) timer_->stop();
  try {
    stopAndHold();
  } catch (const YarpError&) {
    // the connection is what failed; nothing more to send
  }
  if (motion_) finishMotion("lost");
  for (auto& p : parts_) {
    if (p->state) p->state->abort();
    if (p->board) p->board->abort();
  }
  parts_.clear();
  registered_.clear();  // a lost name server forgets them; a live one gets them again on reconnect
  sink_->motionEnded(~0ull);
  sink_->setState(DeviceState::Lost, reason);
}

void YarpBodyWorker::tick() {
  try {
    readEncoders();
    if (auto request = sink_->takeRequest(motion_ ? motion_->generation : 0)) {
      Motion m;
      m.generation = request->generation;
      m.action = request->action;
      if (request->action) {
        const ActionDefinition& def = library_.definition(*request->action);
        m.blocks = def.blocks;
        m.minDuration_s = def.minDuration_s;
      } else {
        ActionBlock rest;
        const auto& pose = library_.restPose_deg();
        for (size_t j = 0; j < pose.size(); ++j)
          rest.targets.push_back({static_cast<int>(j), pose[j], config_.restSpeed_deg_s});
        m.blocks = {rest};
      }
      motion_ = std::move(m);
      block_ = 0;
      blockStarted_ = false;
      motionStart_ = Clock::now();
    }
    if (motion_) advanceMotion();
  } catch (const YarpError& error) {
    lose(error.what());
  }
}

void YarpBodyWorker::readEncoders() {
  const auto now = Clock::now();
  for (auto& p : parts_) {
    while (p->state->hasData()) {
      const YarpMessage message = p->state->readStreamed(config_.rpcTimeout_ms);
      const Bottle values = decodeBottle(message.payload, config_.dialect, p->name + "/state:o");
      p->lastState = now;
      for (int j = 0; j < jointsNeeded(p->name) && j < static_cast<int>(values.size()); ++j) {
        const int layout = p->name == "head" ? j : (p->name == "left_arm" ? 6 + j : 22 + j);
        sink_->setJoint(layout, values[static_cast<size_t>(j)].asDouble());
      }
    }
    const auto silent_ms = std::chrono::duration_cast<std::chrono::milliseconds>(now - p->lastState).count();
    if (silent_ms > config_.encoderSilence_ms)
      throw YarpError(YarpError::Kind::Timeout, config_.robotPrefix + "/" + p->name + "/state:o sent no encoders for " +
                                                    std::to_string(silent_ms) + " ms");
  }
}

void YarpBodyWorker::startBlock() {
  const ActionBlock& block = motion_->blocks[block_];
  if (const std::string problem = checkJointLimits(block); !problem.empty()) {
    // Never command outside the limits: the action ends here, nothing of this block is sent.
    sink_->publishEvent({now_ms(), "robot_limit", static_cast<double>(block_),
                         detail(motion_->action, R"(,"problem":")" + problem + "\"")});
    qCWarning(lc_yarp_body) << actionName(motion_->action).c_str() << "not sent:" << problem.c_str();
    finishMotion("refused");
    return;
  }
  for (const JointTarget& t : block.targets) {
    const PartJoint pj = partJointOf(t.joint);
    YarpControlBoard& board = *part(pj.part).board;
    board.setRefSpeed(pj.joint, t.speed_deg_s);
    board.positionMove(pj.joint, t.target_deg);
  }
  blockStarted_ = true;
  blockStart_ = Clock::now();
}

bool YarpBodyWorker::blockDone() {
  for (const JointTarget& t : motion_->blocks[block_].targets) {
    const PartJoint pj = partJointOf(t.joint);
    if (!part(pj.part).board->motionDone(pj.joint)) return false;
  }
  return true;
}

void YarpBodyWorker::advanceMotion() {
  if (block_ < motion_->blocks.size()) {
    if (!blockStarted_) {
      startBlock();
      return;
    }
    const double elapsed_s = std::chrono::duration<double>(Clock::now() - blockStart_).count();
    const bool done = blockDone();
    if (!done && elapsed_s < library_.blockTimeout_s()) return;
    if (!done)
      sink_->publishEvent({now_ms(), "robot_block_timeout", static_cast<double>(block_),
                           detail(motion_->action, R"(,"timeout_s":)" + std::to_string(library_.blockTimeout_s()))});
    ++block_;
    blockStarted_ = false;
    return;
  }
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - motionStart_).count();
  if (elapsed_s >= motion_->minDuration_s) finishMotion("done");
}

void YarpBodyWorker::finishMotion(const std::string& how) {
  sink_->publishEvent({now_ms(), "robot_motion_end", 0.0, detail(motion_->action, R"(,"end":")" + how + "\"")});
  sink_->motionEnded(motion_->generation);
  motion_.reset();
}

// --- YarpRobotBody ---

YarpRobotBody::YarpRobotBody(YarpRobotConfig config, ActionLibrary library, QObject* parent)
    : LiveSource("robot", jointVariables(), parent),
      config_(withOwnPrefix(std::move(config))),
      library_(std::move(library)),
      joints_(library_.restPose_deg()) {}

YarpRobotBody::~YarpRobotBody() { stop(); }

std::vector<double> YarpRobotBody::jointAngles_deg() const {
  std::lock_guard lock(mutex_);
  return joints_;
}

void YarpRobotBody::request(std::optional<eiha::core::ActionId> action) {
  if (state() == DeviceState::Lost || state() == DeviceState::Reconnecting) return;  // no robot to move
  std::lock_guard lock(mutex_);
  pending_ = Request{++generation_, action};
  busy_ = true;
  current_ = action;
}

void YarpRobotBody::execute(eiha::core::ActionId action) { request(action); }

void YarpRobotBody::moveToRest() { request(std::nullopt); }

bool YarpRobotBody::actionFinished() const {
  // While lost the trial goes on: nothing runs, so the robot counts as idle.
  const DeviceState s = state();
  if (s == DeviceState::Lost || s == DeviceState::Reconnecting) return true;
  std::lock_guard lock(mutex_);
  return !busy_;
}

std::optional<eiha::core::ActionId> YarpRobotBody::currentAction() const {
  if (actionFinished()) return std::nullopt;
  std::lock_guard lock(mutex_);
  return busy_ ? current_ : std::nullopt;
}

void YarpRobotBody::emergencyStop() {
  {
    std::lock_guard lock(mutex_);
    pending_.reset();
  }
  if (auto* w = static_cast<YarpBodyWorker*>(worker()))
    QMetaObject::invokeMethod(w, &YarpBodyWorker::stopAll, Qt::QueuedConnection);
}

std::vector<std::pair<std::string, int>> YarpRobotBody::partAxes() const {
  std::lock_guard lock(mutex_);
  return partAxes_;
}

std::optional<YarpRobotBody::Request> YarpRobotBody::takeRequest(uint64_t generation) {
  std::lock_guard lock(mutex_);
  if (!pending_ || pending_->generation <= generation) return std::nullopt;
  Request r = *pending_;
  pending_.reset();
  return r;
}

void YarpRobotBody::motionEnded(uint64_t generation) {
  std::lock_guard lock(mutex_);
  // ~0 = everything ended (connection lost); otherwise only the newest request ends the busy state.
  if (generation == ~0ull) pending_.reset();
  if (generation == ~0ull || (generation == generation_ && !pending_)) busy_ = false;
}

void YarpRobotBody::setJoint(int layoutJoint, double angle_deg) {
  {
    std::lock_guard lock(mutex_);
    joints_[static_cast<size_t>(layoutJoint)] = angle_deg;
  }
  publishValue(eiha::core::icubJointLimits()[static_cast<size_t>(layoutJoint)].name, angle_deg);
}

void YarpRobotBody::setPartAxes(std::vector<std::pair<std::string, int>> axes) {
  std::lock_guard lock(mutex_);
  partAxes_ = std::move(axes);
}

QObject* YarpRobotBody::createWorker() { return new YarpBodyWorker(config_, library_, this); }

void YarpRobotBody::startWorker(QObject* worker) {
  QMetaObject::invokeMethod(static_cast<YarpBodyWorker*>(worker), &YarpBodyWorker::open, Qt::QueuedConnection);
}

void YarpRobotBody::reconnectWorker(QObject* worker) {
  QMetaObject::invokeMethod(static_cast<YarpBodyWorker*>(worker), &YarpBodyWorker::reopen, Qt::QueuedConnection);
}

void YarpRobotBody::stopWorker(QObject* worker) { static_cast<YarpBodyWorker*>(worker)->close(); }

}  // namespace eiha::devices::yarp
