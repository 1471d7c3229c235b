#pragma once

#include <vector>

#include "core/analysis/agreement.h"
#include "core/analysis/interaction_log.h"
#include "core/analysis/turn_analysis.h"

namespace eiha::core {

/// Turns proposed from a trial's log as coded events with the default coding
/// scheme's labels (coding_labels): each robot turn analyseTurns segments as
/// "robot peek-a-boo turn" / "robot drumming turn" over its start to end, each
/// logged human turn as "human ... turn", and each robot action outside a turn
/// that breaks a run there (not a no-op, not a rest home) as "other robot
/// action". An unfinished turn at the end of the log is left out, as
/// analyseTurns does. Interim: stands in for the proposed turns of the Code
/// mode until they exist, and is meant to be replaced by them.
std::vector<LabelledInterval> interimProposedTurns(const InteractionLog& log, const TurnCriterion& criterion = {});

}  // namespace eiha::core
