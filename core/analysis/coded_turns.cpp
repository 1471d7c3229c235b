#include "core/analysis/coded_turns.h"

#include <algorithm>

namespace eiha::core {

std::optional<CodedTurn> codedTurnFromLabel(std::string_view label, int64_t start_ms, int64_t end_ms) {
  namespace L = coding_labels;
  CodedTurn turn;
  turn.start_ms = start_ms;
  turn.end_ms = end_ms;
  if (label == L::kRobotPeekaboo) {
    turn.game = Behaviour::Peekaboo;
  } else if (label == L::kHumanPeekaboo) {
    turn.side = TurnSide::Human;
    turn.game = Behaviour::Peekaboo;
  } else if (label == L::kRobotDrumming) {
    turn.game = Behaviour::Drumming;
  } else if (label == L::kHumanDrumming) {
    turn.side = TurnSide::Human;
    turn.game = Behaviour::Drumming;
  } else if (label != L::kOtherRobotAction) {
    return std::nullopt;
  }
  return turn;
}

CodedTurnAnalysis analyseCodedTurns(std::vector<CodedTurn> turns, const TurnCriterion& criterion) {
  CodedTurnAnalysis result;
  auto byTime = [](const CodedTurn& a, const CodedTurn& b) {
    return a.start_ms != b.start_ms ? a.start_ms < b.start_ms : a.end_ms < b.end_ms;
  };
  std::stable_sort(turns.begin(), turns.end(), byTime);
  for (const CodedTurn& turn : turns) {
    if (turn.side == TurnSide::Robot) {
      result.robotEvents.push_back(turn);
    } else if (turn.game) {
      result.humanTurns.push_back(turn);
    }
  }

  std::array<std::vector<size_t>, kBehaviourCount> runs;
  size_t nextHuman = 0;  // humans before this index started before the current robot event
  for (size_t i = 0; i < result.robotEvents.size(); ++i) {
    const CodedTurn& robot = result.robotEvents[i];
    const int64_t windowEnd = i + 1 < result.robotEvents.size() ? result.robotEvents[i + 1].start_ms
                                                                 : INT64_MAX;
    while (nextHuman < result.humanTurns.size() && result.humanTurns[nextHuman].start_ms <= robot.start_ms)
      ++nextHuman;
    std::optional<size_t> answer;
    if (robot.game) {
      for (size_t h = nextHuman; h < result.humanTurns.size() && result.humanTurns[h].start_ms < windowEnd; ++h) {
        if (result.humanTurns[h].game == robot.game) {
          answer = h;
          break;
        }
      }
    }
    result.answers.push_back(answer);

    if (!robot.game) {
      for (auto& run : runs) run.clear();
      continue;
    }
    const int g = static_cast<int>(*robot.game);
    CodedBehaviourOutcome& outcome = result.outcomes[g];
    ++outcome.robotTurns;
    if (!outcome.firstRobotTurn_ms) outcome.firstRobotTurn_ms = robot.start_ms;
    runs[1 - g].clear();
    if (!answer) {
      runs[g].clear();
      continue;
    }
    ++outcome.answeredTurns;
    runs[g].push_back(i);
    outcome.longestRun = std::max(outcome.longestRun, static_cast<int>(runs[g].size()));
    if (!outcome.learned && static_cast<int>(runs[g].size()) >= criterion.consecutiveTurns) {
      outcome.learned = true;
      outcome.learned_ms = robot.end_ms;
      outcome.learningTime_s = (robot.end_ms - *outcome.firstRobotTurn_ms) / 1000.0;
      outcome.learningRun = runs[g];
    }
  }
  for (int g = 0; g < kBehaviourCount; ++g) result.outcomes[g].currentRun = static_cast<int>(runs[g].size());
  return result;
}

}  // namespace eiha::core
