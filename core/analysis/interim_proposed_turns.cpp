#include "core/analysis/interim_proposed_turns.h"

#include <algorithm>
#include <string>

#include "core/analysis/coded_turns.h"

namespace eiha::core {

std::vector<LabelledInterval> interimProposedTurns(const InteractionLog& log, const TurnCriterion& criterion) {
  namespace L = coding_labels;
  const TurnAnalysis analysis = analyseTurns(log, criterion);
  const auto& actions = log.actions;
  std::vector<LabelledInterval> events;
  std::vector<bool> inTurn(actions.size(), false);
  for (const RobotTurn& turn : analysis.robotTurns) {
    events.push_back({std::string(turn.game == Behaviour::Peekaboo ? L::kRobotPeekaboo : L::kRobotDrumming),
                      turn.start_ms, turn.end_ms});
    std::fill(inTurn.begin() + static_cast<std::ptrdiff_t>(turn.firstAction),
              inTurn.begin() + static_cast<std::ptrdiff_t>(turn.lastAction) + 1, true);
  }
  // The unfinished turn at the end: hide-face, or start-drum with hits, then only no-ops.
  size_t end = actions.size();
  {
    size_t i = actions.size();
    while (i > 0 && actions[i - 1].action == ActionId::NoOp) --i;
    if (i > 0 && actions[i - 1].action == ActionId::HideFace && !inTurn[i - 1]) {
      end = i - 1;
    } else {
      while (i > 0 && (actions[i - 1].action == ActionId::DrumHit || actions[i - 1].action == ActionId::NoOp)) --i;
      if (i > 0 && actions[i - 1].action == ActionId::StartDrum && !inTurn[i - 1]) end = i - 1;
    }
  }
  for (size_t i = 0; i < end; ++i) {
    const ActionId a = actions[i].action;
    if (inTurn[i] || a == ActionId::NoOp || (a == ActionId::Home && criterion.strayHomeIsRest)) continue;
    events.push_back({std::string(L::kOtherRobotAction), actions[i].start_ms, actions[i].end_ms});
  }
  for (const HumanTurnRecord& h : log.humanTurns)
    events.push_back({std::string(h.game == Behaviour::Peekaboo ? L::kHumanPeekaboo : L::kHumanDrumming), h.start_ms,
                      h.end_ms});
  std::stable_sort(events.begin(), events.end(), [](const LabelledInterval& a, const LabelledInterval& b) {
    return a.start_ms != b.start_ms ? a.start_ms < b.start_ms : a.end_ms < b.end_ms;
  });
  return events;
}

}  // namespace eiha::core
