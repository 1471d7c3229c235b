#include "core/engine_parameters.h"

#include <sstream>

namespace eiha::core {

std::vector<std::string> EngineParameters::presetNames() { return {"stm", "truncated", "none"}; }

std::optional<EngineParameters> EngineParameters::preset(std::string_view name) {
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
