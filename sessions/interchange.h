#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sessions/records.h"

namespace eiha::sessions {

/// Progress of a long export or import: `done` of `total` work items (annotations,
/// events, rows or media bytes, as the function documents), called on the
/// calling thread, at least at the start (0) and at the end (total == done).
using ProgressCallback = std::function<void(int64_t done, int64_t total)>;

/// A file that cannot be imported: the message names the file and, where the
/// format has lines, the line ("FILE:LINE: ..."). Nothing of the file was imported.
class ImportError : public std::runtime_error {
 public:
  ImportError(std::string file, int line, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  ///< 1-based; 0 = not tied to a line

 private:
  std::string file_;
  int line_;
};

/// The file (same path, or the same content under another path) was imported
/// into the trial before; import with ImportOptions::replace to replace what
/// that import brought. Nothing was imported.
class DuplicateImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How to export a trial to ELAN / BORIS.
struct ExportOptions {
  /// Copy the trial's recorded videos (and linked external videos) into the folder
  /// of the exported file and reference them by name there, so the folder can be
  /// moved or sent as a whole; otherwise they are referenced where they are.
  bool withMedia = false;
  ProgressCallback progress;  ///< annotations and events written (then bytes of media copied)
};

/// What an export wrote.
struct ExportResult {
  int64_t written = 0;                  ///< coded events / annotations written
  std::vector<std::string> mediaFiles;  ///< absolute paths of the videos the file references
  std::vector<std::string> warnings;    ///< e.g. a video missing on disk, an offset the format cannot express
};

/// How to import coded events.
struct ImportOptions {
  /// Replace the annotations an earlier import of the same file (same path or
  /// same content) brought into the trial, instead of refusing the import.
  bool replace = false;
  /// Coder of the imported events when the file names none (CSV without a coder
  /// column, ELAN tiers without ANNOTATOR); for BORIS, when set, every event gets it.
  std::string coder;
  /// Added to every imported time (ms), e.g. the trial time of the coded video's time 0.
  int64_t shift_ms = 0;
  ProgressCallback progress;  ///< annotations read, then stored
};

/// What an import did.
struct ImportResult {
  int64_t imported = 0;  ///< annotations added
  int64_t replaced = 0;  ///< annotations of earlier imports of the file removed (with replace)
  int64_t importId = 0;  ///< the annotation_import row recording the file
};

/// A video a trial's export references: a recorded camera or a linked external video.
struct TrialVideo {
  std::string absolutePath;
  std::string kind;       ///< robot_camera, scene_camera, or "external"
  int64_t offset_ms = 0;  ///< trial time (ms) of the video's time 0
  std::optional<double> fps;        ///< recorded: the nominal rate; external: the container's (nullopt when unknown)
  int64_t duration_ms = 0;          ///< recorded: from its frame times; external: frames / fps (0 when unknown)
  std::vector<int64_t> frameTimes;  ///< trial time of each frame (recorded videos only)
  /// Length and rate are the video's own: recorded, from its frame list; external,
  /// OpenCV read the file's frame count and rate. False for a missing or unreadable file.
  bool measured = false;
};

}  // namespace eiha::sessions
