#include "core/motivation.h"

#include <algorithm>

namespace eiha::core {

MotivationParameters MotivationParameters::original() {
  MotivationParameters p;
  p.attentionWeight = 0.5;
  p.hideWeight = 0.33;
  p.drumWeight = 0.33;
  p.faceWeight = 0.25;
  p.faceResponse = FaceResponse::Habituating;
  p.attentionSmoothing = 0.5;
  p.clip = true;
  p.clipMin = 0.0;
  p.clipMax = 1.0;
  return p;
}

double FaceHabituation::update(bool face) {
  if (!face) {
    ++missing_;
    return 0.0;
  }
  if (missing_ > resetFrames) {  // a face seen again after a real loss is new again
    seen_ = 0;
    level_ = 0.0;
  }
  missing_ = 0;
  ++seen_;
  if (seen_ <= holdFrames)
    level_ = std::min(1.0, level_ + attack);  // attack, then hold at 1
  else
    level_ = std::max(0.0, level_ - decay);  // habituation
  return level_;
}

double Motivation::reward(double attention, double hide, double drum, double face) {
  if (parameters_.faceResponse == FaceResponse::Habituating) face = face_.update(face >= 0.5);
  const double a = parameters_.attentionSmoothing;
  smoothedAttention_ = a * attention + (1.0 - a) * smoothedAttention_;
  double r = parameters_.attentionWeight * smoothedAttention_ + parameters_.hideWeight * hide +
             parameters_.drumWeight * drum + parameters_.faceWeight * face;
  if (parameters_.clip) r = std::clamp(r, parameters_.clipMin, parameters_.clipMax);
  return r;
}

}  // namespace eiha::core
