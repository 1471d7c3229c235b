#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "core/agent.h"
#include "core/sensor_layout.h"
#include "core/trial_event.h"
#include "sessions/database.h"
#include "sessions/records.h"
#include "sessions/video_file_writer.h"

namespace eiha::sessions {

/// Records one trial into a study database on its own thread ("eiha-recorder").
///
/// The trial's thread hands over per-step agent snapshots, events and camera
/// frames (copied into a queue, never blocking on the database); the recorder
/// thread writes them in one transaction at least every flushInterval (0.5 s),
/// so a crash loses at most the last batch. While recording, the trial's status
/// is `running` and the recorder holds a liveness lock (RecorderLock); if the
/// process dies, the next open of the database marks the trial `interrupted`.
///
/// When a write fails (disk full, I/O error) recording stops cleanly: the batch
/// is rolled back, everything committed before stays valid, the trial is marked
/// interrupted with the reason if the database still accepts that, failure()
/// returns the message and onFailure is called (on the recorder thread); later
/// input is dropped.
///
/// Memory is bounded by dropping camera frames, never the sensorimotor record:
/// when the database or the video encoder cannot keep up (a trial at full speed
/// with rendering), frames beyond Options::maxPendingVideoFrames are dropped,
/// counted (Stats::videoFramesDropped), logged, and recorded as one event
/// `video_frames_dropped` per run of drops (value = frames dropped; detail
/// {"frames":N,"from_ms":T0,"to_ms":T1}) so the gap in the video is documented.
///
/// Thread affinity: every public method is thread safe; startTrial and flush
/// block until the recorder thread has done the work, the others only queue.
class Recorder {
 public:
  struct Options {
    StoreOptions store;
    std::chrono::milliseconds flushInterval{500};
    /// Back-pressure: camera frames handed over but not yet written (queued or in the
    /// batch being encoded) are at most this many; a frame beyond it is dropped at once
    /// (the trial's thread never waits). 60 frames of 640x480 are ~55 MB. Agent steps
    /// and events are never dropped.
    size_t maxPendingVideoFrames = 60;
    /// What a camera frame beyond maxPendingVideoFrames does: dropped (a live trial,
    /// whose control loop must never wait), or waits until the writer has caught up
    /// (an offline simulation with no real-time clock: nothing dropped, the trial slows).
    enum class VideoBackPressure { DropFrames, WaitForWriter };
    VideoBackPressure videoBackPressure = VideoBackPressure::DropFrames;
    /// Called once, on the recorder thread, when recording stops because of an error.
    std::function<void(const std::string& message)> onFailure;
  };

  /// Counts of what has been committed.
  struct Stats {
    int64_t frames = 0, neighbours = 0, events = 0, videoFrames = 0, transactions = 0;
    int64_t videoFramesDropped = 0;  ///< camera frames refused by the back-pressure (never written)
  };

  /// Opens (creating or upgrading, with crash recovery) the database on the
  /// recorder thread; throws std::runtime_error with the open result's message.
  explicit Recorder(std::string databasePath, Options options);
  explicit Recorder(std::string databasePath) : Recorder(std::move(databasePath), Options{}) {}
  /// Writes everything queued, then stops. A trial started but not ended is
  /// marked interrupted ("recording stopped before the trial ended").
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Inserts the trial row (status running) and its sensor layout; returns the
  /// trial id. Throws std::runtime_error when the database refuses it. Once per Recorder.
  int64_t startTrial(const TrialStart& start, const core::SensorLayout& layout);
  /// One agent step: frame, neighbour list, experience changes.
  void step(const core::AgentSnapshot& snapshot);
  void event(const core::TrialEvent& event);
  /// A camera frame (kind robot_camera or scene_camera) captured at session time t_ms.
  void videoFrame(const std::string& kind, int64_t t_ms, VideoImage image);
  /// The final state of live experiences (values, masses, action counts at `rows[i].valueStep`).
  void finalExperiences(std::vector<ExperienceRow> rows);
  /// Ends the trial (status, outcome, ended_at); written with the last batch.
  void endTrial(const TrialFinish& finish);

  /// Blocks until everything queued so far is committed (or timeout); false on failure or timeout.
  bool flush(std::chrono::milliseconds timeout = std::chrono::seconds(60));

  std::optional<int64_t> trialId() const;
  std::optional<std::string> failure() const;
  Stats stats() const;
  const std::string& databasePath() const { return path_; }

 private:
  struct StepItem {
    core::AgentSnapshot snapshot;
  };
  struct EventItem {
    core::TrialEvent event;
  };
  struct VideoItem {
    std::string kind;
    int64_t t_ms;
    VideoImage image;
  };
  struct ExperiencesItem {
    std::vector<ExperienceRow> rows;
  };
  struct EndItem {
    TrialFinish finish;
  };
  using Item = std::variant<StepItem, EventItem, VideoItem, ExperiencesItem, EndItem>;

  struct Worker;
  void run();
  void enqueue(Item item);
  /// Queues the event of the drop run in progress, if any (mutex_ held).
  void closeDropRunLocked();

  const std::string path_;
  const Options options_;

  mutable std::mutex mutex_;      // guards everything below
  std::condition_variable wake_;  // recorder thread waits on it
  std::condition_variable done_;  // flush() and startTrial() wait on it
  std::deque<Item> queue_;
  bool stopping_ = false;
  uint64_t enqueued_ = 0;   // items queued so far
  uint64_t committed_ = 0;  // items processed so far (committed or dropped)
  bool flushRequested_ = false;
  std::optional<TrialStart> pendingStart_;
  core::SensorLayout pendingLayout_;
  std::optional<int64_t> trialId_;
  std::optional<std::string> startError_;
  bool opened_ = false;
  std::optional<std::string> openError_;
  std::optional<std::string> failure_;
  Stats stats_;
  bool videoWaiting_ = false;  // a producer waits for room (VideoBackPressure::WaitForWriter)
  size_t pendingVideo_ = 0;  // video frames queued or in the batch being written
  /// Camera frames dropped since the last one accepted (written as one event when the run ends).
  struct DropRun {
    int64_t frames = 0, from_ms = 0, to_ms = 0;
  } dropRun_;

  std::thread thread_;
};

}  // namespace eiha::sessions
