#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/analysis/interaction_log.h"
#include "core/analysis/turn_analysis.h"
#include "core/trial_event.h"

namespace eiha::core {

/// A turn proposed from the logs for a coder to accept or fix: a label of the
/// default coding scheme (core::coding_labels) over an interval, ms since trial start.
struct ProposedTurn {
  std::string label;
  int64_t start_ms = 0;
  int64_t end_ms = 0;

  bool operator==(const ProposedTurn&) const = default;
};

/// Labels a trial's log with the default scheme, by the rules of analyseTurns:
///  - every complete robot turn (analyseTurns' RobotTurn, from its first action's
///    start to its closing action's end) becomes "robot peek-a-boo turn" / "robot drumming turn";
///  - every human turn of log.humanTurns becomes "human peek-a-boo turn" / "human drumming turn";
///  - every maximal run of robot actions outside complete turns that analyseTurns
///    counts as breaking a run (unrelated actions and the pieces of unfinished
///    turns; no-ops inside a run are skipped over, no-ops and rest homes are never
///    proposed) becomes one "other robot action" from its first action's start to
///    its last action's end. A turn still open at the end of the log, which
///    analyseTurns neither counts nor treats as a break, is not proposed.
/// Result sorted by start, then end, then label. Pure function.
std::vector<ProposedTurn> proposeTurns(const InteractionLog& log, const TurnCriterion& criterion = {});

/// How human turns are read from what the robot sensed when the log has no
/// partner_* events (a trial with a real partner).
struct SensedTurnRules {
  /// A face_lost .. face_found interval at least this long is a peek-a-boo turn (ms).
  int64_t minHidden_ms = 300;
  /// Beats closer than this belong to one drumming turn (ms).
  int64_t maxBeatGap_ms = 1500;
  /// A drumming turn lasts from its first beat to its last beat plus this (ms).
  int64_t beatTail_ms = 100;
};

/// Human turns from sensing: peek-a-boo from face_lost .. face_found (a face
/// still lost at the end closes at the last event), drumming from runs of beat
/// events. In time order. Pure function.
std::vector<HumanTurnRecord> sensedHumanTurns(const std::vector<TrialEvent>& events, const SensedTurnRules& rules = {});

/// proposeTurns on InteractionLog::fromEvents(events); when the events hold no
/// partner turns (partner_hide_* / partner_drum_*), the human turns come from
/// sensedHumanTurns. Throws std::invalid_argument for an unknown action name.
std::vector<ProposedTurn> proposeTurnsFromEvents(const std::vector<TrialEvent>& events,
                                                 const TurnCriterion& criterion = {},
                                                 const SensedTurnRules& rules = {});

}  // namespace eiha::core
