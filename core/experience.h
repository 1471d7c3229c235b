#pragma once

#include <array>
#include <cstdint>

#include "core/action_repertoire.h"
#include "core/stored_window.h"

namespace eiha::core {

using ExperienceId = int64_t;  ///< 1, 2, 3... in creation order within one trial

/// One remembered experience: the window of h quantised frames (packed once a search
/// stores it, see StoredWindow), its value (future reward), and the actions credited to it.
struct Experience {
  ExperienceId id = 0;
  int64_t createdStep = 0;  ///< step (frame index) of the window's newest frame
  double value = 0.0;       ///< future value (MAX rule), decaying every frame
  std::array<uint32_t, kActionCount> actionCounts{};
  StoredWindow window;

  /// Total action count (merged experiences add up).
  uint64_t mass() const {
    uint64_t m = 0;
    for (uint32_t c : actionCounts) m += c;
    return m;
  }
  /// The action credited most often (lowest index on ties), or nullopt when none.
  std::optional<ActionId> dominantAction() const;
};

/// A neighbour of the current experience as the action selector sees it.
struct Neighbour {
  ExperienceId id = 0;
  double distance = 0.0;  ///< information distance, mean bits per variable
  double value = 0.0;
  uint64_t mass = 0;
  std::array<uint32_t, kActionCount> actionCounts{};
};

}  // namespace eiha::core
