#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sessions/database.h"
#include "sessions/records.h"

namespace eiha::sessions {

/// ELAN annotation files (.eaf, EAF 3.0) of a trial.
///
/// Export writes, on the trial clock (ms since trial start):
///  - tier "robot actions": one annotation per run of the executing action (frames);
///  - tier "partner face hidden": face_lost .. face_found events;
///  - tier "beats": beat events, each lasting one video frame (or one 10 Hz step);
///  these three use linguistic type "eiha-log" and are not read back on import;
///  - one tier per (annotation tier, coder): TIER_ID "tier@coder" (ANNOTATOR = coder),
///    linguistic type "default-lt"; proposed turns go to "tier@coder [proposed]"
///    with type "eiha-proposed";
///  - a MEDIA_DESCRIPTOR per recorded video (absolute and relative URL).
/// Import reads every tier that is not "eiha-log" into annotations (coder from
/// ANNOTATOR, source 'imported', or 'proposed' for "eiha-proposed"), after
/// validating the whole file: a malformed file imports nothing and the error
/// names the file, line and element. Database's thread only.
class EafFile {
 public:
  explicit EafFile(Database& db) : db_(db) {}

  /// Writes the trial's EAF file; returns the number of annotations written.
  int64_t exportTrial(int64_t trialId, const std::string& path);

  /// Parses an EAF file into annotations (trialId left 0); throws std::runtime_error
  /// "FILE:LINE: ..." for a file that is not EAF or is malformed.
  static std::vector<AnnotationRow> parse(const std::string& path, bool includeLogTiers = false);

  /// Imports the annotations of an EAF file into a trial in one transaction; returns how many.
  int64_t importInto(int64_t trialId, const std::string& path);

  static constexpr const char* kLogType = "eiha-log";
  static constexpr const char* kProposedType = "eiha-proposed";
  static constexpr const char* kDefaultType = "default-lt";

 private:
  Database& db_;
};

}  // namespace eiha::sessions
