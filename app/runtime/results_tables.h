#pragma once

#include <string>

#include "app/runtime/results_source.h"
#include "sessions/csv_table.h"

namespace eiha::app {

/// A p-value or number as the tables print it ("0.024"; "--" when absent).
std::string formatP(const std::optional<double>& p);

/// An agreement share in [0, 1] (observed or chance agreement) with 4 decimals,
/// or as many more (up to 9) as keep a value below 1 from reading as 1:
/// 0.82 -> "0.8200", 0.99967 -> "0.9997", 0.999996 -> "0.999996", 1 -> "1.0000"
/// (a value closer to 1 than 9 decimals show: "0.999999999").
std::string formatShare(double share);

/// The plain-text tables `eiha results` prints: source and settings; per
/// behaviour and condition successes / trials and %, with Fisher's exact test
/// against the reference (one-sided "reference learns more often" and
/// two-sided); per-trial learning times (X = not learned) and turns; mean and
/// SD of the learning times with the difference against the reference and the
/// randomised permutation test's two-sided p and sample count; the excluded trials.
std::string formatStudyReport(const StudyReport& report);

/// One row per condition and behaviour: behaviour, condition, successes,
/// trials, percent, mean_time_s, sd_time_s, fisher_p_one_sided_reference_more,
/// fisher_p_two_sided, mean_diff_s, permutation_p_two_sided, permutation_samples.
sessions::CsvTable studySummaryCsv(const core::StudyResults& results);
/// One row per trial: trial, condition, human_turns, then per behaviour
/// learned, learning_time_s, robot_turns, answered_turns, longest_run.
sessions::CsvTable studyTrialsCsv(const core::StudyResults& results);
/// `path` with "-trials" before its extension (where studyTrialsCsv goes beside the summary).
std::string trialsCsvPathFor(const std::string& summaryPath);

/// The agreement of two codings as text: kappa overall and per label with the
/// grid width next to each value, the confusion matrix, and per label the
/// events, matches, precision, recall and F1 at the tolerance.
std::string formatAgreement(const TrialAgreement& agreement);
/// One row per label and one "(all)": label, kappa, grid_ms, events_a, events_b,
/// matched, precision, recall, f1, tolerance_ms.
sessions::CsvTable agreementCsv(const TrialAgreement& agreement);

}  // namespace eiha::app
