#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/action_repertoire.h"
#include "core/analysis/interaction_log.h"

namespace eiha::core {

/// Parameters of the paper's learning criterion ("three consecutive
/// robot-human turns of that behaviour").
struct TurnCriterion {
  int consecutiveTurns = 3;  ///< robot-human turns in a row needed to count a behaviour as learned
  /// A home that does not close a turn is a rest (like a no-op: it neither
  /// breaks a run nor starts a turn). The paper's coders watched video, where a
  /// robot already at rest that "goes home" shows no movement.
  bool strayHomeIsRest = true;
};

/// A robot turn of one game, segmented from the action log:
/// peek-a-boo = hide-face, then home; drumming = start-drum, drum-hit x n (n >= 1),
/// then right-arm-down or home; no-ops may be interspersed anywhere.
struct RobotTurn {
  Behaviour game = Behaviour::Peekaboo;
  int64_t start_ms = 0;    ///< start of its first action (hide-face / start-drum)
  int64_t end_ms = 0;      ///< end of its closing action (home / right-arm-down)
  size_t firstAction = 0;  ///< index into InteractionLog::actions
  size_t lastAction = 0;
  int64_t closing_ms = 0;  ///< start of its closing action (home / right-arm-down): the turn is handed over
  /// Index into InteractionLog::humanTurns of the human turn answering it: a
  /// turn of the same game starting at or after closing_ms (the human may
  /// start while the robot returns to rest) and before the robot's next action
  /// after the turn that is not a no-op (or a rest home). nullopt = unanswered.
  std::optional<size_t> answer;
};

/// The criterion's result for one behaviour.
struct BehaviourOutcome {
  bool learned = false;
  std::optional<int64_t> firstCharacteristic_ms;  ///< first start of hide-face / drum-hit
  std::optional<int64_t> learned_ms;              ///< end of the robot's third consecutive answered turn
  /// learned_ms - firstCharacteristic_ms in seconds (the paper's learning time); nullopt if not learned.
  std::optional<double> learningTime_s;
  /// Time at which the criterion became known (start of the third answering human turn), ms.
  std::optional<int64_t> decided_ms;
  int robotTurns = 0;     ///< complete robot turns of this game
  int answeredTurns = 0;  ///< of which the human answered
  int longestRun = 0;     ///< longest run of consecutive answered turns
};

/// Segmented turns and the criterion for both games.
struct TurnAnalysis {
  std::vector<RobotTurn> robotTurns;                       ///< complete robot turns in time order
  std::array<BehaviourOutcome, kBehaviourCount> outcomes;  ///< indexed by Behaviour

  const BehaviourOutcome& outcome(Behaviour b) const { return outcomes[static_cast<int>(b)]; }
  bool allLearned() const { return outcomes[0].learned && outcomes[1].learned; }
};

/// Segments robot and human turns and applies the paper's criterion:
/// a run counts consecutive robot turns of a game that the human answered;
/// an unanswered turn, an unfinished turn, a turn of the other game or an
/// unrelated action (anything but no-op and, with strayHomeIsRest, a rest
/// home) resets the run. At `consecutiveTurns` the behaviour is learned;
/// the learning time runs from the first characteristic action of the game
/// (anywhere in the log) to the end of the robot's last turn of the run.
/// Pure function of its input.
TurnAnalysis analyseTurns(const InteractionLog& log, const TurnCriterion& criterion = {});

/// The trial outcome as JSON object text, exactly
/// {"peekaboo": {"learned": true, "learning_time_s": 12.3}, "drumming": {"learned": false, "learning_time_s": null}}.
std::string outcomeJson(const TurnAnalysis& analysis);

}  // namespace eiha::core
