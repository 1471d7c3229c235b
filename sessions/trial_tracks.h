#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sessions/database.h"
#include "sessions/interchange.h"
#include "sessions/records.h"

namespace eiha::sessions {

/// An interval of a logged track (ms since trial start) and its label.
struct TrackInterval {
  int64_t start_ms = 0;
  int64_t end_ms = 0;
  std::string label;

  bool operator==(const TrackInterval&) const = default;
};

/// The robot's executing action in runs: one interval per run of frames with the
/// same action, from the run's first frame to the next run's first frame (the
/// last run ends one 10 Hz step, `step_ms`, after its last frame). Every run lasts
/// at least 1 ms. Used by every export that shows the robot's actions.
std::vector<TrackInterval> actionRuns(const std::vector<FrameRow>& frames, int64_t step_ms = 100);

/// face_lost .. face_found intervals labelled "face hidden"; a face still lost at
/// the end closes at `trialEnd_ms`. Every interval lasts at least 1 ms.
std::vector<TrackInterval> faceHiddenIntervals(const std::vector<EventRow>& events, int64_t trialEnd_ms);

/// The end of the trial's record: one step after the last frame, or the last event.
int64_t recordEnd_ms(const std::vector<FrameRow>& frames, const std::vector<EventRow>& events, int64_t step_ms = 100);

/// The videos of a trial an export references: its recorded cameras (in media id
/// order, offset = the first frame's trial time, length from the frame list) and
/// its linked external videos (frame rate and length read from the file with OpenCV).
std::vector<TrialVideo> trialVideos(Database& db, int64_t trialId);

/// Where an export references a video: its own path, or (withMedia) a copy of it
/// in the folder of the exported file `exportPath`, copied now (a file of that name
/// with the same content is kept; a name another video of this export already
/// took gets a "-2", "-3", ... suffix). Returns the absolute path to reference and
/// appends it to result.mediaFiles; adds a warning when the video is missing.
/// Throws std::runtime_error when a copy fails, or, naming both files, when a
/// different file of that name is in the way (nothing is overwritten).
std::string placeMedia(const TrialVideo& video, const std::string& exportPath, const ExportOptions& options,
                       ExportResult& result);

}  // namespace eiha::sessions
