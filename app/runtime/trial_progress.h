#pragma once

#include <ostream>

namespace eiha::app {

/// Progress of a run of trials on a stream (stderr). On a terminal it is one
/// line redrawn in place with carriage returns, a bar of 30 characters
/// "[######........] 12/40 trials" (or just "12/40 trials" without the bar),
/// ended when the last trial is done. On anything else (a pipe, a log file) a
/// redrawn line would pile up as one long line of \r, so it prints plain lines
/// instead, "12/40 trials", one per 5 % of the run (at most 21 lines). Not
/// thread safe: call serialised (ExperimentConfig::progress is).
class TrialProgress {
 public:
  enum class Style { Bar, Count };

  TrialProgress(std::ostream& out, bool terminal, Style style = Style::Bar);

  /// Reports `done` of `total` trials (done = 0 before the first).
  void operator()(int done, int total);

  /// Whether the process's stderr is a terminal (isatty).
  static bool stderrIsTerminal();

 private:
  std::ostream& out_;
  const bool terminal_;
  const Style style_;
  int lastTwentieth_ = -1;  // the last 5 % step printed as a plain line
};

}  // namespace eiha::app
