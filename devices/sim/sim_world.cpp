#include "devices/sim/sim_world.h"

#include <algorithm>
#include <cmath>

#include "core/analysis/interaction_log.h"
#include "devices/intensity_grid.h"

namespace eiha::devices {

using eiha::core::TrialEvent;

namespace {
double linearFalloff(double value_deg, double free_deg, double lost_deg) {
  const double a = std::fabs(value_deg);
  if (a <= free_deg) return 1.0;
  if (a >= lost_deg) return 0.0;
  return 1.0 - (a - free_deg) / (lost_deg - free_deg);
}
constexpr double kRobotHitVelocity = 0.75;  // loudness of the robot's toy-drum hit, 0..1 (logged only)
}  // namespace

std::unique_ptr<PartnerModel> makePartner(const SimulatedPartnerConfig& config, uint64_t seed) {
  if (config.profile == PartnerProfile::Naive) return std::make_unique<SimulatedPartner>(config.naive, seed);
  return std::make_unique<TeachingPartner>(config.teacher, seed);
}

SimulatedWorld::SimulatedWorld(ActionLibrary actions, const SimulatedPartnerConfig& partner, SimSensorParameters sensors,
                               uint64_t seed)
    : robot_(std::move(actions)),
      partner_(makePartner(partner, eiha::core::deriveSeed(seed, 1))),
      sensors_(sensors),
      random_(eiha::core::deriveSeed(seed, 2)),
      noiseSeed_(eiha::core::deriveSeed(seed, 3)) {
  if (sensors_.perception == SimPerception::Real) detector_ = std::make_unique<FaceDetector>(sensors_.detector);
}

std::vector<std::string> SimulatedWorld::variables() const {
  std::vector<std::string> names;
  for (int i = 0; i < eiha::core::SensorLayout::kImageCells; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "image_%02d", i);
    names.emplace_back(name);
  }
  for (const auto& joint : eiha::core::icubJointLimits()) names.push_back(joint.name);
  for (const char* n : {"face_detected", "beat_detected", "attention"}) names.emplace_back(n);
  return names;
}

double SimulatedWorld::truthFaceProbability(double occlusion) const {
  const SimSensorParameters& s = sensors_;
  if (occlusion > s.occlusionLimit) return s.faceFalsePositive;
  const PartnerState& p = partner_->state();
  const double pose = linearFalloff(p.headYaw_deg, s.faceYawFree_deg, s.faceYawLost_deg) *
                      linearFalloff(p.headPitch_deg, s.facePitchFree_deg, s.facePitchLost_deg);
  return std::max(s.faceFalsePositive, s.faceDetectFrontal * pose * (1.0 - occlusion));
}

void SimulatedWorld::startAction(int64_t t_ms, eiha::core::ActionId action, std::vector<TrialEvent>& events) {
  robot_.execute(action);
  events.push_back({t_ms, "action_start", 0.0, eiha::core::actionEventDetail(action)});
  partner_->robotActionStarted(t_ms, action);
}

