#include "app/runtime/trial_progress.h"

#include <unistd.h>

#include <string>

namespace eiha::app {

namespace {
constexpr int kBarWidth = 30;
}

TrialProgress::TrialProgress(std::ostream& out, bool terminal, Style style)
    : out_(out), terminal_(terminal), style_(style) {}

bool TrialProgress::stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

void TrialProgress::operator()(int done, int total) {
  if (!terminal_) {
    const int twentieth = total > 0 ? done * 20 / total : 20;
    if (twentieth < lastTwentieth_) lastTwentieth_ = -1;  // a new run on the same stream
    if (twentieth == lastTwentieth_ && done != total) return;
    if (done == total && lastTwentieth_ == 20) return;  // the end is printed once
    lastTwentieth_ = twentieth;
    out_ << done << "/" << total << " trials\n" << std::flush;
    return;
  }
  out_ << "\r";
  if (style_ == Style::Bar) {
    const int filled = total > 0 ? done * kBarWidth / total : kBarWidth;
    out_ << "[" << std::string(static_cast<size_t>(filled), '#') << std::string(static_cast<size_t>(kBarWidth - filled), '.')
         << "] ";
  }
  out_ << done << "/" << total << " trials";
  if (done == total) out_ << "\n";
  out_ << std::flush;
}

}  // namespace eiha::app
