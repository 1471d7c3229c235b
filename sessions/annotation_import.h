#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sessions/database.h"
#include "sessions/interchange.h"

namespace eiha::sessions {

/// The `annotation_import` table: which file (absolute path, SHA-256 of its
/// content) was imported into which trial, so that importing it again is refused
/// or, on request, replaces what the earlier import brought. Used inside the
/// importer's write transaction. Connection's thread only.
class AnnotationImportLedger {
 public:
  explicit AnnotationImportLedger(Database& db) : db_(db) {}

  /// Hex SHA-256 of a file's bytes; throws std::runtime_error naming the file.
  static std::string contentHash(const std::string& path);

  /// Records the import of `path` into the trial and returns its id. When an
  /// earlier import into the trial had the same absolute path or the same content:
  /// without options.replace throws DuplicateImportError naming the file, the
  /// earlier import's date and annotation count; with it deletes that import and
  /// its annotations, adding their number to `replaced`.
  int64_t begin(int64_t trialId, const std::string& format, const std::string& path, const ImportOptions& options,
                int64_t& replaced);
  /// Stores how many annotations the import added.
  void finish(int64_t importId, int64_t annotations);

 private:
  Database& db_;
};

/// Stores the annotations parsed from `path` in one write transaction: checks the
/// trial exists, records the import (AnnotationImportLedger::begin: a duplicate is
/// refused or replaced), applies options.shift_ms and options.coder (to rows
/// without a coder), marks each row with the import and source 'imported' (or
/// keeps 'proposed'), reports progress per row. Nothing is stored on an error.
ImportResult storeImportedAnnotations(Database& db, int64_t trialId, const std::string& format, const std::string& path,
                                      std::vector<AnnotationRow> rows, const ImportOptions& options);

}  // namespace eiha::sessions
