#pragma once

namespace eiha::core {

/// What the face term of the reward responds to.
enum class FaceResponse {
  Presence,     ///< 1 while a face is detected (the term is off in the paper: weight 0)
  Habituating,  ///< the original's habituating response to a face (FaceHabituation)
};

/// The original implementation's habituating response to a seen face, one
/// update per frame: while a face is seen the response rises by `attack` per
/// frame (10 frames to 1), holds 1 until `holdFrames` frames have been seen,
/// then falls by `decay` per frame to 0 even while the face stays. Without a
/// face it is 0; the count restarts only after more than `resetFrames` frames
/// without a face (a shorter loss continues where it was).
class FaceHabituation {
 public:
  double attack = 0.1;
  int holdFrames = 20;
  double decay = 1.0 / 30.0;
  int resetFrames = 10;

  /// The response for this frame.
  double update(bool face);
  void reset() { *this = FaceHabituation{}; }

 private:
  double level_ = 0.0;
  int seen_ = 0;
  int missing_ = 0;
};

/// Weights of the reward (paper: the plain sum of the engagement scores).
struct MotivationParameters {
  double attentionWeight = 1.0;  ///< visual attention (0/1 from the gaze tracker)
  double hideWeight = 1.0;       ///< peek-a-boo engagement score
  double drumWeight = 1.0;       ///< drumming engagement score
  double faceWeight = 0.0;       ///< face seen by the robot (original code: 0.25; paper: 0)
  FaceResponse faceResponse = FaceResponse::Presence;  ///< original code: Habituating
  /// Exponential smoothing of attention, r <- a*gaze + (1-a)*r. 1 = none (paper);
  /// the original code used 0.5.
  double attentionSmoothing = 1.0;
  bool clip = false;  ///< clip the reward to [clipMin, clipMax] (original code: [0, 1])
  double clipMin = 0.0;
  double clipMax = 1.0;

  /// The original implementation's weighting (gaze 0.5 smoothed, drum 0.33,
  /// hide 0.33, habituating face response 0.25, clipped to [0, 1]).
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
  void reset() {
    smoothedAttention_ = 0.0;
    face_.reset();
  }
  const MotivationParameters& parameters() const { return parameters_; }

 private:
  MotivationParameters parameters_;
  double smoothedAttention_ = 0.0;
  FaceHabituation face_;
};

}  // namespace eiha::core
