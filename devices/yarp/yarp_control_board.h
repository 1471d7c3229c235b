#pragma once

#include <memory>
#include <string>
#include <vector>

#include "devices/yarp/yarp_connection.h"
#include "devices/yarp/yarp_name_client.h"

namespace eiha::devices::yarp {

/// The RPC port name of a part: <prefix>/<part>/rpc:i (3.x) or <prefix>/<part>/nws/rpc:i (4.x).
std::string controlBoardRpcPort(const std::string& robotPrefix, const std::string& part, YarpDialect dialect);

/// One control board part (head, torso, left_arm, right_arm) over its RPC port, in the
/// 3.x vocab dialect ([set] [pos] j p ...) or the 4.x method dialect (positionMoveOneRPC ...).
/// Angles in degrees, speeds in deg/s. Every call waits at most the RPC timeout; errors are
/// YarpError naming the port (Refused for [fail] / [nak] / an error status, WrongDialect when
/// the other dialect's ports or answers show up). Not thread safe (one device thread).
class YarpControlBoard {
 public:
  /// Looks the part up on the name server and connects as `ownName` (unique per connection).
  YarpControlBoard(YarpNameClient& names, const std::string& robotPrefix, const std::string& part,
                   const std::string& ownName, YarpDialect dialect, int timeout_ms);

  const std::string& part() const { return part_; }
  const std::string& rpcPort() const { return rpcPort_; }
  int axes();
  void setRefSpeed(int joint, double speed_deg_s);
  void positionMove(int joint, double target_deg);
  bool motionDone(int joint);
  std::vector<double> encoders();
  /// Puts a joint in position control (3.x [set] [icmd] [cmod] j [pos]; nothing in 4.x,
  /// whose position moves switch the mode themselves).
  void setPositionMode(int joint);
  /// Stops every joint (3.x [set] [stos]; 4.x has no stop method: the caller holds position).
  void stopAll();
  /// Unblocks a waiting call from another thread. Thread safe.
  void abort() { connection_->abort(); }

 private:
  /// Sends a setter and checks its status.
  void set(const Bottle& request);
  /// Sends a getter and returns its value item.
  BottleValue get(const Bottle& request);
  void checkStatus(const Bottle& reply, const Bottle& request) const;

  std::string part_;
  std::string rpcPort_;
  YarpDialect dialect_;
  std::unique_ptr<YarpConnection> connection_;
};

}  // namespace eiha::devices::yarp
