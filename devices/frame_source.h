#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/sensor_layout.h"
#include "core/sensorimotor_frame.h"
#include "core/trial_event.h"

namespace eiha::devices {

/// Connection state of a live source, as the device manager and the status bar show it.
enum class DeviceState { Connecting, Live, Lost, Reconnecting, Stopped };

/// "connecting", "live", "lost", "reconnecting", "stopped".
const char* deviceStateName(DeviceState state);

/// A camera image a source produced, for video recording and views.
struct SourceImage {
  std::string kind;  ///< "robot_camera" (the robot's eye) or "scene_camera" (the eye tracker's scene view)
  int64_t t_ms = 0;  ///< session clock when the image was taken
  cv::Mat bgr;       ///< 8-bit BGR image (shared, do not modify)
};

/// A source of some of the sensorimotor variables (camera: image_00..63 and
/// face_detected; eye tracker: attention; drum: beat_detected; the simulation:
/// all of them). The frame assembler samples every source at 10 Hz.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// Short name used in messages, events and the status bar: "camera", "eye-tracker", "drum", "simulation".
  virtual std::string name() const = 0;
  /// Layout names of the variables this source supplies.
  virtual std::vector<std::string> variables() const = 0;
  /// Writes the latest value of each of its variables into `frame` (NaN when
  /// the device is lost), and appends the events that happened since the last
  /// call (beats, gaze, face found/lost, device_lost/device_back...).
  /// Thread safe and non-blocking; called on the trial thread.
  virtual void sample(int64_t t_ms, const eiha::core::SensorLayout& layout, eiha::core::SensorimotorFrame& frame,
                      std::vector<eiha::core::TrialEvent>& events) = 0;
  /// Current connection state. Thread safe.
  virtual DeviceState state() const = 0;
  /// Camera kinds ("robot_camera", "scene_camera") whose rendered images this source
  /// replaces for the whole trial, whether or not it has delivered an image yet.
  virtual std::vector<std::string> replacesImageKinds() const { return {}; }
  /// Appends the newest camera image produced since the last call, if any (sources
  /// without a camera add nothing). Thread safe and non-blocking; called on the trial thread.
  virtual void takeImages(std::vector<SourceImage>& out) { (void)out; }
};

}  // namespace eiha::devices
