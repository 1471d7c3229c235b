#include "core/motivation.h"

#include <algorithm>

namespace eiha::core {

MotivationParameters MotivationParameters::original() {
  MotivationParameters p;
  p.attentionWeight = 0.5;
  p.hideWeight = 0.33;
  p.drumWeight = 0.33;
  p.faceWeight = 0.25;
  p.attentionSmoothing = 0.5;
  p.clip = true;
  p.clipMin = 0.0;
  p.clipMax = 1.0;
  return p;
}

double Motivation::reward(double attention, double hide, double drum, double face) {
  const double a = parameters_.attentionSmoothing;
  smoothedAttention_ = a * attention + (1.0 - a) * smoothedAttention_;
  double r = parameters_.attentionWeight * smoothedAttention_ + parameters_.hideWeight * hide +
             parameters_.drumWeight * drum + parameters_.faceWeight * face;
  if (parameters_.clip) r = std::clamp(r, parameters_.clipMin, parameters_.clipMax);
  return r;
}

}  // namespace eiha::core
