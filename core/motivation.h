#pragma once

namespace eiha::core {

/// Weights of the reward (paper: the plain sum of the engagement scores).
struct MotivationParameters {
  double attentionWeight = 1.0;  ///< visual attention (0/1 from the gaze tracker)
  double hideWeight = 1.0;       ///< peek-a-boo engagement score
  double drumWeight = 1.0;       ///< drumming engagement score
  double faceWeight = 0.0;       ///< face seen by the robot (original code: 0.25; paper: 0)
  /// Exponential smoothing of attention, r <- a*gaze + (1-a)*r. 1 = none (paper);
  /// the original code used 0.5.
  double attentionSmoothing = 1.0;
  bool clip = false;  ///< clip the reward to [clipMin, clipMax] (original code: [0, 1])
  double clipMin = 0.0;
  double clipMax = 1.0;

  /// The original implementation's weighting (gaze 0.5 smoothed, drum 0.33,
  /// hide 0.33, face 0.25, clipped to [0, 1]).
  static MotivationParameters original();

  bool operator==(const MotivationParameters&) const = default;
};

/// Motivation dynamics: turns attention and the engagement scores into the
/// reward of one time step. Not thread safe (keeps the smoothing state).
class Motivation {
 public:
  explicit Motivation(MotivationParameters parameters = {}) : parameters_(parameters) {}

  /// attention 0..1, hide 0..1, drum -0.5..1, face 0/1.
  double reward(double attention, double hide, double drum, double face = 0.0);
  void reset() { smoothedAttention_ = 0.0; }
  const MotivationParameters& parameters() const { return parameters_; }

 private:
  MotivationParameters parameters_;
  double smoothedAttention_ = 0.0;
};

}  // namespace eiha::core
