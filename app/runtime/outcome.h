#pragma once

#include <cstdint>
#include <string>

#include "app/runtime/experiment.h"

namespace eiha::app {

/// The summary `eiha run` prints: steps, experiences alive, behaviours learned with learning times.
std::string formatTrialSummary(const TrialResult& result);

/// The paper's tables for an experiment: per condition and behaviour the
/// number and percentage of successful trials with Fisher's exact p against
/// the first condition (STM; one-sided "first better" and two-sided), the
/// per-trial learning times (X = not learned) with their means, and the
/// difference of mean learning time against the first condition with the
/// permutation test's p (`samples` relabellings; behaviour b and the i-th
/// condition seeded with deriveSeed(seed, 1000 b + i); both in the heading).
/// The learning times are pooled in trial order (index within the condition),
/// so `eiha results` on the recorded database gives the same Fisher p and
/// outcomes always, the same permutation p only when its trial ids follow that
/// order and its conditions are in the same order (docs/results.md).
std::string formatExperimentTables(const ExperimentResults& results, int samples = 1000, uint64_t seed = 1);

/// One CSV row per trial (header first): condition, trial, seed, status,
/// peekaboo_learned, peekaboo_learning_time_s, drumming_learned,
/// drumming_learning_time_s, steps, experiences, duration_s.
std::string experimentCsv(const ExperimentResults& results);

}  // namespace eiha::app
