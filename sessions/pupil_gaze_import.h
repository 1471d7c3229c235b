#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "sessions/database.h"

namespace eiha::sessions {

/// Imports a Pupil Player export (gaze_positions.csv) as `gaze` events:
/// t_ms = (gaze_timestamp - pupilTimeAtTrialStart_s) * 1000 (rounded),
/// value = norm_pos_x, detail {"x", "y" (norm_pos, origin bottom left),
/// "confidence", "world_index", "source": "pupil_player"}. Samples with
/// confidence below minConfidence or before the trial start are skipped.
/// The file is validated completely before anything is inserted.
/// Database's thread only.
class PupilGazeImport {
 public:
  struct Options {
    /// Pupil time (s) at trial t = 0. Absent: taken from the trial's
    /// `pupil_sync` event ({"pupil_time_s": T} at t_ms), else an error.
    std::optional<double> pupilTimeAtTrialStart_s;
    double minConfidence = 0.6;
  };
  struct Result {
    int64_t imported = 0;
    int64_t skippedLowConfidence = 0;
    int64_t skippedBeforeStart = 0;
  };

  explicit PupilGazeImport(Database& db) : db_(db) {}
  Result importInto(int64_t trialId, const std::string& path, const Options& options);

 private:
  Database& db_;
};

}  // namespace eiha::sessions