void SimulatedWorld::sample(int64_t t_ms, const eiha::core::SensorLayout& layout, eiha::core::SensorimotorFrame& frame,
                            std::vector<TrialEvent>& events) {
  if (slotsLayout_ != &layout) {
    slots_ = Slots{layout.require("image_00"), layout.firstJoint(), layout.require("face_detected"),
                   layout.require("beat_detected"), layout.require("attention")};
    slotsLayout_ = &layout;
  }
  std::vector<TrialEvent> produced;
  const int64_t from_ms = first_ ? t_ms : last_ms_;

  // 1. The robot moves.
  const RobotMotionReport motion = robot_.advance(static_cast<double>(t_ms - from_ms) / 1000.0);
  for (double after_s : motion.drumContactsAfter_s)
    produced.push_back({from_ms + std::llround(after_s * 1000.0), "beat", kRobotHitVelocity, R"({"source":"robot"})"});
  if (motion.finished) {
    const int64_t end_ms =
        std::min(t_ms, from_ms + static_cast<int64_t>(std::llround(motion.finishedAfter_s * 1000.0)));
    produced.push_back({end_ms, "action_end", 0.0, eiha::core::actionEventDetail(*motion.finished)});
    partner_->robotActionEnded(end_ms, *motion.finished);
  }

  // 2. The partner acts.
  const size_t partnerFirst = produced.size();
  partner_->advance(t_ms, produced);
  bool beat = false;
  for (size_t i = partnerFirst; i < produced.size(); ++i)
    if (produced[i].kind == "beat" && produced[i].t_ms > from_ms - (first_ ? 1 : 0) && produced[i].t_ms <= t_ms)
      beat = true;

  // 3. Perception.
  const PartnerState& partner = partner_->state();
  const std::vector<double>& joints = robot_.joints();
  const uint64_t noiseSeed = eiha::core::deriveSeed(noiseSeed_, static_cast<uint64_t>(t_ms));
  RobotCameraFrame view;
  if (rendersImages()) {
    view =
        camera_.render(joints, partner, sensors_.cameraWidth, sensors_.cameraHeight, noiseSeed, sensors_.imageNoiseSd);
    robotImage_ = view.bgr;
  } else {
    view =
        camera_.render(joints, partner, sensors_.lowResWidth, sensors_.lowResHeight, noiseSeed, sensors_.imageNoiseSd);
  }
  const std::array<double, 64> grid = intensityGrid8x8(view.bgr);

  faces_.clear();
  if (sensors_.perception == SimPerception::Real) {
    faces_ = detector_->detect(view.bgr);
    faceDetected_ = !faces_.empty();
  } else {
    faceDetected_ = random_.chance(truthFaceProbability(view.faceOcclusion));
    if (faceDetected_ && view.faceBox) {
      const double s = static_cast<double>(sensors_.cameraWidth) / view.bgr.cols;
      faces_.push_back(cv::Rect(cvRound(view.faceBox->x * s), cvRound(view.faceBox->y * s),
                                cvRound(view.faceBox->width * s), cvRound(view.faceBox->height * s)));
    }
  }
  const bool gazeValid = !random_.chance(sensors_.gazeDropout);
  const cv::Point2d offset(random_.normal(0.0, sensors_.gazeJitter_deg), random_.normal(0.0, sensors_.gazeJitter_deg));
  scene_ = SimSceneCamera::geometry(partner, offset, gazeValid);
  attention_ = scene_.gaze && scene_.robotFaceBox &&
               scene_.robotFaceBox->contains(cv::Point(cvRound(scene_.gaze->x), cvRound(scene_.gaze->y)));
  if (rendersImages()) sceneImage_ = SimSceneCamera::render(joints, partner, scene_);

  if (lastFace_ != faceDetected_) {
    if (lastFace_.has_value()) produced.push_back({t_ms, faceDetected_ ? "face_found" : "face_lost", 0.0, ""});
    lastFace_ = faceDetected_;
  }

  // 4. The frame.
  const Slots& s = *slots_;
  for (int i = 0; i < 64; ++i) frame.values[s.image0 + static_cast<size_t>(i)] = grid[static_cast<size_t>(i)];
  for (size_t j = 0; j < joints.size(); ++j) frame.values[s.joint0 + j] = joints[j];
  frame.values[s.face] = faceDetected_ ? 1.0 : 0.0;
  frame.values[s.beat] = beat ? 1.0 : 0.0;
  frame.values[s.attention] = attention_ ? 1.0 : 0.0;

  std::stable_sort(produced.begin(), produced.end(),
                   [](const TrialEvent& a, const TrialEvent& b) { return a.t_ms < b.t_ms; });
  events.insert(events.end(), produced.begin(), produced.end());
  last_ms_ = t_ms;
  first_ = false;
}

}  // namespace eiha::devices
