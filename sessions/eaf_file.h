#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sessions/database.h"
#include "sessions/interchange.h"
#include "sessions/records.h"

namespace eiha::sessions {

/// ELAN annotation files (.eaf, EAF 3.0) of a trial. exportTrial and importInto
/// are the GUI's entry points for Trial > Export (EAF) and Trial > Import annotations (EAF).
///
/// Export writes, on the trial clock (ms since trial start):
///  - tier "robot actions": one annotation per run of the executing action (actionRuns);
///  - tier "partner face hidden": face_lost .. face_found events;
///  - tier "beats": beat events, each lasting one video frame (or one 10 Hz step);
///  these three use linguistic type "eiha-log" and are not read back on import;
///  - one tier per (label group = annotation tier, coder): TIER_ID "tier@coder"
///    (ANNOTATOR = coder), linguistic type "default-lt"; a tier of point events only
///    has type "eiha-point" (each one video frame long, read back as instants);
///    proposed turns go to "tier@coder [proposed]" with type "eiha-proposed";
///    comments go to a child tier "tier@coder comments" (type "eiha-comment",
///    Symbolic_Association: one REF_ANNOTATION per commented annotation), read
///    back as the comments of their parents;
///  - a MEDIA_DESCRIPTOR per recorded or linked video (absolute MEDIA_URL and
///    RELATIVE_MEDIA_URL from the .eaf's folder; with ExportOptions::withMedia the
///    videos are copied beside the .eaf first), TIME_ORIGIN = the media time at
///    trial start (-offset_ms) when the video started before the trial; a video
///    starting after the trial cannot be expressed (its TIME_ORIGIN would be
///    negative): a warning says how to code against it (shift in ELAN, then
///    import with the opposite shift).
/// Import reads every tier that is not "eiha-log" into annotations (coder from
/// ANNOTATOR, source 'imported', or 'proposed' for "eiha-proposed"), after
/// validating the whole file: a malformed file imports nothing and the error
/// (ImportError) names the file, line and element. Database's thread only.
class EafFile {
 public:
  explicit EafFile(Database& db) : db_(db) {}

  /// Writes the trial's EAF file atomically; result.written = coder annotations
  /// written; progress counts them. Throws std::runtime_error naming the file.
  ExportResult exportTrial(int64_t trialId, const std::string& path, const ExportOptions& options = {});

  /// Parses an EAF file into annotations (trialId left 0); throws ImportError
  /// "FILE:LINE: ..." for a file that is not EAF or is malformed.
  static std::vector<AnnotationRow> parse(const std::string& path, bool includeLogTiers = false);

  /// Imports the annotations of an EAF file into a trial in one transaction
  /// (storeImportedAnnotations): a file imported into the trial before is refused
  /// with DuplicateImportError unless options.replace.
  ImportResult importInto(int64_t trialId, const std::string& path, const ImportOptions& options = {});

  static constexpr const char* kLogType = "eiha-log";
  static constexpr const char* kProposedType = "eiha-proposed";
  static constexpr const char* kPointType = "eiha-point";
  static constexpr const char* kCommentType = "eiha-comment";
  static constexpr const char* kDefaultType = "default-lt";

 private:
  Database& db_;
};

}  // namespace eiha::sessions
