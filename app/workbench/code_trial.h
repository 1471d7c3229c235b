#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <QString>

#include "core/analysis/proposed_turns.h"
#include "core/trial_event.h"
#include "sessions/coding_dao.h"
#include "sessions/records.h"

namespace eiha::app {

/// A recorded trial as the Code mode reads it: its row, its logged events,
/// the scores of every step, its recorded videos with the capture time of
/// every frame, its linked external videos and the turns proposed from its
/// log. Plain data.
struct CodeTrial {
  /// One recorded video of the trial.
  struct Video {
    std::string kind;                    ///< robot_camera, scene_camera
    QString path;                        ///< absolute
    std::vector<int64_t> frameTimes_ms;  ///< media_frame: session time of each frame, by index
  };
  /// One step's scores (0..1), for the score curves.
  struct Scores {
    int64_t t_ms;
    double attention, hide, drum;
  };

  std::string databasePath;
  sessions::TrialRow trial;
  std::vector<core::TrialEvent> events;
  std::vector<Scores> scores;
  std::vector<Video> videos;
  std::vector<sessions::VideoLink> links;
  std::vector<core::ProposedTurn> proposals;
  QString proposalError;    ///< why no turns could be proposed (an unreadable log), empty if fine
  int64_t duration_ms = 0;  ///< the last frame, event or video frame

  const Video* video(const std::string& kind) const;
};

/// Reads a trial for coding (any status, also an interrupted one); throws
/// std::runtime_error naming the database or the trial.
CodeTrial loadCodeTrial(const std::string& databasePath, int64_t trialId);

}  // namespace eiha::app
