#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/agreement.h"
#include "core/analysis/study_results.h"

namespace eiha::sessions {
class Database;
}

namespace eiha::app {

/// Where the turns of the results come from.
struct ResultsSource {
  enum class Kind { Logs, Proposed, Coder, Consensus };
  Kind kind = Kind::Logs;
  std::string coderA;  ///< Coder, Consensus
  std::string coderB;  ///< Consensus

  /// "logs", "proposed", "coder:NAME" or "consensus:A,B"; throws
  /// std::invalid_argument naming the text otherwise.
  static ResultsSource parse(const std::string& text);
  std::string text() const;  ///< the form parse() reads
  /// One line saying what the turns are, e.g. "turns coded by anna".
  std::string description(int64_t tolerance_ms) const;
  bool operator==(const ResultsSource&) const = default;
};

/// The name that stands for the turns proposed from the logs where a coder name is expected.
inline constexpr const char* kProposedCoder = "proposed";

/// What to analyse.
struct ResultsRequest {
  ResultsSource source;
  core::StudyOptions study;          ///< reference, permutation samples, seed
  std::optional<std::string> studyName;  ///< only trials of this study
  int64_t consensusTolerance_ms = 500;   ///< events of both coders this close form the consensus
};

/// A trial the results leave out, and why.
struct ExcludedTrial {
  int64_t trialId = 0;
  std::string condition;
  std::string reason;  ///< "status aborted", "not coded by anna", ...
};

/// The results of a study database from one source.
struct StudyReport {
  ResultsRequest request;
  std::string databasePath;
  core::StudyResults results;
  std::vector<ExcludedTrial> excluded;
};

/// Analyses every complete trial of the database (of request.studyName when
/// given) by the paper's criterion on the chosen source: the logs
/// (core::analyseTurns on the recorded events; an action or turn still open
/// at the end is closed at the trial's recorded end, as the running trial
/// closed it for its outcome), or coded turns
/// (core::analyseCodedTurns) from a coder's annotations, the consensus of two
/// coders (core::consensusEvents) or the turns proposed from the logs.
/// Trials that are not complete, or that the chosen coders did not code, are
/// excluded and listed. Throws std::runtime_error naming the trial when its
/// events cannot be read, std::invalid_argument for a reference condition
/// without trials.
StudyReport buildStudyReport(sessions::Database& db, const ResultsRequest& request);

/// A trial's coded events as agreement sees them: the annotations of `coder`
/// (rows whose source is "proposed" are proposals, not coding, and are left
/// out; "note" labels are left out), or with kProposedCoder the turns proposed
/// from the trial's log. Times in ms since the trial start.
std::vector<core::LabelledInterval> codedEvents(sessions::Database& db, int64_t trialId, const std::string& coder);

/// Every coder with annotations in the database (proposals left out), sorted.
std::vector<std::string> codersOf(sessions::Database& db);

/// Agreement between two codings of one trial.
struct TrialAgreement {
  int64_t trialId = 0;
  std::string coderA, coderB;
  core::GridAgreement grid;
  core::EventAgreement events;
};

/// Agreement of coder A (the reference of precision / recall) and coder B
/// (a coder or kProposedCoder) on one trial, over the trial's recorded length
/// when it is known. Throws std::runtime_error naming the coder and trial when
/// a coder has no events in that trial.
TrialAgreement trialAgreement(sessions::Database& db, int64_t trialId, const std::string& coderA,
                              const std::string& coderB, int64_t grid_ms = 100, int64_t tolerance_ms = 500);

}  // namespace eiha::app
