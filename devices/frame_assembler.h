#pragma once

#include <cstdint>
#include <vector>

#include "core/sensor_layout.h"
#include "core/sensorimotor_frame.h"
#include "core/trial_event.h"
#include "devices/frame_source.h"

namespace eiha::devices {

/// Builds one core::SensorimotorFrame from the latest state of every source.
/// Sources are sampled in the order given; a later source overwrites the
/// variables of an earlier one, so put the simulation first and the real
/// devices after it (a real device overrides the simulated variables it
/// feeds; while it is lost they are NaN, not simulated). Variables no source
/// supplies are NaN. The trial samples it at 10 Hz (every 100 ms).
///
/// Thread affinity: one thread (the trial's); the sources are thread safe.
class FrameAssembler {
 public:
  static constexpr int kPeriod_ms = 100;  ///< 10 Hz

  /// `sources` are not owned and must outlive the assembler.
  FrameAssembler(eiha::core::SensorLayout layout, std::vector<FrameSource*> sources);

  /// One frame at session time `t_ms`; appends the sources' events (in source order) to `events`.
  eiha::core::SensorimotorFrame assemble(int64_t t_ms, std::vector<eiha::core::TrialEvent>& events);

  const eiha::core::SensorLayout& layout() const { return layout_; }
  const std::vector<FrameSource*>& sources() const { return sources_; }

 private:
  eiha::core::SensorLayout layout_;
  std::vector<FrameSource*> sources_;
};

}  // namespace eiha::devices
