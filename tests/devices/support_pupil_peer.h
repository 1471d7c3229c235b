#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "devices/pupil_messages.h"

namespace zmq {
class context_t;
class socket_t;
}  // namespace zmq

namespace eiha::devices::testing {

/// A stand-in for Pupil Capture on loopback (127.0.0.1) with real ZeroMQ
/// sockets: Pupil Remote (REP) answering SUB_PORT, PUB_PORT, t and v and
/// acknowledging notifications; the IPC backbone's output (PUB, what clients
/// SUBscribe to) and input (SUB, where clients PUBlish annotations).
/// Pupil time is the steady clock in seconds plus kEpochOffset_s.
class PupilPeer {
 public:
  static constexpr double kEpochOffset_s = 1000.0;

  PupilPeer();
  ~PupilPeer();

  int remotePort() const { return remotePort_; }
  int backbonePubPort() const { return backboneOutPort_; }  ///< answered to SUB_PORT
  int backboneSubPort() const { return backboneInPort_; }   ///< answered to PUB_PORT

  /// Pupil time now (seconds).
  static double pupilTime();

  /// Publishes raw frames on the backbone (test thread only).
  void publish(const std::vector<std::string>& parts);
  void publishGaze(double normX, double normY, double confidence);
  void publishScene(const cv::Mat& bgr, int64_t index);

  /// Annotations received so far. Thread safe.
  std::vector<AnnotationDatum> annotations() const;
  /// Remote requests received so far ("SUB_PORT", "t", "notify.start_plugin"...). Thread safe.
  std::vector<std::string> requests() const;

  /// Closes every socket (the peer vanishes); restart() binds the same ports again.
  void shutdown();
  void restart();

 private:
  void bind(bool samePorts);
  void serve();

  std::unique_ptr<zmq::context_t> context_;
  std::unique_ptr<zmq::socket_t> remote_;       // serve thread
  std::unique_ptr<zmq::socket_t> backboneOut_;  // test thread
  std::unique_ptr<zmq::socket_t> backboneIn_;   // serve thread
  int remotePort_ = 0, backboneOutPort_ = 0, backboneInPort_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  std::vector<AnnotationDatum> annotations_;
  std::vector<std::string> requests_;
};

}  // namespace eiha::devices::testing
