#pragma once

#include <string>
#include <vector>

namespace eiha::sessions {

class Database;

/// What merging one input database gave.
struct MergeReport {
  std::string input;
  int copied = 0;   ///< trials copied with everything that belongs to them
  int skipped = 0;  ///< trials already in the output (same identity)
  std::vector<std::string> warnings;  ///< e.g. a media file that was not found (its reference is kept)
};

/// Copies every trial of the study database file `inputPath` into the open database
/// `out` (either back end), with every row that belongs to it: sensor, frame, neighbour,
/// experience, event, media and media_frame (media files beside the input are
/// copied into out's media folder when out is a file, referenced by their
/// absolute path when out is PostgreSQL), video_link (relative paths made to
/// point at the same file), annotation_import and annotation; the
/// study-wide coding_code and coder rows are added when missing. Trial, event,
/// media, annotation and import ids are renumbered; trials keep their input
/// order (by id). A trial whose identity is already in `out` is skipped, so a
/// second merge of the same input adds nothing. Identity: the recorder token
/// (a UUID per recorded trial) when set, otherwise started_at + seed +
/// condition. One transaction per input: a failure leaves `out` as it was.
/// The input is opened read-only in spirit: never migrated, no crash recovery.
/// Throws std::runtime_error naming the input when it is not a study database
/// of the current schema version, or is `out` itself.
MergeReport mergeStudy(Database& out, const std::string& inputPath);

/// The same copy between any two open study databases (SQLite file or
/// PostgreSQL, either direction), e.g. a laptop's study into the lab's server
/// (`eiha copy`). Throws std::runtime_error naming both when `from` is `to`.
MergeReport copyStudy(Database& from, Database& to);
/// copyStudy from a file path or postgresql:// URL, opened as mergeStudy opens its inputs.
MergeReport copyStudy(const std::string& from, Database& to);

}  // namespace eiha::sessions
