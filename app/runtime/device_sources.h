#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/runtime/trial_observer.h"
#include "devices/camera_source.h"
#include "devices/device_manager.h"
#include "devices/drum_source.h"
#include "devices/frame_source.h"
#include "devices/gaze_csv_replay.h"
#include "devices/pupil_source.h"
#include "devices/robot_body.h"
#include "devices/yarp/yarp_camera.h"
#include "devices/yarp/yarp_robot_body.h"

namespace eiha::app {

/// The real devices asked for on a command line; absent = stays simulated.
struct DeviceSourceSpec {
  std::optional<std::string> camera;      ///< "0" (index), "file.avi", "rtsp://..." / "http://..."
  std::optional<std::string> eyeTracker;  ///< "pupil://HOST[:PORT]" (port 50020 by default)
  std::optional<std::string> gazeCsv;     ///< "gaze_positions.csv[,SCENE_VIDEO]"
  std::optional<std::string> drum;        ///< "midi:PORT_NAME", "audio:DEVICE" ("audio:" = default), "file:PATH"
  std::optional<eiha::devices::yarp::YarpRobotConfig> robot;         ///< the real iCub's body over YARP
  std::optional<eiha::devices::yarp::YarpCameraConfig> robotCamera;  ///< its eye camera over YARP
  bool realTimeFiles = true;              ///< camera files play at their own frame rate (else as fast as possible)
  bool loopFiles = true;                  ///< camera files start again at their end
  bool any() const { return camera || eyeTracker || gazeCsv || drum || robot || robotCamera; }
};

/// Parsers of the CLI strings; std::invalid_argument naming the string when malformed.
/// parsePupilSpec is devices::parsePupilAddress, its message prefixed with "--eye-tracker: ".
eiha::devices::CameraConfig parseCameraSpec(const std::string& text);
eiha::devices::PupilConfig parsePupilSpec(const std::string& text);
eiha::devices::GazeReplayConfig parseGazeCsvSpec(const std::string& text);
eiha::devices::DrumConfig parseDrumSpec(const std::string& text);
/// "yarp://[HOST[:PORT]][/ROBOT_PREFIX]" (prefix /icub by default; no host = the name server
/// of YARP's configuration file, yarp.conf) in `dialect`.
eiha::devices::yarp::YarpRobotConfig parseYarpRobotSpec(const std::string& text,
                                                        eiha::devices::yarp::YarpDialect dialect);
/// True when `text` selects the real robot ("yarp://...").
bool isYarpRobotSpec(const std::string& text);

/// The live devices of one trial, started, with the device manager that
/// keeps reconnecting them. frameSources() go into the trial's extra sources
/// (they override the simulated variables); markerObserver() forwards trial
/// start/stop and each robot action to Pupil Capture as annotations.
/// Keep this object alive for the whole trial. Construct and destroy on one thread.
class DeviceSources {
 public:
  /// Builds and starts the devices of `spec` (a Qt core application is created if none exists).
  /// Throws std::invalid_argument for a malformed spec; a device that cannot be reached
  /// starts as lost and is retried (the trial runs with its variables missing).
  explicit DeviceSources(const DeviceSourceSpec& spec);
  ~DeviceSources();

  /// Non-owning handles for TrialRunnerConfig::extraSources (valid while this object lives).
  std::vector<std::shared_ptr<eiha::devices::FrameSource>> frameSources() const;
  /// Handles that share ownership of `devices`: the devices live (and run) as long as any handle does.
  static std::vector<std::shared_ptr<eiha::devices::FrameSource>> sharedFrameSources(
      const std::shared_ptr<DeviceSources>& devices);
  /// Sends annotations to the eye tracker (no-op without a Pupil eye tracker). Not owned by the caller.
  TrialObserver* markerObserver();
  eiha::devices::DeviceManager& manager() { return *manager_; }
  /// The real robot's body (null without --robot yarp://...); owned by manager().
  eiha::devices::yarp::YarpRobotBody* robotBody() const { return robot_; }
  /// A handle on the body that shares ownership of `devices` (null without a real robot).
  static std::shared_ptr<eiha::devices::RobotBody> sharedRobotBody(const std::shared_ptr<DeviceSources>& devices);
  /// "camera=live, eye-tracker=lost (reason)..." for logs and the CLI.
  std::string stateSummary() const;

 private:
  class MarkerObserver;
  std::unique_ptr<eiha::devices::DeviceManager> manager_;
  eiha::devices::PupilSource* pupil_ = nullptr;  // owned by manager_
  eiha::devices::yarp::YarpRobotBody* robot_ = nullptr;  // owned by manager_
  std::unique_ptr<MarkerObserver> markers_;
};

/// Blocks until the real robot is live (std::runtime_error with its reason when it is lost or
/// not live after `timeout_ms`).
void waitForRobot(const eiha::devices::yarp::YarpRobotBody& body, int timeout_ms = 15000);
/// The first command of a trial, once the researcher confirmed: moves to the rest pose at the
/// body's low speed and blocks until it arrived (std::runtime_error when the robot is lost).
void moveRobotToRest(eiha::devices::yarp::YarpRobotBody& body);

/// Creates a QCoreApplication if the process has none (Qt Multimedia and the
/// device threads need one). Call on the main thread.
void ensureQtApplication();

}  // namespace eiha::app
