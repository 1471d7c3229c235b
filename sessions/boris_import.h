#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sessions/database.h"
#include "sessions/interchange.h"
#include "sessions/records.h"

namespace eiha::sessions {

/// Reads the coded events of a BORIS project (.boris, JSON) into a trial as a
/// coder's track (BORIS cannot export its events to other tools' projects, and
/// cannot import foreign ones). The GUI's entry point for Trial > Import
/// annotations (BORIS).
///
/// The observation: the project's only one, or the one named `observation`.
/// Events [time_s, subject, code, modifier, comment, ...] become annotations:
/// label (and tier) = behaviour code; a "Point event" (per behaviors_conf) an
/// instant; a "State event" from one event of (subject, code) to the next;
/// comment = the start event's comment; coder = ImportOptions::coder when set,
/// else the subject. Times: BORIS's event times (media time + the observation's
/// time offset) in ms, plus ImportOptions::shift_ms. In projects the workbench
/// exported, the log's events (subjects "robot" and "partner") are skipped.
/// Errors (ImportError) name the file and the line (JSON syntax) or the event.
class BorisImport {
 public:
  explicit BorisImport(Database& db) : db_(db) {}

  /// Parses the project's events (trialId left 0). Throws ImportError.
  static std::vector<AnnotationRow> parse(const std::string& path, const std::string& observation = "");

  /// Imports them in one transaction (storeImportedAnnotations): a file imported
  /// into the trial before is refused with DuplicateImportError unless options.replace.
  ImportResult importInto(int64_t trialId, const std::string& path, const ImportOptions& options = {},
                          const std::string& observation = "");

 private:
  Database& db_;
};

}  // namespace eiha::sessions
