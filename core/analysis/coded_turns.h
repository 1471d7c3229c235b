#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/action_repertoire.h"
#include "core/analysis/turn_analysis.h"

namespace eiha::core {

/// Who takes a coded turn.
enum class TurnSide : int { Robot = 0, Human = 1 };

/// The labels of the default coding scheme (ethogram) of the turn-taking
/// experiment, as stored in the database and written to ELAN / BORIS files.
namespace coding_labels {
inline constexpr std::string_view kRobotPeekaboo = "robot peek-a-boo turn";
inline constexpr std::string_view kHumanPeekaboo = "human peek-a-boo turn";
inline constexpr std::string_view kRobotDrumming = "robot drumming turn";
inline constexpr std::string_view kHumanDrumming = "human drumming turn";
inline constexpr std::string_view kOtherRobotAction = "other robot action";
inline constexpr std::string_view kNote = "note";
}  // namespace coding_labels

/// One coded event as the learning criterion sees it: a turn of a game, or
/// (game empty) an other robot action, which breaks every run like an
/// unrelated logged action does. Times in ms since trial start.
struct CodedTurn {
  TurnSide side = TurnSide::Robot;
  std::optional<Behaviour> game;  ///< nullopt = "other robot action"
  int64_t start_ms = 0;
  int64_t end_ms = 0;

  bool operator==(const CodedTurn&) const = default;
};

/// The CodedTurn a label of the default scheme stands for; nullopt for labels
/// the criterion ignores ("note", anything else).
std::optional<CodedTurn> codedTurnFromLabel(std::string_view label, int64_t start_ms, int64_t end_ms);

/// The criterion's state for one behaviour on coded turns.
struct CodedBehaviourOutcome {
  bool learned = false;
  std::optional<int64_t> firstRobotTurn_ms;  ///< start of the first robot turn of this game
  std::optional<int64_t> learned_ms;         ///< end of the robot turn that completed the run
  std::optional<double> learningTime_s;      ///< learned_ms - firstRobotTurn_ms, seconds
  int robotTurns = 0;                        ///< robot turns of this game
  int answeredTurns = 0;                     ///< of which a human turn of the same game answered
  int currentRun = 0;                        ///< consecutive answered turns at the end of the coding
  int longestRun = 0;
  /// Robot turns (indices into the sorted robot turns) in the run that made it
  /// learned, in order; empty if not learned.
  std::vector<size_t> learningRun;
};

/// The paper's rule ("three consecutive robot-human turns of that behaviour")
/// applied to hand-coded turns.
struct CodedTurnAnalysis {
  std::vector<CodedTurn> robotEvents;  ///< robot turns and other robot actions, by start time
  std::vector<CodedTurn> humanTurns;   ///< human turns, by start time
  /// For each robot event: the index into humanTurns of its answer, or nullopt.
  std::vector<std::optional<size_t>> answers;
  std::array<CodedBehaviourOutcome, kBehaviourCount> outcomes;  ///< indexed by Behaviour

  const CodedBehaviourOutcome& outcome(Behaviour b) const { return outcomes[static_cast<int>(b)]; }
};

/// Applies the criterion to coded turns in any order. A robot turn of game G
/// is answered by the first human turn of G that starts after the robot turn
/// starts and before the next robot event starts (the human may begin while
/// the robot is still returning to rest). An answered turn extends G's run
/// and resets the other game's; an unanswered turn resets G's run; an other
/// robot action resets both. At criterion.consecutiveTurns the behaviour is
/// learned; the learning time runs from the start of G's first robot turn to
/// the end of the robot turn that completed the run. Pure function.
CodedTurnAnalysis analyseCodedTurns(std::vector<CodedTurn> turns, const TurnCriterion& criterion = {});

}  // namespace eiha::core
