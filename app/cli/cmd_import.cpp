// eiha import: reads annotations (ELAN .eaf, BORIS .boris, CSV), events (CSV) or
// Pupil Player gaze (gaze_positions.csv) into a trial of a study database.

#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/runtime/trial_recording.h"
#include "sessions/boris_import.h"
#include "sessions/database.h"
#include "sessions/eaf_file.h"
#include "sessions/pupil_gaze_import.h"
#include "sessions/trial_csv.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha import --trial ID --format FORMAT [--db FILE] [options] FILE\n"
    "  FORMAT: eaf, boris, annotations-csv, events-csv, pupil-gaze\n"
    "  A file of annotations imported into the trial before is refused; --replace replaces what it brought.";

int importCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("db", std::string(kDatabaseHelp) + " (default ~/.local/share/eiha-workbench/sessions.sqlite)")
      .value("trial", "id of the trial (see eiha trials)")
      .value("format", "eaf, boris, annotations-csv, events-csv or pupil-gaze")
      .value("coder", "coder of annotations that name none (for boris: of every event; default its subject)", "")
      .flag("replace", "eaf, boris, annotations-csv: replace the annotations an earlier import of this file brought")
      .value("shift-ms", "eaf, boris, annotations-csv: add this to every time (ms)", "0")
      .value("observation", "boris: the observation to import (needed when the project has several)", "")
      .value("pupil-start", "Pupil time in s at trial start (default: from the trial's pupil_sync event)")
      .value("min-confidence", "skip gaze samples below this confidence", "0.6");
  if (!options.parse(args, kUsage)) return 0;
  if (options.positional().size() != 1) throw UsageError("give exactly one FILE to import (see --help)");
  const std::string file = options.positional().front();
  const int64_t trial = options.getInt("trial");
  const std::string format = options.get("format");
  sessions::Database db;
  db.openOrThrow(databaseOption(options, app::defaultDatabasePath()));
  if (format == "eaf" || format == "boris" || format == "annotations-csv") {
    sessions::ImportOptions importOptions;
    importOptions.replace = options.has("replace");
    importOptions.coder = options.get("coder");
    importOptions.shift_ms = options.getInt("shift-ms");
    const sessions::ImportResult result =
        format == "eaf" ? sessions::EafFile(db).importInto(trial, file, importOptions)
        : format == "boris"
            ? sessions::BorisImport(db).importInto(trial, file, importOptions, options.get("observation"))
            : sessions::TrialCsv(db).importAnnotations(trial, file, importOptions);
    std::cout << "imported " << result.imported << " annotations from " << file;
    if (result.replaced > 0) std::cout << " (replacing " << result.replaced << " of an earlier import)";
    std::cout << "\n";
  } else if (format == "events-csv") {
    const int64_t count = sessions::TrialCsv(db).importEvents(trial, file);
    std::cout << "imported " << count << " events from " << file << "\n";
  } else if (format == "pupil-gaze") {
    sessions::PupilGazeImport::Options gaze;
    if (options.has("pupil-start")) gaze.pupilTimeAtTrialStart_s = options.getDouble("pupil-start");
    gaze.minConfidence = options.getDouble("min-confidence");
    const auto result = sessions::PupilGazeImport(db).importInto(trial, file, gaze);
    std::cout << "imported " << result.imported << " gaze samples from " << file << " (skipped "
              << result.skippedLowConfidence << " below confidence " << gaze.minConfidence << ", "
              << result.skippedBeforeStart << " before the trial start)\n";
  } else {
    throw UsageError("unknown --format '" + format + "' (see --help)");
  }
  return 0;
}

const CommandRegistration kRegistration{
    {"import", "read ELAN .eaf / BORIS / CSV annotations, CSV events or Pupil gaze into a trial", importCommand}};

}  // namespace
}  // namespace eiha::cli
