#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/action_repertoire.h"
#include "core/analysis/statistics.h"

namespace eiha::core {

/// One behaviour in one trial, by the paper's criterion on whichever source
/// (logs or coded turns) the caller analysed.
struct TrialBehaviourResult {
  bool learned = false;
  std::optional<double> learningTime_s;  ///< the paper's learning time; nullopt if not learned
  int robotTurns = 0;                    ///< robot turns of this game
  int answeredTurns = 0;                 ///< of which the human answered
  int longestRun = 0;                    ///< longest run of consecutive answered turns
};

/// One trial of a study for the results tables.
struct TrialResultRow {
  int64_t trialId = 0;
  std::string condition;
  int humanTurns = 0;  ///< human turns of either game
  std::array<TrialBehaviourResult, kBehaviourCount> behaviours;  ///< indexed by Behaviour
};

/// One condition and behaviour of the study, with its tests against the reference condition.
struct ConditionSummary {
  std::string condition;
  int trials = 0;
  int successes = 0;
  double percent = 0.0;                         ///< 100 successes / trials (0 with no trials)
  std::vector<std::optional<double>> times_s;   ///< per trial in trial order; nullopt = not learned
  std::optional<double> meanTime_s;             ///< of the successful trials
  std::optional<double> sdTime_s;               ///< sample SD (n - 1) of the successful trials
  /// Against the reference (nullopt for the reference itself): table
  /// [reference successes, failures; this successes, failures], so `greater`
  /// is the one-sided p for "the reference learns more often".
  std::optional<FisherResult> fisher;
  /// Difference mean(this) - mean(reference) of the successful trials' times,
  /// randomised permutation test (two-sided); nullopt when either has no success.
  std::optional<PermutationResult> permutation;
};

/// How to summarise a study.
struct StudyOptions {
  std::string reference = "stm";  ///< condition the others are tested against
  int permutationSamples = 1000;  ///< the paper's 1000
  uint64_t seed = 1;              ///< permutation test of behaviour b, condition i uses deriveSeed(seed, 1000 b + i)
};

/// The paper's tables for a study: per condition and behaviour the successes,
/// learning times and tests against the reference.
struct StudyResults {
  StudyOptions options;
  std::vector<std::string> conditions;  ///< reference first, then stm, truncated, none, then the rest by name
  std::vector<TrialResultRow> trials;   ///< in condition order, then trial id
  /// summaries[b][i]: behaviour b, condition conditions[i].
  std::array<std::vector<ConditionSummary>, kBehaviourCount> summaries;

  const ConditionSummary& summary(Behaviour b, const std::string& condition) const;
};

/// Builds the tables. Throws std::invalid_argument naming the reference when
/// no trial has that condition (and the study is not empty), or when samples < 1.
StudyResults buildStudyResults(std::vector<TrialResultRow> trials, const StudyOptions& options = {});

}  // namespace eiha::core
