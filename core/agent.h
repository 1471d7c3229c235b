#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/action_selector.h"
#include "core/engine_parameters.h"
#include "core/experience_space.h"
#include "core/motivation.h"
#include "core/quantizer.h"
#include "core/sensor_layout.h"
#include "core/sensorimotor_frame.h"
#include "core/short_term_memory.h"

namespace eiha::core {

/// What the agent did at one step, for views and the recorder. Plain data, copyable across threads.
struct AgentSnapshot {
  int64_t step = 0;
  int64_t t_ms = 0;
  std::vector<double> raw;         ///< the frame as fed to the experience space (scores filled in)
  std::vector<uint8_t> quantised;  ///< its bins
  double attention = 0.0;
  double hideScore = 0.0;
  double drumScore = 0.0;
  double reward = 0.0;
  ActionId executing = ActionId::Home;    ///< action executing during this frame
  std::optional<ActionId> chosen;         ///< action chosen at this step (robot was idle)
  std::optional<Selection> selection;     ///< details of that choice
  std::optional<ExperienceId> created;    ///< experience created at this step
  std::optional<ExperienceId> current;    ///< the robot's current experience
  std::vector<Neighbour> neighbours;      ///< the neighbour list the selector saw
  std::vector<ExperienceChange> changes;  ///< experiences created / merged / forgotten
  double temperature = 0.0;
  size_t experienceCount = 0;
};

/// The EIHA engine for one trial: short-term memory, motivation, experience
/// space and action selection, stepped once per 10 Hz frame. Deterministic
/// from its seed. Not thread safe: own it from one thread.
class Agent {
 public:
  Agent(EngineParameters parameters, uint64_t seed);

  /// Feeds one frame (values in layout order; drum_score, hide_score and, in
  /// the original layout, action and reward are filled in by the agent).
  /// `robotIdle` = the previous action has finished; then the next action is
  /// chosen and returned (the caller starts it on the robot).
  std::optional<ActionId> step(const SensorimotorFrame& frame, bool robotIdle);

  const AgentSnapshot& snapshot() const { return snapshot_; }
  const SensorLayout& layout() const { return layout_; }
  const ExperienceSpace& experiences() const { return *space_; }
  const EngineParameters& parameters() const { return parameters_; }
  ActionId executing() const { return executing_; }
  int64_t steps() const { return nextStep_; }
  uint64_t seed() const { return seed_; }

 private:
  EngineParameters parameters_;
  uint64_t seed_;
  SensorLayout layout_;
  Quantizer quantizer_;
  ShortTermMemory stm_;
  Motivation motivation_;
  std::unique_ptr<ExperienceSpace> space_;
  ActionSelector selector_;
  ActionId executing_ = ActionId::Home;
  int64_t nextStep_ = 0;
  AgentSnapshot snapshot_;
  struct Slots {
    size_t face, beat, attention, drum, hide;
    std::optional<size_t> action, reward;
  } slots_;
};

}  // namespace eiha::core
