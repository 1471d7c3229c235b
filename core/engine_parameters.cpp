#include "core/engine_parameters.h"

#include <sstream>

#include "core/quantizer.h"

namespace eiha::core {

std::vector<std::string> EngineParameters::presetNames() {
  return {"stm", "truncated", "none", "original-stm", "original-truncated", "original-none"};
}

EngineParameters EngineParameters::asRun(std::string_view condition) {
  EngineParameters p = preset(condition).value();  // throws std::bad_optional_access for an unknown condition
  p.layout.actionAndRewardVariables = true;  // action and reward were experience variables
  p.layout.bins = 5;                         // the configured 8 never took effect (typo in the key)
  p.motivation = MotivationParameters::original();
  p.stm.resolution_hz = 20.0;  // configured 20 Hz on a 10 Hz input: 8 s window, 1 s / 5 s, divided by 80
  p.experience.mergeValue = MergeValue::Max;  // a merge kept the larger value
  p.experience.forgetBeforeMerge = true;
  return p;
}

std::optional<EngineParameters> EngineParameters::preset(std::string_view name) {
  constexpr std::string_view kOriginal = "original-";
  if (name.substr(0, kOriginal.size()) == kOriginal) {
    const std::string_view condition = name.substr(kOriginal.size());
    if (condition != "stm" && condition != "truncated" && condition != "none") return std::nullopt;
    return asRun(condition);
  }
  EngineParameters p;
  if (name == "stm") {
    p.stm.enabled = true;
    p.stm.memLength_s = 4.0;
  } else if (name == "truncated") {
    p.stm.enabled = true;
    p.stm.memLength_s = 1.0;
  } else if (name == "none") {
    p.stm.enabled = false;
  } else {
    return std::nullopt;
  }
  return p;
}

namespace {
struct Checker {
  std::vector<std::string>& problems;
  template <typename T>
  void require(bool ok, const char* name, const char* rule, T value) {
    if (ok) return;
    std::ostringstream m;
    m << name << " " << rule << " (got " << value << ")";
    problems.push_back(m.str());
  }
};
}  // namespace

std::vector<std::string> EngineParameters::validate() const {
  std::vector<std::string> problems;
  Checker c{problems};
  const auto& e = experience;
  static_assert(Quantizer::kMaxBins == 16, "the message below names the bound");
  c.require(layout.bins >= 2 && layout.bins <= Quantizer::kMaxBins, "layout.bins", "must be 2..16", layout.bins);
  c.require(e.horizon >= 2 && e.horizon <= 255, "experience.horizon", "must be 2..255 frames", e.horizon);
  c.require(e.granularity >= 1, "experience.granularity", "must be at least 1 frame", e.granularity);
  c.require(e.actionGap >= 0, "experience.action_gap", "must be 0 or more experiences", e.actionGap);
  c.require(e.futureHorizon >= 1, "experience.future_horizon", "must be at least 1 frame", e.futureHorizon);
  c.require(e.valueDecay >= 0, "experience.value_decay", "must be >= 0 per frame", e.valueDecay);
  c.require(e.mergeThreshold >= 0, "experience.merge_threshold", "must be >= 0 bits", e.mergeThreshold);
  c.require(e.maxNeighbours >= 0, "experience.max_neighbours", "must be >= 0", e.maxNeighbours);
  c.require(e.neighbourRadius > 0, "experience.neighbour_radius", "must be > 0 bits", e.neighbourRadius);
  c.require(stm.memLength_s > 0, "stm.mem_length_s", "must be > 0 s", stm.memLength_s);
  c.require(stm.resolution_hz > 0, "stm.resolution_hz", "must be > 0 Hz", stm.resolution_hz);
  c.require(stm.minTime_s >= 0, "stm.min_time_s", "must be >= 0 s", stm.minTime_s);
  c.require(stm.maxTime_s >= stm.minTime_s, "stm.max_time_s", "must be >= stm.min_time_s", stm.maxTime_s);
  c.require(motivation.attentionSmoothing > 0 && motivation.attentionSmoothing <= 1, "motivation.attention_smoothing",
            "must be in (0, 1]", motivation.attentionSmoothing);
  c.require(!motivation.clip || motivation.clipMax >= motivation.clipMin, "motivation.clip_max",
            "must be >= motivation.clip_min", motivation.clipMax);
  c.require(selector.radius > 0, "selector.radius", "must be > 0 bits", selector.radius);
  c.require(selector.initialTemperature >= 0, "selector.initial_temperature", "must be >= 0", selector.initialTemperature);
  c.require(selector.temperatureStep >= 0, "selector.temperature_step", "must be >= 0", selector.temperatureStep);
  c.require(selector.maxConsecutiveRest >= 0, "selector.max_consecutive_rest", "must be >= 0", selector.maxConsecutiveRest);
  c.require(frameRate_hz > 0, "frame_rate_hz", "must be > 0 Hz", frameRate_hz);
  return problems;
}

}  // namespace eiha::core
