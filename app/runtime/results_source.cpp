#include "app/runtime/results_source.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "core/analysis/coded_turns.h"
#include "core/analysis/proposed_turns.h"
#include "core/analysis/interaction_log.h"
#include "core/analysis/turn_analysis.h"
#include "sessions/annotation_dao.h"
#include "sessions/coding_dao.h"
#include "sessions/database.h"
#include "sessions/event_dao.h"
#include "sessions/trial_dao.h"

namespace eiha::app {

using core::Behaviour;

namespace {

const char* kProposedSource = "proposed";  // AnnotationRow::source of a proposal not yet accepted

/// The trial's log with an action or turn still open at the end closed at the
/// trial's end (end_ms, ms since its start; the last event when later or unknown),
/// as the running trial closed it for the outcome it recorded.
core::InteractionLog trialLog(sessions::Database& db, int64_t trialId, std::optional<int64_t> end_ms) {
  std::vector<core::TrialEvent> events;
  for (const auto& e : sessions::EventDao(db.connection()).events(trialId))
    events.push_back({e.t_ms, e.kind, e.value, e.detailJson});
  try {
    return core::InteractionLog::fromEvents(events, end_ms.value_or(0));
  } catch (const std::exception& e) {
    throw std::runtime_error("trial " + std::to_string(trialId) + " in " + db.path() + ": " + e.what());
  }
}

/// A result row from either analysis' outcomes (BehaviourOutcome or CodedBehaviourOutcome).
template <typename Outcomes>
core::TrialResultRow rowOf(const Outcomes& outcomes, size_t humanTurns) {
  core::TrialResultRow row;
  row.humanTurns = static_cast<int>(humanTurns);
  for (size_t b = 0; b < outcomes.size(); ++b)
    row.behaviours[b] = {outcomes[b].learned, outcomes[b].learningTime_s, outcomes[b].robotTurns,
                         outcomes[b].answeredTurns, outcomes[b].longestRun};
  return row;
}

core::TrialResultRow rowFromLogs(const core::InteractionLog& log) {
  return rowOf(core::analyseTurns(log).outcomes, log.humanTurns.size());
}

core::TrialResultRow rowFromCoding(const std::vector<core::LabelledInterval>& events) {
  std::vector<core::CodedTurn> turns;
  for (const auto& e : events)
    if (auto turn = core::codedTurnFromLabel(e.label, e.start_ms, e.end_ms)) turns.push_back(*turn);
  const core::CodedTurnAnalysis analysis = core::analyseCodedTurns(std::move(turns));
  return rowOf(analysis.outcomes, analysis.humanTurns.size());
}

std::vector<core::LabelledInterval> annotationsOf(sessions::Database& db, int64_t trialId, const std::string& coder) {
  std::vector<core::LabelledInterval> events;
  for (const auto& a : sessions::AnnotationDao(db.connection()).annotations(trialId))
    if (a.coder == coder && a.source != kProposedSource && a.label != core::coding_labels::kNote)
      events.push_back({a.label, a.start_ms, a.end_ms});
  return events;
}

}  // namespace

ResultsSource ResultsSource::parse(const std::string& text) {
  ResultsSource s;
  if (text == "logs") return s;
  if (text == "proposed") {
    s.kind = Kind::Proposed;
    return s;
  }
  if (text.rfind("coder:", 0) == 0 && text.size() > 6) {
    s.kind = Kind::Coder;
    s.coderA = text.substr(6);
    return s;
  }
  if (text.rfind("consensus:", 0) == 0) {
    const std::string pair = text.substr(10);
    const size_t comma = pair.find(',');
    if (comma != std::string::npos && comma > 0 && comma + 1 < pair.size() && pair.find(',', comma + 1) == std::string::npos) {
      s.kind = Kind::Consensus;
      s.coderA = pair.substr(0, comma);
      s.coderB = pair.substr(comma + 1);
      if (s.coderA != s.coderB) return s;
    }
  }
  throw std::invalid_argument("unknown results source '" + text +
                              "' (expected logs, proposed, coder:NAME or consensus:A,B with two different coders)");
}

std::string ResultsSource::text() const {
  switch (kind) {
    case Kind::Logs:
      return "logs";
    case Kind::Proposed:
      return "proposed";
    case Kind::Coder:
      return "coder:" + coderA;
    case Kind::Consensus:
      return "consensus:" + coderA + "," + coderB;
  }
  return "logs";
}

std::string ResultsSource::description(int64_t tolerance_ms) const {
  switch (kind) {
    case Kind::Logs:
      return "turns segmented from the robot's and the partner's logs";
    case Kind::Proposed:
      return "turns proposed from the logs, as coded turns";
    case Kind::Coder:
      return "turns coded by " + coderA;
    case Kind::Consensus:
      return "consensus of " + coderA + " and " + coderB + " (events of both within " +
             std::to_string(tolerance_ms) + " ms, mean of each pair)";
  }
  return {};
}

/// The turns Code mode proposes for a trial (sessions::CodingDao::proposedTurns), as coded events.
std::vector<core::LabelledInterval> proposedEvents(sessions::Database& db, int64_t trialId) {
  std::vector<core::LabelledInterval> events;
  for (const core::ProposedTurn& turn : sessions::CodingDao(db).proposedTurns(trialId))
    events.push_back({turn.label, turn.start_ms, turn.end_ms});
  return events;
}

std::vector<core::LabelledInterval> codedEvents(sessions::Database& db, int64_t trialId, const std::string& coder) {
  if (coder == kProposedCoder) return proposedEvents(db, trialId);
  return annotationsOf(db, trialId, coder);
}

std::vector<std::string> codersOf(sessions::Database& db) {
  std::set<std::string> coders;
  sessions::AnnotationDao annotations(db.connection());
  for (const auto& t : sessions::TrialDao(db.connection()).all())
    for (const auto& a : annotations.annotations(t.id))
      if (a.source != kProposedSource) coders.insert(a.coder);
  return {coders.begin(), coders.end()};
}

StudyReport buildStudyReport(sessions::Database& db, const ResultsRequest& request) {
  StudyReport report;
  report.request = request;
  report.databasePath = db.path();
  const ResultsSource& source = request.source;
  std::vector<core::TrialResultRow> rows;
  for (const sessions::TrialSummary& summary : sessions::TrialDao(db.connection()).summaries()) {
    const sessions::TrialRow& trial = summary.trial;
    if (request.studyName && trial.study != *request.studyName) continue;
    if (trial.status != "complete") {
      report.excluded.push_back({trial.id, trial.condition, "status " + trial.status});
      continue;
    }
    core::TrialResultRow row;
    switch (source.kind) {
      case ResultsSource::Kind::Logs:
        row = rowFromLogs(trialLog(db, trial.id, summary.duration_ms));
        break;
      case ResultsSource::Kind::Proposed:
        row = rowFromCoding(proposedEvents(db, trial.id));
        break;
      case ResultsSource::Kind::Coder: {
        const auto events = annotationsOf(db, trial.id, source.coderA);
        if (events.empty()) {
          report.excluded.push_back({trial.id, trial.condition, "not coded by " + source.coderA});
          continue;
        }
        row = rowFromCoding(events);
        break;
      }
      case ResultsSource::Kind::Consensus: {
        const auto a = annotationsOf(db, trial.id, source.coderA), b = annotationsOf(db, trial.id, source.coderB);
        if (a.empty() || b.empty()) {
          report.excluded.push_back(
              {trial.id, trial.condition, "not coded by " + (a.empty() ? source.coderA : source.coderB)});
          continue;
        }
        row = rowFromCoding(core::consensusEvents(a, b, request.consensusTolerance_ms));
        break;
      }
    }
    row.trialId = trial.id;
    row.condition = trial.condition;
    rows.push_back(std::move(row));
  }
  report.results = core::buildStudyResults(std::move(rows), request.study);
  return report;
}

TrialAgreement trialAgreement(sessions::Database& db, int64_t trialId, const std::string& coderA,
                              const std::string& coderB, int64_t grid_ms, int64_t tolerance_ms) {
  sessions::TrialDao trials(db.connection());
  trials.get(trialId);  // names the trial and file when absent
  TrialAgreement result;
  result.trialId = trialId;
  result.coderA = coderA;
  result.coderB = coderB;
  const auto a = codedEvents(db, trialId, coderA), b = codedEvents(db, trialId, coderB);
  for (const auto* side : {&coderA, &coderB}) {
    if ((side == &coderA ? a : b).empty())
      throw std::runtime_error("coder '" + *side + "' has no coded events in trial " + std::to_string(trialId) +
                               " of " + db.path());
  }
  int64_t span_ms = 0;
  for (const auto& s : trials.summaries())
    if (s.trial.id == trialId && s.duration_ms) span_ms = *s.duration_ms;
  for (const auto* coding : {&a, &b})
    for (const auto& e : *coding) span_ms = std::max(span_ms, e.end_ms);
  result.grid = core::gridAgreement(a, b, grid_ms, span_ms);
  result.events = core::eventAgreement(a, b, tolerance_ms);
  return result;
}

}  // namespace eiha::app
