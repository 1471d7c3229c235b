#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QTimer>

#include "devices/action_library.h"
#include "devices/live_source.h"
#include "devices/robot_body.h"
#include "devices/yarp/yarp_control_board.h"

namespace eiha::devices::yarp {

/// How to reach the robot and how to drive it.
struct YarpRobotConfig {
  YarpNameServerAddress nameServer{"127.0.0.1", 10000};
  std::string robotPrefix = "/icub";
  YarpDialect dialect = YarpDialect::V3;
  /// Prefix of this process's connection names (default "/eiha/<pid>"); each connection is
  /// <ownPrefix>/<part>/rpc or <ownPrefix>/<part>/state:i.
  std::string ownPrefix;
  bool registerPorts = true;      ///< register the connection names on the name server
  int rpcTimeout_ms = 1000;       ///< each RPC's reply timeout
  int pollInterval_ms = 50;       ///< motion-done polling and encoder reading period
  int encoderSilence_ms = 1000;   ///< no encoder message on state:o for this long -> lost
  double restSpeed_deg_s = 10.0;  ///< the low speed of the first move to the rest pose
  std::vector<std::string> parts = {"head", "torso", "left_arm", "right_arm"};
};

/// The control-board part and joint of a layout joint (0..37): head 0-5, left_arm 0-15, right_arm 0-15.
struct PartJoint {
  std::string part;
  int joint = 0;
};
PartJoint partJointOf(int layoutJoint);
/// Joints each part must have for the 38 variables (head 6, left_arm / right_arm 16, torso 0).
int jointsNeeded(const std::string& part);
/// Empty when every target of `block` is inside the iCub limits; else a message naming the joint.
std::string checkJointLimits(const ActionBlock& block);
/// "/eiha/<pid>".
std::string defaultOwnPrefix();

class YarpRobotBody;

/// The robot's connections in the "robot" thread: one RPC and one encoder stream per part,
/// a poll timer that reads the encoders and runs the current motion block by block
/// (reference speeds, position moves, motion-done polling, the 5 s block timeout).
/// Any YARP error: stop and hold (best effort), then the body is Lost.
/// Lives in the robot thread; control through queued slots.
class YarpBodyWorker : public QObject {
  Q_OBJECT

 public:
  YarpBodyWorker(YarpRobotConfig config, ActionLibrary library, YarpRobotBody* sink);
  ~YarpBodyWorker() override;

 public slots:
  void open();
  void reopen();
  /// Stops a running motion (stop + hold), closes the connections.
  void close();
  /// Stops every part and holds position; the motion is dropped.
  void stopAll();

 private:
  struct Part {
    std::string name;
    std::unique_ptr<YarpControlBoard> board;
    std::unique_ptr<YarpConnection> state;
    int axes = 0;
    std::chrono::steady_clock::time_point lastState;
  };
  void tick();
  void readEncoders();
  void advanceMotion();
  void startBlock();
  bool blockDone();
  void finishMotion(const std::string& how);
  void stopAndHold();
  void lose(const std::string& reason);
  Part& part(const std::string& name);
  int64_t now_ms() const;

  const YarpRobotConfig config_;  // immutable
  const ActionLibrary library_;   // immutable
  YarpRobotBody* const sink_;     // thread safe facade
  std::unique_ptr<YarpNameClient> names_;
  std::vector<std::unique_ptr<Part>> parts_;
  std::vector<std::string> registered_;
  QTimer* timer_ = nullptr;
  // The motion being run (robot thread only).
  struct Motion {
    uint64_t generation = 0;
    std::optional<eiha::core::ActionId> action;  // nullopt = the move to the rest pose
    std::vector<ActionBlock> blocks;
    double minDuration_s = 0.0;
  };
  std::optional<Motion> motion_;
  size_t block_ = 0;
  bool blockStarted_ = false;
  std::chrono::steady_clock::time_point blockStart_, motionStart_;
};

/// The real iCub over YARP as the trial's RobotBody and as a FrameSource ("robot": the 38
/// joint variables from the encoder streams; NaN while lost). execute() hands the action to
/// the robot thread, which runs exactly the blocks of resources/actions.json. A lost
/// connection stops the motion, finishes the action and records device_lost; the device
/// manager reconnects. Thread affinity: LiveSource's; the RobotBody calls, moveToRest()
/// and emergencyStop() are thread safe and non-blocking.
class YarpRobotBody : public LiveSource, public RobotBody {
  Q_OBJECT

 public:
  YarpRobotBody(YarpRobotConfig config, ActionLibrary library, QObject* parent = nullptr);
  ~YarpRobotBody() override;

  std::vector<double> jointAngles_deg() const override;
  void execute(eiha::core::ActionId action) override;
  bool actionFinished() const override;
  std::optional<eiha::core::ActionId> currentAction() const override;

  /// Moves every joint to the rest pose at the configured low speed (the first command of a
  /// trial, after the researcher confirmed). actionFinished() is false until it arrived.
  void moveToRest();
  /// Stops every part and holds (the emergency stop key). Thread safe.
  void emergencyStop();
  /// Parts and their joint counts, as found on the last connect.
  std::vector<std::pair<std::string, int>> partAxes() const;
  const YarpRobotConfig& config() const { return config_; }

  // --- called from the robot thread ---
  struct Request {
    uint64_t generation = 0;
    std::optional<eiha::core::ActionId> action;  // nullopt = rest pose
  };
  /// The request newer than `generation`, if any.
  std::optional<Request> takeRequest(uint64_t generation);
  /// The motion of `generation` is over (arrived, timed out or lost).
  void motionEnded(uint64_t generation);
  void setJoint(int layoutJoint, double angle_deg);
  void setPartAxes(std::vector<std::pair<std::string, int>> axes);

 protected:
  QObject* createWorker() override;
  void startWorker(QObject* worker) override;
  void reconnectWorker(QObject* worker) override;
  void stopWorker(QObject* worker) override;

 private:
  void request(std::optional<eiha::core::ActionId> action);

  const YarpRobotConfig config_;  // immutable
  const ActionLibrary library_;   // immutable
  mutable std::mutex mutex_;      // guards the members below
  std::vector<double> joints_;
  std::optional<Request> pending_;  // the newest request
  uint64_t generation_ = 0;
  bool busy_ = false;                            // a motion requested and not ended
  std::optional<eiha::core::ActionId> current_;  // its action
  std::vector<std::pair<std::string, int>> partAxes_;
};

}  // namespace eiha::devices::yarp
