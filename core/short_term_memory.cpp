#include "core/short_term_memory.h"

#include <cmath>
#include <stdexcept>

namespace eiha::core {

int StmParameters::windowSamples() const { return static_cast<int>(std::lround(resolution_hz * memLength_s)); }

ShortTermMemory::ShortTermMemory(StmParameters parameters) : parameters_(parameters) {
  if (parameters_.enabled) {
    window_ = parameters_.windowSamples();
    if (window_ < 1) throw std::invalid_argument("short-term memory: resolution * mem_length must be at least 1 sample");
    if (parameters_.minTime_s < 0 || parameters_.maxTime_s < parameters_.minTime_s)
      throw std::invalid_argument("short-term memory: need 0 <= min_time <= max_time");
  }
  ring_.resize(static_cast<size_t>(window_ > 0 ? window_ : 1));
}

void ShortTermMemory::reset() {
  next_ = 0;
  count_ = 0;
  sums_ = {};
}

void ShortTermMemory::add(const Sample& s, int sign) {
  sums_.humanHide += sign * s.humanHide;
  sums_.robotHide += sign * s.robotHide;
  sums_.humanOnlyHide += sign * s.humanOnlyHide;
  sums_.robotDrum += sign * s.robotDrum;
  sums_.humanDrum += sign * s.humanDrum;
  sums_.bothDrum += sign * s.bothDrum;
}

EngagementScores ShortTermMemory::update(const StmInput& input) {
  if (!parameters_.enabled) return {};

  Sample s{};
  s.humanHide = !input.faceDetected;
  s.robotHide = input.robotHide;
  s.humanOnlyHide = s.humanHide && !s.robotHide;
  s.robotDrum = input.robotDrum;
  s.humanDrum = input.beatDetected;
  s.bothDrum = s.humanDrum && s.robotDrum;

  if (count_ == static_cast<size_t>(window_)) add(ring_[next_], -1);  // the oldest sample leaves
  else ++count_;
  ring_[next_] = s;
  add(s, +1);
  next_ = (next_ + 1) % static_cast<size_t>(window_);

  const double res = parameters_.resolution_hz;
  const double L = res * parameters_.memLength_s;  // resolution * mem_length
  EngagementScores scores;

  // Peek-a-boo engagement.
  if (sums_.humanOnlyHide < res * parameters_.maxTime_s && sums_.humanOnlyHide > res * parameters_.minTime_s)
    scores.hide = (sums_.humanOnlyHide + sums_.robotHide) / L;
  if (parameters_.hideGatedByDrumming && s.robotDrum) scores.hide = 0.0;

  // Drumming engagement.
  if (s.robotHide) {
    if (s.humanDrum) scores.drum = -0.5;
  } else if (sums_.humanDrum > 0) {
    const double penalty = (parameters_.doubleBothDrumPenalty ? 2.0 : 1.0) * sums_.bothDrum;
    scores.drum = (0.5 * (sums_.robotDrum + sums_.humanDrum) - penalty) / L;
  } else if (parameters_.robotOnlyDrumCredit) {
    scores.drum = 0.25 * sums_.robotDrum / L;
  }
  return scores;
}

}  // namespace eiha::core
