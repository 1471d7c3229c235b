#include "core/agent.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace eiha::core {

namespace {
std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += (s.empty() ? "" : "; ") + l;
  return s;
}
double flag(double v) { return std::isnan(v) ? 0.0 : (v >= 0.5 ? 1.0 : 0.0); }
}  // namespace

Agent::Agent(EngineParameters parameters, uint64_t seed)
    : parameters_(parameters),
      seed_(seed),
      layout_(SensorLayout::paperDefault(parameters.layout.actionAndRewardVariables, parameters.layout.bins)),
      quantizer_(layout_),
      stm_(parameters.stm),
      motivation_(parameters.motivation),
      selector_(parameters.selector, deriveSeed(seed, 1)) {
  if (auto problems = parameters_.validate(); !problems.empty())
    throw std::invalid_argument("invalid engine parameters: " + joined(problems));
  space_ = std::make_unique<ExperienceSpace>(parameters_.experience, layout_.size());
  slots_.face = layout_.require("face_detected");
  slots_.beat = layout_.require("beat_detected");
  slots_.attention = layout_.require("attention");
  slots_.drum = layout_.require("drum_score");
  slots_.hide = layout_.require("hide_score");
  slots_.action = layout_.indexOf("action");
  slots_.reward = layout_.indexOf("reward");
}

std::optional<ActionId> Agent::step(const SensorimotorFrame& frame, bool robotIdle) {
  if (frame.values.size() != layout_.size())
    throw std::invalid_argument("frame has " + std::to_string(frame.values.size()) + " values, layout has " +
                                std::to_string(layout_.size()));
  AgentSnapshot& s = snapshot_;
  s = AgentSnapshot{};
  s.step = nextStep_++;
  s.t_ms = frame.t_ms;
  s.raw = frame.values;
  s.executing = executing_;

  // Short-term memory. A missing face reading is not taken as hiding.
  const double face = frame.values[slots_.face];
  StmInput in;
  in.faceDetected = std::isnan(face) || face >= 0.5;
  in.robotHide = executing_ == ActionId::HideFace;
  in.robotDrum = executing_ == ActionId::DrumHit;
  in.beatDetected = flag(frame.values[slots_.beat]) > 0.0;
  const EngagementScores scores = stm_.update(in);
  s.hideScore = scores.hide;
  s.drumScore = scores.drum;
  s.attention = flag(frame.values[slots_.attention]);

  // Motivation.
  s.reward = motivation_.reward(s.attention, scores.hide, scores.drum, flag(face));

  s.raw[slots_.drum] = scores.drum;
  s.raw[slots_.hide] = scores.hide;
  if (slots_.action) s.raw[*slots_.action] = static_cast<double>(ActionRepertoire::index(executing_));
  if (slots_.reward) s.raw[*slots_.reward] = s.reward;
  quantizer_.quantize(s.raw, s.quantised);

  // Experience space.
  ExperienceSpace::StepResult result = space_->addFrame(s.step, s.quantised, s.reward, executing_);
  s.created = result.created;
  s.changes = std::move(result.changes);
  s.current = space_->current();
  s.neighbours = space_->neighbours();
  s.experienceCount = space_->size();

  // Action selection when the robot is idle.
  if (robotIdle) {
    Selection selection = selector_.select(s.neighbours);
    s.selection = selection;
    s.chosen = selection.action;
    executing_ = selection.action;
  }
  s.temperature = selector_.temperature();
  return s.chosen;
}

}  // namespace eiha::core
