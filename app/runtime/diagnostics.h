#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/runtime/trial_observer.h"
#include "core/action_repertoire.h"
#include "core/agent.h"
#include "core/analysis/turn_analysis.h"
#include "core/trial_event.h"

namespace eiha::app {

struct ExperimentResults;

/// What the diagnostics need from one agent step: a compact copy of the
/// fields of core::AgentSnapshot they use. Plain data.
struct StepRecord {
  int64_t t_ms = 0;
  double hideScore = 0.0;
  double drumScore = 0.0;
  double reward = 0.0;
  double attention = 0.0;
  eiha::core::ActionId executing = eiha::core::ActionId::Home;  ///< action executing during this frame
  std::optional<eiha::core::ActionId> chosen;                   ///< action selected at this step (robot was idle)
  bool randomCandidate = false;  ///< the selection drew the random candidate (Selection::neighbourIndex == -1)
  size_t experienceCount = 0;    ///< experiences alive after this step

  static StepRecord from(const eiha::core::AgentSnapshot& snapshot);
};

/// Number of time bins of the random-candidate share (TrialDiagnostics::kBinEdges_s).
inline constexpr size_t kDiagnosticsBins = 6;

/// Log measurements of one trial, or of several trials pooled (then every
/// count is a sum over the trials). Only counts are stored, so that pooling is
/// exact; shares are computed from them (see the accessors).
///
/// Definitions (docs/experiment.md, "Diagnostics command"):
/// - time bins [0, 10), [10, 30), [30, 60), [60, 120), [120, 300), [300, 600] s of
///   the selection's frame time; selections after 600 s are in no bin.
/// - robot turns and answers: core::analyseTurns on the log built from the events
///   (open action and turns closed at the trial end).
/// - an answer overlaps the robot's next action when the robot's next action after
///   the turn that is not a no-op starts while the answering human turn runs
///   (human start <= action start < human end).
/// - a frame with hide score > 0 is credited to a partner hide when a
///   partner_hide_start ... partner_hide_end interval (answer or offer) overlaps the
///   STM window (t - W, t]; otherwise to a look-away when a face-lost interval
///   (face_lost ... face_found) during which the partner's gaze target was "away"
///   overlaps the window; otherwise to "other".
/// - after start-drum: the next selection that is not a no-op, per action.
struct TrialDiagnostics {
  /// Edges of the time bins in seconds; the last bin includes its upper edge.
  static constexpr std::array<double, kDiagnosticsBins + 1> kBinEdges_s = {0, 10, 30, 60, 120, 300, 600};

  std::string condition;
  int trial = -1;     ///< 0-based index within the condition; -1 for pooled rows
  uint64_t seed = 0;  ///< trial seed (0 for pooled rows)
  int trials = 1;     ///< trials summed into this record

  int64_t frames = 0;      ///< agent steps
  int64_t selections = 0;  ///< steps at which an action was chosen
  int64_t randomSelections = 0;
  std::array<int64_t, kDiagnosticsBins> binSelections{};
  std::array<int64_t, kDiagnosticsBins> binRandom{};
  std::array<int64_t, eiha::core::kActionCount> chosen{};     ///< selections per action (ActionId index)
  std::array<int64_t, eiha::core::kActionCount> executing{};  ///< frames per executing action

  /// Per game (core::Behaviour index).
  struct Game {
    int robotTurns = 0;              ///< complete robot turns
    int answeredTurns = 0;           ///< answered by the partner
    int answersOverlapping = 0;      ///< answers still running when the robot's next non-no-op action starts
    int learned = 0;                 ///< trials in which the criterion was met
    double learningTimeSum_s = 0.0;  ///< sum of the learning times of those trials
    int partnerAnswers = 0;          ///< partner turns (hide / drum) with reason "answer"
    int partnerOffers = 0;           ///< partner turns with reason "offer"
    int partnerRetires = 0;          ///< partner_retires events of this game
  };
  std::array<Game, eiha::core::kBehaviourCount> games{};

