#pragma once
// Shared by the cluster tests: running the eiha binary and reading a study
// database trial by trial.

#include <QString>
#include <QStringList>
#include <string>
#include <vector>

namespace eiha::testing {

/// What one run of the eiha binary gave.
struct EihaRun {
  int exitCode = -1;
  std::string out, err;
};

/// Path of the built eiha binary.
QString eihaBinary();
/// Runs `eiha args...` (up to `timeout_ms`) and returns its exit code and output.
EihaRun runEiha(const QStringList& args, int timeout_ms = 300000);

/// Every trial of the database at `path` in id order, each as one text holding
/// its trial row (without id, start/end times and recorder token) and all its
/// sensor, frame, neighbour, experience and event rows (without row ids), so two
/// runs of the same trials compare equal trial by trial.
std::vector<std::string> trialDumps(const std::string& path);

/// `text` without its first line (the report names the database there).
std::string withoutFirstLine(const std::string& text);

}  // namespace eiha::testing
