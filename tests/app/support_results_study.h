#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/agreement.h"

namespace eiha::app::testing {

/// Coded events of one game in one trial (labels of the default coding
/// scheme), worked out so that the paper's criterion gives a known result:
///
/// learned in T ms (T = 12000 or T >= 16000): when T > 12000 an unanswered
/// robot turn [start, start + 2000] comes first; then three answered robot
/// turns at p, p + 5000, p + 10000 (each 2000 ms, answered by a human turn
/// [+2000, +3000]) with p = start + T - 12000. The third ends at p + 12000,
/// so the learning time (first robot turn's start to the end of the third
/// answered turn) is T. Human turns: 3.
///
/// not learned (nullopt): answered, answered, unanswered robot turns at
/// start, start + 5000, start + 10000. Robot turns 3, answered 2, human turns 2.
std::vector<core::LabelledInterval> codedGame(bool peekaboo, int64_t start_ms, std::optional<int64_t> learningTime_ms);

/// The study of the results tests: 16 trials in study "results-test", coded by
/// "anna" (every complete trial) and "ben" (the stm trials, anna's events
/// 200 ms later), 10 minutes each. Peek-a-boo is coded from 0 s, drumming from
/// 200 s. Learning times in s (X = not learned):
///
///   trial  condition  peek-a-boo  drumming
///   1-5    stm        20 30 40 50 60      100 120 140 160 X
///   6-10   truncated  25 35 45 X 55       300 320 X 340 X
///   11-15  none       30 30 30 30 30      X X X X X
///   16     stm        (aborted, coded like trial 1: must be excluded)
///
/// Each trial with a learned peek-a-boo also holds an unaccepted proposal of
/// anna's (source "proposed"): an other robot action inside the run, which
/// would make peek-a-boo not learned if it were counted as coding.
void buildResultsStudy(const std::string& databasePath);

}  // namespace eiha::app::testing
