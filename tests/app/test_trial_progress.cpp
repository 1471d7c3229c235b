// The progress of `eiha experiment` (and sweep, diagnose): a bar redrawn with
// carriage returns on a terminal, plain lines on a pipe or a log file.

#include <gtest/gtest.h>

#include <sstream>

#include "app/runtime/trial_progress.h"

using eiha::app::TrialProgress;

TEST(TrialProgress, NotATerminalGetsPlainLinesOnePerTwentieth) {
  std::ostringstream out;
  TrialProgress progress(out, /*terminal=*/false);
  for (int done = 0; done <= 40; ++done) progress(done, 40);
  // 40 trials: a line every 2 trials (5 %), from 0/40 to 40/40: 21 lines.
  std::string expected;
  for (int done = 0; done <= 40; done += 2) expected += std::to_string(done) + "/40 trials\n";
  EXPECT_EQ(out.str(), expected);
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
}

TEST(TrialProgress, FewTrialsGetOneLineEach) {
  std::ostringstream out;
  TrialProgress progress(out, /*terminal=*/false);
  for (int done = 0; done <= 3; ++done) progress(done, 3);
  EXPECT_EQ(out.str(), "0/3 trials\n1/3 trials\n2/3 trials\n3/3 trials\n");
}

TEST(TrialProgress, TerminalRedrawsOneBar) {
  std::ostringstream out;
  TrialProgress progress(out, /*terminal=*/true);
  progress(0, 3);
  progress(1, 3);
  progress(3, 3);
  const std::string empty(30, '.'), third = std::string(10, '#') + std::string(20, '.'), full(30, '#');
  EXPECT_EQ(out.str(), "\r[" + empty + "] 0/3 trials\r[" + third + "] 1/3 trials\r[" + full + "] 3/3 trials\n");
}

TEST(TrialProgress, TerminalCountStyleHasNoBar) {
  std::ostringstream out;
  TrialProgress progress(out, /*terminal=*/true, TrialProgress::Style::Count);
  progress(1, 2);
  progress(2, 2);
  EXPECT_EQ(out.str(), "\r1/2 trials\r2/2 trials\n");
}
