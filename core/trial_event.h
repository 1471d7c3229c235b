#pragma once

#include <cstdint>
#include <string>

namespace eiha::core {

/// Something that happened during a trial, on the session clock: the robot's
/// actions, the partner's beats and face changes, gaze samples, device state,
/// markers. Plain data, copyable across threads.
struct TrialEvent {
  int64_t t_ms = 0;    ///< milliseconds since trial start
  std::string kind;    ///< action_start, action_end, beat, face_lost, face_found, gaze,
                       ///< device_lost, device_back, marker, partner_hide_start, ...
  double value = 0.0;  ///< kind-specific number (beat velocity 0..1, gaze x, ...), 0 if none
  std::string detail;  ///< kind-specific JSON object text, e.g. {"action":"hide-face"}; "" if none
};

}  // namespace eiha::core
