#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace eiha::core {

/// Parameters of the short-term memory module (paper, Figure "Definitions of
/// the memory-based engagement scores"). Defaults: the STM condition.
struct StmParameters {
  bool enabled = true;           ///< false = "no STM" condition: both scores are 0
  double memLength_s = 4.0;      ///< mem_length, seconds (truncated condition: 1.0)
  double minTime_s = 0.5;        ///< shortest face loss taken as the human hiding, seconds
  double maxTime_s = 2.5;        ///< longest face loss taken as the human hiding, seconds
  double resolution_hz = 10.0;   ///< readings per second
  // Variants of the last original implementation (all off in the paper):
  bool doubleBothDrumPenalty = false;  ///< subtract 2 * sum(both_drum) instead of 1 *
  bool robotOnlyDrumCredit = false;    ///< 0.25 * sum(robot_drum) / L when the human has not drummed
  bool hideGatedByDrumming = false;    ///< hide score 0 while the robot is drumming (drum-hit)

  /// Number of samples kept: round(resolution * mem_length).
  int windowSamples() const;

  bool operator==(const StmParameters&) const = default;
};

/// What the memory sees at one time step.
struct StmInput {
  bool faceDetected = true;  ///< a face is found in the robot's eye camera (false = human_hide)
  bool robotHide = false;    ///< the robot's executing action is hide-face
  bool robotDrum = false;    ///< the robot's executing action is drum-hit
  bool beatDetected = false; ///< the e-drum produced a beat in the last time step (human_drum)
};

/// The two engagement scores at one time step.
struct EngagementScores {
  double hide = 0.0;  ///< peek-a-boo engagement, 0..1
  double drum = 0.0;  ///< drumming engagement, -0.5..1
};

/// Sliding memory of the last L = resolution * mem_length samples of
/// human_hide, robot_hide, human_only_hide, robot_drum, human_drum and
/// both_drum with running sums, and the peek-a-boo and drumming engagement
/// scores computed exactly as the paper's pseudocode:
///
///   hide = 0; if 10*min_time < sum(human_only_hide) < 10*max_time:
///             hide = (sum(human_only_hide) + sum(robot_hide)) / L
///   drum = 0; if robot_hide: (if human_drum: drum = -0.5)
///             else if sum(human_drum) > 0:
///             drum = (0.5*(sum(robot_drum) + sum(human_drum)) - sum(both_drum)) / L
///
/// The sums include the current sample. Not thread safe.
class ShortTermMemory {
 public:
  explicit ShortTermMemory(StmParameters parameters = {});

  /// Adds one sample and returns the scores for this time step.
  EngagementScores update(const StmInput& input);
  void reset();

  const StmParameters& parameters() const { return parameters_; }
  /// Running sums over the window (for views and tests).
  struct Sums {
    int humanHide = 0, robotHide = 0, humanOnlyHide = 0, robotDrum = 0, humanDrum = 0, bothDrum = 0;
  };
  const Sums& sums() const { return sums_; }
  int samplesHeld() const { return static_cast<int>(count_); }

 private:
  struct Sample {
    bool humanHide, robotHide, humanOnlyHide, robotDrum, humanDrum, bothDrum;
  };
  void add(const Sample& s, int sign);

  StmParameters parameters_;
  int window_ = 0;
  std::vector<Sample> ring_;
  size_t next_ = 0;
  size_t count_ = 0;
  Sums sums_;
};

}  // namespace eiha::core
