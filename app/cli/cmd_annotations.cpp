// eiha annotations: lists the coded events of a trial (every coder, or one).

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/runtime/trial_recording.h"
#include "sessions/coding_dao.h"
#include "sessions/database.h"
#include "sessions/trial_dao.h"

namespace eiha::cli {
namespace {

const char* kUsage = "Usage: eiha annotations --trial ID [--db FILE] [--coder NAME]";

/// "m:ss.mmm" of a time in ms.
std::string clockText(int64_t ms) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%lld:%02lld.%03lld", static_cast<long long>(ms / 60000),
                static_cast<long long>((ms / 1000) % 60), static_cast<long long>(ms % 1000));
  return buffer;
}

int annotationsCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("db", std::string(kDatabaseHelp) + " (default ~/.local/share/eiha-workbench/sessions.sqlite)")
      .value("trial", "id of the trial (see eiha trials)")
      .value("coder", "only this coder's events");
  if (!options.parse(args, kUsage)) return 0;
  const int64_t trial = options.getInt("trial");
  sessions::Database db;
  db.openOrThrow(databaseOption(options, app::defaultDatabasePath()));
  sessions::TrialDao(db.connection()).get(trial);
  const auto coder = options.optional("coder");
  const auto events = sessions::CodingDao(db).events(trial, coder);
  std::printf("%-6s %-12s %-24s %10s %10s %9s  %-17s %s\n", "id", "coder", "label", "start", "end", "length_ms",
              "source", "comment");
  for (const sessions::CodedEvent& e : events)
    std::printf("%-6lld %-12s %-24s %10s %10s %9lld  %-17s %s\n", static_cast<long long>(e.id), e.coder.c_str(),
                e.label.c_str(), clockText(e.start_ms).c_str(), clockText(e.end_ms).c_str(),
                static_cast<long long>(e.end_ms - e.start_ms), sessions::codedEventSourceName(e.source),
                e.comment.c_str());
  if (events.empty())
    std::printf("(no coded events in trial %lld%s)\n", static_cast<long long>(trial),
                coder ? (" by " + *coder).c_str() : "");
  return 0;
}

const CommandRegistration kRegistration{
    {"annotations", "list the coded events of a trial (times, labels, coders, comments)", annotationsCommand}};

}  // namespace
}  // namespace eiha::cli
