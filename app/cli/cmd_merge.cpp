// eiha merge: the trials of several study databases (e.g. the shards of an
// experiment) into one.

#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "sessions/database.h"
#include "sessions/study_merge.h"

namespace eiha::cli {
namespace {

const char* kUsage = "Usage: eiha merge OUT.sqlite IN.sqlite...";

int mergeCommand(const std::vector<std::string>& args) {
  if (!args.empty() && (args.front() == "--help" || args.front() == "-h")) {
    std::cout << kUsage
              << "\n\nCopies every trial of each IN (in order) with all its rows and media into OUT (created when\n"
                 "missing). Trials already in OUT (same recorder token, or started_at + seed + condition) are\n"
                 "skipped, so merging the same input twice adds nothing.\n";
    return 0;
  }
  if (args.size() < 2) throw UsageError(std::string("need an output and at least one input\n") + kUsage);
  sessions::Database out;
  out.openOrThrow(args.front());
  int copied = 0, skipped = 0;
  for (size_t i = 1; i < args.size(); ++i) {
    const sessions::MergeReport report = sessions::mergeStudy(out, args[i]);
    for (const std::string& warning : report.warnings) std::cerr << "warning: " << warning << "\n";
    std::cout << report.input << ": " << report.copied << " trials copied, " << report.skipped
              << " already there\n";
    copied += report.copied;
    skipped += report.skipped;
  }
  std::cout << args.front() << ": " << copied << " trials copied, " << skipped << " already there\n";
  return 0;
}

const CommandRegistration kRegistration{
    {"merge", "merge study databases (e.g. an experiment's shards) into one, without duplicating trials",
     mergeCommand}};

}  // namespace
}  // namespace eiha::cli
