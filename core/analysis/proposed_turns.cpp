#include "core/analysis/proposed_turns.h"

#include <algorithm>
#include <optional>
#include <tuple>

#include "core/analysis/coded_turns.h"

namespace eiha::core {
namespace {

std::string robotLabel(Behaviour game) {
  return std::string(game == Behaviour::Peekaboo ? coding_labels::kRobotPeekaboo : coding_labels::kRobotDrumming);
}

std::string humanLabel(Behaviour game) {
  return std::string(game == Behaviour::Peekaboo ? coding_labels::kHumanPeekaboo : coding_labels::kHumanDrumming);
}

/// Index of the first action of a turn still open at the end of the log (the
/// trailing non-no-op actions are a hide-face alone, or a start-drum followed
/// by drum-hits only), or nullopt. analyseTurns neither counts nor breaks on it.
std::optional<size_t> openTurnAtEnd(const std::vector<RobotActionRecord>& actions) {
  size_t i = actions.size();
  auto previousSignificant = [&]() -> std::optional<size_t> {
    while (i > 0) {
      --i;
      if (actions[i].action != ActionId::NoOp) return i;
    }
    return std::nullopt;
  };
  std::optional<size_t> last = previousSignificant();
  if (!last) return std::nullopt;
  if (actions[*last].action == ActionId::HideFace || actions[*last].action == ActionId::StartDrum) return last;
  while (last && actions[*last].action == ActionId::DrumHit) last = previousSignificant();
  if (last && actions[*last].action == ActionId::StartDrum) return last;
  return std::nullopt;
}

}  // namespace

std::vector<ProposedTurn> proposeTurns(const InteractionLog& log, const TurnCriterion& criterion) {
  const TurnAnalysis analysis = analyseTurns(log, criterion);
  const auto& actions = log.actions;
  std::vector<ProposedTurn> proposals;

  // What each action is: part of a complete turn, of the open turn at the end, or neither.
  std::vector<bool> inTurn(actions.size(), false);
  for (const RobotTurn& turn : analysis.robotTurns) {
    proposals.push_back({robotLabel(turn.game), turn.start_ms, turn.end_ms});
    for (size_t i = turn.firstAction; i <= turn.lastAction && i < actions.size(); ++i) inTurn[i] = true;
  }
  if (auto open = openTurnAtEnd(actions))
    for (size_t i = *open; i < actions.size(); ++i) inTurn[i] = true;

  // Other robot actions: runs of breaking actions with only no-ops between them.
  std::optional<ProposedTurn> run;
  auto closeRun = [&] {
    if (run) proposals.push_back(*run);
    run.reset();
  };
  for (size_t i = 0; i < actions.size(); ++i) {
    const RobotActionRecord& a = actions[i];
    if (a.action == ActionId::NoOp) continue;
    const bool restHome = a.action == ActionId::Home && criterion.strayHomeIsRest;
    if (inTurn[i] || restHome) {
      closeRun();
      continue;
    }
    if (!run)
      run = ProposedTurn{std::string(coding_labels::kOtherRobotAction), a.start_ms, a.end_ms};
    else
      run->end_ms = std::max(run->end_ms, a.end_ms);
  }
  closeRun();

  for (const HumanTurnRecord& h : log.humanTurns) proposals.push_back({humanLabel(h.game), h.start_ms, h.end_ms});
  std::sort(proposals.begin(), proposals.end(), [](const ProposedTurn& a, const ProposedTurn& b) {
    return std::tie(a.start_ms, a.end_ms, a.label) < std::tie(b.start_ms, b.end_ms, b.label);
  });
  return proposals;
}

std::vector<HumanTurnRecord> sensedHumanTurns(const std::vector<TrialEvent>& events, const SensedTurnRules& rules) {
  std::vector<HumanTurnRecord> turns;
  std::optional<int64_t> lostAt;
  std::optional<HumanTurnRecord> drumming;
  int64_t last_ms = 0;
  for (const TrialEvent& e : events) {
    last_ms = std::max(last_ms, e.t_ms);
    if (e.kind == "face_lost" && !lostAt) {
      lostAt = e.t_ms;
    } else if (e.kind == "face_found" && lostAt) {
      if (e.t_ms - *lostAt >= rules.minHidden_ms) turns.push_back({Behaviour::Peekaboo, *lostAt, e.t_ms});
      lostAt.reset();
    } else if (e.kind == "beat") {
      if (drumming && e.t_ms - (drumming->end_ms - rules.beatTail_ms) > rules.maxBeatGap_ms) {
        turns.push_back(*drumming);
        drumming.reset();
      }
      if (!drumming) drumming = HumanTurnRecord{Behaviour::Drumming, e.t_ms, e.t_ms};
      drumming->end_ms = e.t_ms + rules.beatTail_ms;
    }
  }
  if (lostAt && last_ms - *lostAt >= rules.minHidden_ms) turns.push_back({Behaviour::Peekaboo, *lostAt, last_ms});
  if (drumming) turns.push_back(*drumming);
  std::stable_sort(turns.begin(), turns.end(),
                   [](const HumanTurnRecord& a, const HumanTurnRecord& b) { return a.start_ms < b.start_ms; });
  return turns;
}

std::vector<ProposedTurn> proposeTurnsFromEvents(const std::vector<TrialEvent>& events, const TurnCriterion& criterion,
                                                 const SensedTurnRules& rules) {
  InteractionLog log = InteractionLog::fromEvents(events);
  const bool partnerLogged = std::any_of(events.begin(), events.end(), [](const TrialEvent& e) {
    return e.kind.rfind("partner_hide_", 0) == 0 || e.kind.rfind("partner_drum_", 0) == 0;
  });
  if (!partnerLogged) log.humanTurns = sensedHumanTurns(events, rules);
  return proposeTurns(log, criterion);
}

}  // namespace eiha::core
