#pragma once

#include <cstdint>
#include <string>

#include "sessions/database.h"

namespace eiha::sessions {

/// Writes a BORIS project (.boris, JSON, project_format_version 7.0) with the
/// trial as one media observation: its recorded video, and as coded events the
/// robot's actions (state events of subject "robot"), the partner's face hidden
/// intervals (state event) and beats (point events) of subject "partner", and
/// every annotation (state event "tier:label" of subject = coder). Times in s on
/// the trial clock; frame_index from the video's media_frame times. BORIS
/// cannot import events coded elsewhere, so this lets a lab continue coding there.
/// Database's thread only.
class BorisExport {
 public:
  explicit BorisExport(Database& db) : db_(db) {}
  /// Returns the number of coded events written.
  int64_t exportTrial(int64_t trialId, const std::string& path);

 private:
  Database& db_;
};

}  // namespace eiha::sessions