  int64_t hideFrames = 0;        ///< frames with hide score > 0
  int64_t hideFromPartner = 0;   ///< of which a partner hide overlaps the STM window
  int64_t hideFromLookAway = 0;  ///< else a face loss while the gaze was away overlaps it
  int64_t hideOther = 0;         ///< neither
  int64_t drumFrames = 0;        ///< frames with drum score > 0

  double experienceSum = 0.0;      ///< sum over frames of the experiences alive
  size_t experiencesMax = 0;       ///< largest number alive in any frame
  double experiencesEndSum = 0.0;  ///< sum over trials of the number alive at the end

  std::array<int64_t, eiha::core::kActionCount> afterStartDrum{};  ///< next non-no-op choice after start-drum
  int64_t partnerBeats = 0;
  int64_t robotBeats = 0;

  /// random / selections in bin `bin`; nullopt when the bin has no selection.
  std::optional<double> randomShare(size_t bin) const;
  /// Mean experiences alive per frame; mean at the end over the trials.
  std::optional<double> experiencesMean() const;
  double experiencesAtEnd() const { return trials ? experiencesEndSum / trials : 0.0; }
  /// Adds another record's counts (labels are kept).
  void add(const TrialDiagnostics& other);
};

/// Computes a trial's diagnostics from its events (in time order) and its
/// step records. `stmWindow_s` is the STM window W (samples held / frame rate) used to
/// classify hide reward; the trial ends at the later of the last step and the
/// last event. Pure function. Throws std::invalid_argument (from the log
/// builder) for an action event with an unknown action name.
TrialDiagnostics diagnoseTrial(const std::vector<eiha::core::TrialEvent>& events, const std::vector<StepRecord>& steps,
                               double stmWindow_s, const eiha::core::TurnCriterion& criterion = {});

/// Collects the events and step records of one trial and computes its
/// diagnostics when the trial ends (the STM window is read from the trial's
/// parameters). One observer per trial; called on the trial's thread.
class DiagnosticsObserver : public TrialObserver {
 public:
  void trialStarted(const TrialInfo& info, const eiha::core::SensorLayout& layout) override;
  void agentStepped(const eiha::core::AgentSnapshot& snapshot) override;
  void eventHappened(const eiha::core::TrialEvent& event) override;
  void trialEnded(const TrialEnd& end) override;

  /// The diagnostics, set once the trial has ended (labels: condition and seed of the trial).
  const std::optional<TrialDiagnostics>& result() const { return result_; }
  /// The STM window (s) the hide reward is classified with, from the trial's parameters.
  double stmWindow_s() const { return stmWindow_s_; }

 private:
  std::vector<eiha::core::TrialEvent> events_;
  std::vector<StepRecord> steps_;
  double stmWindow_s_ = 4.0;
  std::string condition_;
  uint64_t seed_ = 0;
  std::optional<TrialDiagnostics> result_;
};

/// Sums the trials of each condition, in the order of the experiment's conditions
/// (trials without diagnostics are skipped).
std::vector<TrialDiagnostics> poolByCondition(const ExperimentResults& results);
/// The trials' diagnostics in the experiment's order (those that have them).
std::vector<TrialDiagnostics> trialDiagnostics(const ExperimentResults& results);

/// Readable tables: per condition (pooled) every measurement, then one line per trial.
std::string formatDiagnostics(const std::vector<TrialDiagnostics>& conditions,
                              const std::vector<TrialDiagnostics>& trials);
/// CSV, header first, one row per record (trial = "all" for pooled rows).
std::string diagnosticsCsv(const std::vector<TrialDiagnostics>& rows);
/// Writes DIR/diagnostics_trials.csv, DIR/diagnostics_conditions.csv and
/// DIR/diagnostics.txt (creating DIR). Throws std::runtime_error naming the file on failure.
void writeDiagnosticsFiles(const ExperimentResults& results, const std::string& dir);

}  // namespace eiha::app
