#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/action_selector.h"
#include "core/experience_space.h"
#include "core/motivation.h"
#include "core/short_term_memory.h"

namespace eiha::core {

/// What goes into the sensor layout.
struct LayoutParameters {
  bool actionAndRewardVariables = false;  ///< original code: action and reward are experience variables
  int bins = 8;                           ///< equal-width bins per variable (paper: 8; the original ran with 5)

  bool operator==(const LayoutParameters&) const = default;
};

/// Every parameter of the engine, one struct per module, defaults from the paper.
struct EngineParameters {
  LayoutParameters layout;
  ExperienceParameters experience;
  StmParameters stm;
  MotivationParameters motivation;
  SelectorParameters selector;
  double frameRate_hz = 10.0;  ///< control loop rate

  /// The paper's conditions: "stm" (4 s memory), "truncated" (1 s), "none" (module off),
  /// following the paper where it speaks and the original system as it ran where it is
  /// silent; and "original-stm", "original-truncated", "original-none": everything as
  /// the original ran (docs/engine.md, table "Paper, as run, default").
  static std::optional<EngineParameters> preset(std::string_view name);
  /// Everything as the original system ran, with the given condition's memory.
  static EngineParameters asRun(std::string_view condition);
  static std::vector<std::string> presetNames();

  /// Checks every value; returns one message per problem, naming the parameter
  /// (e.g. "stm.mem_length_s must be > 0 (got -1)"). Empty when valid.
  std::vector<std::string> validate() const;

  bool operator==(const EngineParameters&) const = default;
};

}  // namespace eiha::core
