#pragma once

#include <vector>

#include "core/random.h"
#include "devices/partner_model.h"

namespace eiha::devices {

/// Pieces of behaviour the simulated partner profiles share.

/// Turns the head toward the current gaze target: `headFollow` of the gaze shift
/// (SimSceneCamera::gazePoint, partnerLookAngles) is made by the head, the rest by the eyes.
void turnHeadToGaze(PartnerState& state, double headFollow);

/// Normal(mean, sd) clipped to [lo, hi].
double clippedNormal(eiha::core::Random& random, double mean, double sd, double lo, double hi);

/// Times (s) of one drumming turn's beats: the first at first_s, a count uniform in
/// [beatsMin, beatsMax], intervals normal (mean, sd) clipped to [lo, hi]. Draws the count
/// first, then one interval per beat.
std::vector<double> drumBeatTimes(eiha::core::Random& random, double first_s, int beatsMin, int beatsMax,
                                  double intervalMean_s, double intervalSd_s, double intervalMin_s,
                                  double intervalMax_s);

}  // namespace eiha::devices
