#pragma once
// Synthetic agent snapshots for recorder tests: values are a closed-form
// function of (step, variable) so a test can check every stored byte without
// trusting the code under test.

#include <cmath>
#include <cstdint>

#include "core/agent.h"
#include "core/sensor_layout.h"

namespace eiha::testing {

/// Raw value of variable `v` at `step`: inside [lo, hi], exactly representable as float.
inline double syntheticRaw(const core::SensorLayout& layout, int64_t step, size_t v) {
  const auto& var = layout[v];
  const int k = static_cast<int>((step * 7 + static_cast<int64_t>(v) * 13) % 16);  // 0..15
  return var.lo + (var.hi - var.lo) * (k / 16.0);                                  // k/16 is exact in binary
}

/// Bin of syntheticRaw with 8 equal bins: floor(k/16 * 8) = k / 2.
inline uint8_t syntheticBin(int64_t step, size_t v) {
  return static_cast<uint8_t>(((step * 7 + static_cast<int64_t>(v) * 13) % 16) / 2);
}

/// A snapshot at 10 Hz (t_ms = 100 * step): every second step from step 20 on
/// creates experience step/2 - 9 (1, 2, ...); from step 64 on the neighbour
/// list holds the three experiences created 20, 21, 22 creations earlier, at
/// distances 0.5, 1.0, 1.5; experience e is merged into e - 1 when e % 10 == 3
/// (at the step after its creation + 40), forgotten when e % 10 == 7.
inline core::AgentSnapshot syntheticSnapshot(const core::SensorLayout& layout, int64_t step) {
  core::AgentSnapshot s;
  s.step = step;
  s.t_ms = step * 100;
  for (size_t v = 0; v < layout.size(); ++v) {
    s.raw.push_back(syntheticRaw(layout, step, v));
    s.quantised.push_back(syntheticBin(step, v));
  }
  s.attention = (step % 10) / 10.0;
  s.hideScore = (step % 4) / 4.0;
  s.drumScore = (step % 5) / 5.0 - 0.5;
  s.reward = s.attention + s.hideScore + s.drumScore;
  s.executing = core::ActionRepertoire::fromIndex(static_cast<int>((step / 15) % core::kActionCount));
  if (step % 15 == 0) s.chosen = s.executing;
  s.temperature = 0.25;
  if (step >= 20 && step % 2 == 0) {
    const core::ExperienceId id = step / 2 - 9;
    s.created = id;
    s.changes.push_back({core::ExperienceChange::Kind::Created, id, 0, step});
  }
  s.current = step >= 20 ? std::optional<core::ExperienceId>(step / 2 - 9) : std::nullopt;
  const core::ExperienceId newest = step >= 20 ? step / 2 - 9 : 0;
  if (step >= 64) {
    for (int r = 0; r < 3; ++r) {
      core::Neighbour n;
      n.id = newest - 20 - r;
      n.distance = 0.5 * (r + 1);
      n.value = 0.01 * static_cast<double>(step) + r;
      n.mass = static_cast<uint64_t>(r + 1);
      n.actionCounts[r] = static_cast<uint32_t>(r + 1);
      s.neighbours.push_back(n);
    }
  }
  // Settling 40 frames after creation: the experience created at step - 40.
  if (step >= 60 && step % 2 == 0) {
    const core::ExperienceId settling = (step - 40) / 2 - 9;
    if (settling % 10 == 3) s.changes.push_back({core::ExperienceChange::Kind::Merged, settling, settling - 1, step});
    if (settling % 10 == 7) s.changes.push_back({core::ExperienceChange::Kind::Forgotten, settling, 0, step});
  }
  s.experienceCount = static_cast<size_t>(newest);
  return s;
}

}  // namespace eiha::testing
