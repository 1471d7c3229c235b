// eiha export: writes one trial of a study database as CSV, ELAN .eaf or BORIS .boris.

#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/runtime/trial_recording.h"
#include "sessions/boris_export.h"
#include "sessions/database.h"
#include "sessions/eaf_file.h"
#include "sessions/trial_csv.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha export --trial ID --format FORMAT --out FILE [--db FILE] [--with-media]\n"
    "  FORMAT: frames-csv, events-csv, annotations-csv, experiences-csv, eaf, boris\n"
    "  eaf and boris reference the trial's videos (with --with-media: copied beside FILE)";

int exportCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("db", std::string(kDatabaseHelp) + " (default ~/.local/share/eiha-workbench/sessions.sqlite)")
      .value("trial", "id of the trial (see eiha trials)")
      .value("format", "frames-csv, events-csv, annotations-csv, experiences-csv, eaf or boris")
      .value("out", "file to write")
      .flag("with-media", "eaf, boris: copy the trial's videos beside the exported file and reference the copies");
  if (!options.parse(args, kUsage)) return 0;
  const int64_t trial = options.getInt("trial");
  const std::string format = options.get("format");
  const std::string out = options.get("out");
  sessions::Database db;
  db.openOrThrow(databaseOption(options, app::defaultDatabasePath()));
  int64_t count = 0;
  std::string what;
  if (format == "frames-csv") {
    count = sessions::TrialCsv(db).exportFrames(trial, out);
    what = "frames";
  } else if (format == "events-csv") {
    count = sessions::TrialCsv(db).exportEvents(trial, out);
    what = "events";
  } else if (format == "annotations-csv") {
    count = sessions::TrialCsv(db).exportAnnotations(trial, out);
    what = "annotations";
  } else if (format == "experiences-csv") {
    count = sessions::TrialCsv(db).exportExperiences(trial, out);
    what = "experiences";
  } else if (format == "eaf" || format == "boris") {
    sessions::ExportOptions exportOptions;
    exportOptions.withMedia = options.has("with-media");
    const sessions::ExportResult result = format == "eaf"
                                              ? sessions::EafFile(db).exportTrial(trial, out, exportOptions)
                                              : sessions::BorisExport(db).exportTrial(trial, out, exportOptions);
    count = result.written;
    what = format == "eaf" ? "coder annotations (plus action, face and beat tiers)" : "coded events (plus the log's)";
    for (const std::string& media : result.mediaFiles) std::cout << "video: " << media << "\n";
    for (const std::string& warning : result.warnings) std::cerr << "eiha export: warning: " << warning << "\n";
  } else {
    throw UsageError("unknown --format '" + format + "' (see --help)");
  }
  std::cout << "wrote " << count << " " << what << " of trial " << trial << " to " << out << "\n";
  return 0;
}

const CommandRegistration kRegistration{{"export", "write a trial as CSV, ELAN .eaf or BORIS .boris", exportCommand}};

}  // namespace
}  // namespace eiha::cli
