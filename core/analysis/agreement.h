#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace eiha::core {

/// One coded event for agreement: a label over [start_ms, end_ms) (ms since trial start).
struct LabelledInterval {
  std::string label;
  int64_t start_ms = 0;
  int64_t end_ms = 0;

  bool operator==(const LabelledInterval&) const = default;
};

/// Cohen's kappa from a square confusion matrix (rows = coder A, columns = coder B).
struct KappaResult {
  /// (p_o - p_e) / (1 - p_e); nullopt when p_e = 1 (both coders used one and
  /// the same category throughout, so chance agreement is already perfect).
  std::optional<double> kappa;
  double observedAgreement = 0.0;  ///< p_o: share of cells on the diagonal
  double chanceAgreement = 0.0;    ///< p_e: sum over categories of rowShare * columnShare
  int64_t cells = 0;               ///< grid cells counted
};

/// Cohen's kappa of a confusion matrix (counts, rows A, columns B).
/// Throws std::invalid_argument when the matrix is not square.
KappaResult cohensKappa(const std::vector<std::vector<int64_t>>& confusion);

/// Kappa for one label: each cell is "label present" or "absent" for each coder.
struct LabelKappa {
  std::string label;
  /// 2x2 counts: [A present][B present], [A present][B absent], [A absent][B present], [A absent][B absent].
  int64_t bothPresent = 0, onlyA = 0, onlyB = 0, bothAbsent = 0;
  KappaResult kappa;
};

/// Agreement of two codings on a time grid (BORIS's time-slice kappa): the
/// span [0, span_ms) is cut into cells of grid_ms; a coder's category for a
/// cell is the set of labels whose interval holds the cell's centre
/// (start <= centre < end), written "a + b" in label order, or "(none)".
/// The overall kappa is over these categories; the per-label kappas over
/// present / absent. The grid width changes the values: state it with them.
struct GridAgreement {
  int64_t grid_ms = 100;
  int64_t span_ms = 0;
  /// Categories in the order of the confusion matrix: label combinations seen
  /// in either coding (sorted), "(none)" last.
  std::vector<std::string> categories;
  std::vector<std::vector<int64_t>> confusion;  ///< [category of A][category of B], cell counts
  KappaResult overall;
  std::vector<LabelKappa> labels;  ///< per label of either coding, sorted by label

  /// The kappa of `label`; an empty result (kappa nullopt, no cells) for a label neither coded.
  KappaResult kappaOf(const std::string& label) const;
};

inline constexpr const char* kNoLabelCategory = "(none)";

/// Time-grid agreement of codings `a` and `b`. span_ms = 0: up to the latest
/// end in either coding (rounded up to whole cells). Zero-length events cover
/// no cell. Throws std::invalid_argument when grid_ms <= 0 or an event ends
/// before it starts (the message names the label and times).
GridAgreement gridAgreement(const std::vector<LabelledInterval>& a, const std::vector<LabelledInterval>& b,
                            int64_t grid_ms = 100, int64_t span_ms = 0);

/// Event agreement for one label: events of A and B matched one-to-one.
struct LabelEventAgreement {
  std::string label;
  int eventsA = 0, eventsB = 0, matched = 0;
  /// matched / eventsB (B's events that A also coded); nullopt when B has none.
  std::optional<double> precision;
  /// matched / eventsA (A's events that B found); nullopt when A has none.
  std::optional<double> recall;
  /// 2 matched / (eventsA + eventsB); nullopt when neither coded the label.
  std::optional<double> f1;
};

/// Event agreement over all labels, with A taken as the reference.
struct EventAgreement {
  int64_t tolerance_ms = 500;
  std::vector<LabelEventAgreement> labels;  ///< sorted by label
  LabelEventAgreement overall;              ///< label "(all)": sums over the labels
  /// The matched pairs (index into a, index into b), by A's index.
  std::vector<std::pair<size_t, size_t>> pairs;
};

/// Two events of the same label can be matched when both their starts and
/// their ends differ by at most tolerance_ms. Matching is one-to-one and
/// optimal per label (Hungarian assignment): as many matches as possible,
/// and among those the least total boundary difference. Greedy matching by
/// time can lose a match when one event is within tolerance of two (see the
/// tests). Throws std::invalid_argument for a negative tolerance.
EventAgreement eventAgreement(const std::vector<LabelledInterval>& a, const std::vector<LabelledInterval>& b,
                              int64_t tolerance_ms = 500);

/// The matched pairs of eventAgreement as one coding: per pair the label over
/// the mean of both starts and the mean of both ends (ms, rounded down);
/// unmatched events are dropped. Sorted by start.
std::vector<LabelledInterval> consensusEvents(const std::vector<LabelledInterval>& a,
                                              const std::vector<LabelledInterval>& b, int64_t tolerance_ms = 500);

/// Minimum-cost assignment of rows to columns of a rectangular cost matrix
/// (Hungarian algorithm, O(n^3)); result[row] = column or -1 when there are
/// more rows than columns. Exposed for the tests.
std::vector<int> minimumCostAssignment(const std::vector<std::vector<double>>& cost);

}  // namespace eiha::core
