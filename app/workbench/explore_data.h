#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <QString>

#include "app/workbench/trial_event_view.h"
#include "sessions/records.h"

namespace eiha::app {

/// A recorded trial read back from the store for the Explore mode, with
/// every experience placed on the map (the same projection as live, from the
/// windows rebuilt out of the recorded quantised frames). Plain data.
struct ExploreData {
  sessions::TrialRow trial;
  std::vector<sessions::FrameRow> frames;  ///< in step order
  std::vector<sessions::EventRow> events;
  std::vector<sessions::ExperienceRow> experiences;
  std::map<int64_t, std::vector<sessions::NeighbourRow>> neighboursByStep;
  /// Value and mass observations of each experience over time (from the neighbour lists), step order.
  struct Observation {
    int64_t step;
    double value;
    int64_t mass;
  };
  std::unordered_map<int64_t, std::vector<Observation>> observations;
  std::unordered_map<int64_t, std::pair<double, double>> positions;  ///< map position per experience id
  /// The events as view blocks (the mapping shared with the live views and Code mode).
  TrialEventBlocks blocks;
  /// The robot turns and learned markers of the paper's criterion on the log (empty when it cannot be read).
  std::vector<widgets::ActionTimeline::Turn> turns;
  std::vector<widgets::ActionTimeline::LearnedMarker> learned;
  QString robotVideoPath;                     ///< absolute path, empty when no video was recorded
  std::vector<int64_t> robotVideoFrameTimes;  ///< t_ms of each video frame, by index

  /// Index of the last frame at or before t_ms (0 when before the first).
  size_t frameIndexAt(int64_t t_ms) const;
  /// Index of the last video frame at or before t_ms, or nullopt without video.
  std::optional<size_t> videoFrameAt(int64_t t_ms) const;
  double duration_s() const { return frames.empty() ? 0.0 : frames.back().t_ms / 1000.0; }
};

/// Reads a trial (throws std::runtime_error naming the database or trial) and
/// projects its experiences. `progress` (0..100) is called from the calling
/// thread. Opens its own connection, so it may run on any thread.
std::shared_ptr<ExploreData> loadExploreData(const std::string& databasePath, int64_t trialId,
                                             const std::function<void(int)>& progress = {});

}  // namespace eiha::app
