#pragma once

#include <cstdint>
#include <string>

#include "sessions/coding_dao.h"

namespace eiha::app {

/// Links the video file at `path` to the trial (the Code mode's external video):
/// checks that OpenCV can open it and that it has frames, then stores the link
/// (absolute path, offset_ms = trial time of the video's time 0, label), replacing
/// the trial's first link if it has one. Nothing is stored when the file cannot
/// be read. Throws std::runtime_error naming the file (or, from the store, the
/// trial). The store's thread.
sessions::VideoLink linkTrialVideo(sessions::CodingDao& store, int64_t trialId, const std::string& path,
                                   int64_t offset_ms, const std::string& label = {});

}  // namespace eiha::app
