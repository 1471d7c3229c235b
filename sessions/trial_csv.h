#pragma once

#include <cstdint>
#include <string>

#include "sessions/database.h"
#include "sessions/interchange.h"

namespace eiha::sessions {

/// CSV exports of one trial (frames, events, annotations, experiences) and the
/// imports that read them back (annotations, events). Every export is written
/// atomically; every import validates the whole file first and then inserts in
/// one transaction, so a bad file imports nothing. Database's thread only.
class TrialCsv {
 public:
  explicit TrialCsv(Database& db) : db_(db) {}

  /// step, t_ms, action, reward, attention, hide_score, drum_score, experience_id,
  /// then one column per layout variable (its name) with the raw value. Returns the row count.
  int64_t exportFrames(int64_t trialId, const std::string& path);
  /// t_ms, kind, value, detail (JSON text).
  int64_t exportEvents(int64_t trialId, const std::string& path);
  /// id, coder, tier, label, start_ms, end_ms, source, created_at, modified_at, comment.
  int64_t exportAnnotations(int64_t trialId, const std::string& path);
  /// id, created_step, value, value_step, mass, merged_into, merged_at_step,
  /// forgotten_at_step, then count_<action> for the 11 actions.
  int64_t exportExperiences(int64_t trialId, const std::string& path);

  /// Imports annotations (needs label, start_ms, end_ms; tier optional, else the
  /// label; coder optional, else options.coder; comment optional); they get source
  /// 'imported'. The GUI's entry point for Trial > Import annotations (CSV): errors
  /// are ImportError naming the file and line, a file imported before is refused
  /// with DuplicateImportError unless options.replace; nothing is imported on an error.
  ImportResult importAnnotations(int64_t trialId, const std::string& path, const ImportOptions& options = {});
  /// Imports events (t_ms, kind; value and detail optional). Returns how many.
  int64_t importEvents(int64_t trialId, const std::string& path);

 private:
  Database& db_;
};

}  // namespace eiha::sessions
