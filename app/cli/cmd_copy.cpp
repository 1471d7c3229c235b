// eiha copy: whole trials from one study database into another, SQLite file or
// PostgreSQL server in either direction (e.g. a laptop's study into the lab's database).

#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "sessions/database.h"
#include "sessions/study_merge.h"

namespace eiha::cli {
namespace {

const char* kUsage = "Usage: eiha copy --from DATABASE --to DATABASE";

int copyCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("from", std::string("copy the trials of this ") + kDatabaseHelp)
      .value("to", std::string("into this one (created or migrated when needed): ") + kDatabaseHelp);
  if (!options.parse(args,
                     std::string(kUsage) +
                         "\n\nCopies every trial with all its rows (frames, events, experiences, coded events,\n"
                         "imports, linked videos) and its media references. Trial ids are renumbered; a trial\n"
                         "already in the target (same recorder token, or started_at + seed + condition) is\n"
                         "skipped, so copying twice adds nothing. Media files beside an SQLite source are copied\n"
                         "beside an SQLite target, and referenced by absolute path from PostgreSQL.")) {
    return 0;
  }
  if (!options.has("from") || !options.has("to")) throw UsageError(std::string("need --from and --to\n") + kUsage);
  const std::string from = databaseOption(options, "", "from");
  const std::string to = databaseOption(options, "", "to");
  sessions::Database target;
  target.openOrThrow(to);
  const sessions::MergeReport report = sessions::copyStudy(from, target);
  for (const std::string& warning : report.warnings) std::cerr << "warning: " << warning << "\n";
  std::cout << from << " -> " << target.location().describe() << ": " << report.copied << " trials copied, "
            << report.skipped << " already there\n";
  return 0;
}

const CommandRegistration kRegistration{
    {"copy", "copy whole trials between study databases (SQLite file <-> PostgreSQL), without duplicating any",
     copyCommand}};

}  // namespace
}  // namespace eiha::cli
