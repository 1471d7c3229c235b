#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/random.h"
#include "devices/face_detector.h"
#include "devices/frame_source.h"
#include "devices/sim/sim_robot_camera.h"
#include "devices/sim/sim_scene_camera.h"
#include "devices/sim/simulated_icub.h"
#include "devices/sim/simulated_partner.h"
#include "devices/sim/teaching_partner.h"

namespace eiha::devices {

/// How the simulation produces face_detected, attention and beat_detected.
enum class SimPerception {
  Truth,  ///< from the simulation's ground truth with documented noise (fast)
  Real,   ///< the OpenCV Haar detector runs on the rendered robot-camera frame
};

/// Parameters of the simulated sensors (docs/simulation.md).
struct SimSensorParameters {
  SimPerception perception = SimPerception::Truth;
  /// Render full-resolution camera images (robot 320 x 240, scene 640 x 480)
  /// every frame. Always on in Real perception.
  bool renderImages = false;
  int cameraWidth = 320, cameraHeight = 240;
  int lowResWidth = 64, lowResHeight = 48;  ///< truth mode renders this small for the 64 image cells
  double imageNoiseSd = 3.0;                ///< sensor noise, grey levels
  // Truth-mode face detection (robot camera).
  double faceDetectFrontal = 0.95;  ///< per-frame detection probability, face turned to the robot
  double faceYawFree_deg = 10.0;    ///< head yaw up to this is frontal ...
  double faceYawLost_deg = 40.0;    ///< ... and at this the face is never found (linear between)
  double facePitchFree_deg = 10.0;
  double facePitchLost_deg = 45.0;
  double faceFalsePositive = 0.02;  ///< a face "found" while covered or absent
  double occlusionLimit = 0.5;      ///< covered fraction above which the face cannot be found
  // Gaze tracker.
  double gazeJitter_deg = 1.0;  ///< sd of the tracker's angular error, each axis
  double gazeDropout = 0.02;    ///< fraction of frames without a valid gaze sample (blinks, tracking loss)
  FaceDetectorConfig detector;  ///< Real perception
};

/// Which partner sits in the simulated room, with the parameters of each profile.
struct SimulatedPartnerConfig {
  PartnerProfile profile = PartnerProfile::Teacher;
  TeacherParameters teacher;           ///< used by the teacher profile
  SimulatedPartnerParameters naive;    ///< used by the naive profile

  /// The naive profile with these parameters.
  static SimulatedPartnerConfig naiveWith(SimulatedPartnerParameters parameters) {
    SimulatedPartnerConfig c;
    c.profile = PartnerProfile::Naive;
    c.naive = parameters;
    return c;
  }
};

/// The partner model for a configuration, seeded.
std::unique_ptr<PartnerModel> makePartner(const SimulatedPartnerConfig& config, uint64_t seed);

/// The simulated room: the iCub, the human partner and their sensors, as one
/// FrameSource ("simulation") that supplies every layout variable except the
/// engagement scores. sample() advances the robot and the partner to t_ms
/// (virtual time), then perceives: joint encoders, the robot camera's 8x8
/// intensity image (intensityGrid8x8 of the rendering), face_detected,
/// beat_detected (a partner beat on the e-drum in the last frame interval),
/// attention (gaze point inside the robot's face box in the scene view).
/// Events: action_end, beat (partner and robot), face_lost / face_found,
/// the partner's turn and gaze events. Not thread safe: call from the trial
/// thread only (the thread-safety note of FrameSource does not hold here).
class SimulatedWorld : public FrameSource {
 public:
  SimulatedWorld(ActionLibrary actions, const SimulatedPartnerConfig& partner, SimSensorParameters sensors, uint64_t seed);

  std::string name() const override { return "simulation"; }
  std::vector<std::string> variables() const override;
  void sample(int64_t t_ms, const eiha::core::SensorLayout& layout, eiha::core::SensorimotorFrame& frame,
              std::vector<eiha::core::TrialEvent>& events) override;
  DeviceState state() const override { return DeviceState::Live; }

  /// Starts the robot's next action at t_ms (the partner sees it start);
  /// appends the action_start event.
  void startAction(int64_t t_ms, eiha::core::ActionId action, std::vector<eiha::core::TrialEvent>& events);

  /// Turns full-resolution rendering on or off (the GUI asks for it).
  void setRenderImages(bool on) { sensors_.renderImages = on; }
  bool rendersImages() const { return sensors_.renderImages || sensors_.perception == SimPerception::Real; }

  const SimulatedICub& robot() const { return robot_; }
  const PartnerModel& partner() const { return *partner_; }
  const SimSensorParameters& sensorParameters() const { return sensors_; }
  /// Latest full-resolution images (empty until rendered).
  const cv::Mat& robotCameraImage() const { return robotImage_; }
  const cv::Mat& sceneImage() const { return sceneImage_; }
  /// Latest scene geometry (robot face box, gaze point) in 640 x 480 scene pixels.
  const SceneGeometry& sceneGeometry() const { return scene_; }
  /// Latest faces found in the robot camera (Real: detector boxes; Truth: the drawn face if detected).
  const std::vector<cv::Rect>& faces() const { return faces_; }
  bool faceDetected() const { return faceDetected_; }
  bool attention() const { return attention_; }

 private:
  double truthFaceProbability(double occlusion) const;

  SimulatedICub robot_;
  std::unique_ptr<PartnerModel> partner_;
  SimSensorParameters sensors_;
  eiha::core::Random random_;
  uint64_t noiseSeed_;
  SimRobotCamera camera_;
  std::unique_ptr<FaceDetector> detector_;
  int64_t last_ms_ = 0;
  bool first_ = true;
  std::optional<bool> lastFace_;
  bool faceDetected_ = false;
  bool attention_ = false;
  std::vector<cv::Rect> faces_;
  SceneGeometry scene_;
  cv::Mat robotImage_, sceneImage_;
  struct Slots {
    size_t image0, joint0, face, beat, attention;
  };
  std::optional<Slots> slots_;
  const eiha::core::SensorLayout* slotsLayout_ = nullptr;
};

}  // namespace eiha::devices
