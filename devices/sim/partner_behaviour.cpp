#include "devices/sim/partner_behaviour.h"

#include <algorithm>

#include "devices/sim/sim_geometry.h"
#include "devices/sim/sim_scene_camera.h"

namespace eiha::devices {

void turnHeadToGaze(PartnerState& state, double headFollow) {
  const Angles look = partnerLookAngles(SimSceneCamera::gazePoint(state.gaze));
  state.headYaw_deg = headFollow * look.yaw_deg;
  state.headPitch_deg = headFollow * look.pitch_deg;
}

double clippedNormal(eiha::core::Random& random, double mean, double sd, double lo, double hi) {
  return std::clamp(random.normal(mean, sd), lo, hi);
}

std::vector<double> drumBeatTimes(eiha::core::Random& random, double first_s, int beatsMin, int beatsMax,
                                  double intervalMean_s, double intervalSd_s, double intervalMin_s,
                                  double intervalMax_s) {
  const int span = std::max(0, beatsMax - beatsMin);
  const int beats = beatsMin + static_cast<int>(random.below(static_cast<uint64_t>(span) + 1));
  std::vector<double> times;
  double t = first_s;
  for (int i = 0; i < beats; ++i) {
    times.push_back(t);
    t += clippedNormal(random, intervalMean_s, intervalSd_s, intervalMin_s, intervalMax_s);
  }
  return times;
}

}  // namespace eiha::devices
