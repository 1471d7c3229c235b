#pragma once

#include <cstdint>
#include <string>

#include "sessions/database.h"
#include "sessions/interchange.h"

namespace eiha::sessions {

/// Writes a BORIS project (.boris, JSON, project_format_version 7.0) with the
/// trial as one observation, ready to code in BORIS. The GUI's entry point for
/// Trial > Export (BORIS).
///  - Media: the trial's recorded and linked videos, one per player (up to 8), by
///    their path relative to the project's folder (BORIS resolves a relative media
///    path against the project file's folder, so the project opens with its
///    videos wherever the study folder is moved); with ExportOptions::withMedia
///    copied beside the project and named by file name. A path is absolute only
///    where no relative one exists (another drive). media_info gives each video's
///    length and frame rate: recorded ones from their frame lists, external ones
///    read from the file (OpenCV); an unreadable one gets length 0 and 10 frames/s
///    and a warning. "time offset" is the first video's trial time at its time 0,
///    so BORIS shows trial times; the other players' "offset" is their start
///    relative to player 1.
///    A trial without video becomes a LIVE observation (BORIS refuses a MEDIA
///    observation without media).
///  - Ethogram: the study's coding scheme (key, colour, state / point), then the
///    labels of coded events not in it, then the log's codes.
///  - Events: the robot's actions (state events of subject "robot", actionRuns),
///    the partner's face hidden intervals (state event "face-hidden") and beats
///    (point events) of subject "partner", and every coded event: subject = its
///    coder, behaviour = its label, comment = its comment; a point event once, a
///    state event as its start and stop. Times in s on the trial clock;
///    frame_index from the first video's media_frame times (an external first
///    video: from its frame rate and offset).
/// Database's thread only.
class BorisExport {
 public:
  explicit BorisExport(Database& db) : db_(db) {}
  /// result.written = coded events written (log events not counted); progress counts them.
  /// Throws std::runtime_error naming the file.
  ExportResult exportTrial(int64_t trialId, const std::string& path, const ExportOptions& options = {});

  static constexpr const char* kRobotSubject = "robot";
  static constexpr const char* kPartnerSubject = "partner";

 private:
  Database& db_;
};

}  // namespace eiha::sessions
