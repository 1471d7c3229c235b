#include "sessions/recorder.h"

#include <pthread.h>
#include <sys/stat.h>

#include <QDir>
#include <QFileInfo>
#include <QUuid>
#include <algorithm>
#include <map>
#include <stdexcept>

#include "core/action_repertoire.h"
#include "sessions/event_dao.h"
#include "sessions/experience_dao.h"
#include "sessions/frame_dao.h"
#include "sessions/logging.h"
#include "sessions/media_dao.h"
#include "sessions/recorder_lock.h"
#include "sessions/sensor_dao.h"
#include "sessions/sql_util.h"
#include "sessions/trial_dao.h"

namespace eiha::sessions {

namespace {
/// Mass of an experience: the sum of its action counts.
int64_t countSum(const std::array<uint32_t, core::kActionCount>& counts) {
  int64_t m = 0;
  for (uint32_t c : counts) m += c;
  return m;
}
}  // namespace

/// State owned by the recorder thread.
struct Recorder::Worker {
  Database db;
  std::unique_ptr<TrialDao> trials;
  std::unique_ptr<FrameDao> frames;
  std::unique_ptr<ExperienceDao> experiences;
  std::unique_ptr<EventDao> events;
  std::unique_ptr<MediaDao> media;
  std::unique_ptr<RecorderLock> lock;
  int64_t trialId = 0;
  bool ended = false;

  /// One recorded camera stream.
  struct VideoTrack {
    VideoFileWriter writer;
    std::string kind;
    std::string path;  // absolute
    double nominalFps = 0;
    int width = 0, height = 0;
    int64_t mediaId = 0;
    int64_t nextIndex = 0;
    std::optional<VideoItem> first;  // held until the second frame gives the frame interval
  };
  std::map<std::string, std::unique_ptr<VideoTrack>> tracks;
  struct PendingMediaFrame {
    VideoTrack* track;
    int64_t index, t_ms;
  };
};

Recorder::Recorder(std::string databasePath, Options options)
    : path_(std::move(databasePath)), options_(std::move(options)) {
  thread_ = std::thread([this] { run(); });
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return opened_ || openError_.has_value(); });
  if (openError_) {
    lock.unlock();
    thread_.join();
    throw std::runtime_error(*openError_);
  }
}

Recorder::~Recorder() {
  {
    std::lock_guard lock(mutex_);
    if (!stopping_) closeDropRunLocked();
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

int64_t Recorder::startTrial(const TrialStart& start, const core::SensorLayout& layout) {
  std::unique_lock lock(mutex_);
  if (trialId_ || pendingStart_) throw std::logic_error("Recorder::startTrial called twice");
  if (failure_) throw std::runtime_error(*failure_);
  pendingStart_ = start;
  pendingLayout_ = layout;
  wake_.notify_all();
  done_.wait(lock, [this] { return trialId_.has_value() || startError_.has_value(); });
  if (startError_) throw std::runtime_error(*startError_);
  return *trialId_;
}

void Recorder::enqueue(Item item) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    queue_.push_back(std::move(item));
    ++enqueued_;
  }
}

void Recorder::closeDropRunLocked() {
  if (dropRun_.frames == 0) return;
  const std::string detail = "{\"frames\":" + std::to_string(dropRun_.frames) +
                             ",\"from_ms\":" + std::to_string(dropRun_.from_ms) +
                             ",\"to_ms\":" + std::to_string(dropRun_.to_ms) + "}";
  qCWarning(lc_sessions).noquote() << "recording into" << QString::fromStdString(path_) << "dropped"
                                   << dropRun_.frames << "camera frames from" << dropRun_.from_ms << "to"
                                   << dropRun_.to_ms << "ms: the video encoder could not keep up";
  queue_.push_back(EventItem{{dropRun_.from_ms, "video_frames_dropped", static_cast<double>(dropRun_.frames), detail}});
  ++enqueued_;
  dropRun_ = DropRun{};
}

void Recorder::step(const core::AgentSnapshot& snapshot) { enqueue(StepItem{snapshot}); }
void Recorder::event(const core::TrialEvent& event) { enqueue(EventItem{event}); }
void Recorder::videoFrame(const std::string& kind, int64_t t_ms, VideoImage image) {
  std::unique_lock lock(mutex_);
  if (stopping_) return;
  if (pendingVideo_ >= options_.maxPendingVideoFrames &&
      options_.videoBackPressure == Options::VideoBackPressure::WaitForWriter) {
    videoWaiting_ = true;
    wake_.notify_all();
    done_.wait(lock, [&] { return pendingVideo_ < options_.maxPendingVideoFrames || stopping_ || failure_; });
    videoWaiting_ = false;
    if (stopping_) return;
  }
  if (pendingVideo_ >= options_.maxPendingVideoFrames) {
    // Back-pressure without waiting: this frame is dropped and the run of drops noted.
    if (dropRun_.frames == 0) dropRun_.from_ms = t_ms;
    dropRun_.to_ms = t_ms;
    ++dropRun_.frames;
    ++stats_.videoFramesDropped;
    return;
  }
  closeDropRunLocked();
  queue_.push_back(VideoItem{kind, t_ms, std::move(image)});
  ++enqueued_;
  ++pendingVideo_;
}
void Recorder::finalExperiences(std::vector<ExperienceRow> rows) { enqueue(ExperiencesItem{std::move(rows)}); }
void Recorder::endTrial(const TrialFinish& finish) {
  {
    std::lock_guard lock(mutex_);
    if (!stopping_) closeDropRunLocked();  // the drops before the end are recorded with the trial
  }
  enqueue(EndItem{finish});
  wake_.notify_all();
}

bool Recorder::flush(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  const uint64_t target = enqueued_;
  flushRequested_ = true;
  wake_.notify_all();
  const bool reached = done_.wait_for(lock, timeout, [&] { return committed_ >= target || failure_.has_value(); });
  return reached && !failure_;
}

std::optional<int64_t> Recorder::trialId() const {
  std::lock_guard lock(mutex_);
  return trialId_;
}

std::optional<std::string> Recorder::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

Recorder::Stats Recorder::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void Recorder::run() {
  pthread_setname_np(pthread_self(), "eiha-recorder");
  Worker w;
  try {
    w.db.openOrThrow(path_, options_.store);
    w.trials = std::make_unique<TrialDao>(w.db.connection());
    w.frames = std::make_unique<FrameDao>(w.db.connection());
    w.experiences = std::make_unique<ExperienceDao>(w.db.connection());
    w.events = std::make_unique<EventDao>(w.db.connection());
    w.media = std::make_unique<MediaDao>(w.db.connection());
  } catch (const std::exception& error) {
    std::lock_guard lock(mutex_);
    openError_ = error.what();
    done_.notify_all();
    return;
  }
  {
    std::lock_guard lock(mutex_);
    opened_ = true;
  }
  done_.notify_all();

  bool failed = false;
  auto fail = [&](const std::string& message) {
    failed = true;
    qCCritical(lc_sessions).noquote() << "recording into" << QString::fromStdString(path_)
                                      << "stopped:" << QString::fromStdString(message);
    if (w.trialId != 0) {
      try {
        WriteTransaction transaction(w.db.connection());
        w.trials->markFailed(w.trialId, message);
        transaction.commit();
      } catch (const std::exception&) {
        // The database refuses even this (disk full): the next open marks the trial interrupted.
      }
    }
    for (auto& [kind, track] : w.tracks) track->writer.close();
    if (w.lock) w.lock->release();
    {
      std::lock_guard lock(mutex_);
      failure_ = message;
    }
    done_.notify_all();
    if (options_.onFailure) options_.onFailure(message);
  };

  auto writeBatch = [&](std::deque<Item>& batch) {
    // Video first, outside the transaction (encoding must not hold the write lock).
    std::vector<Worker::PendingMediaFrame> mediaFrames;
    std::vector<Worker::VideoTrack*> newTracks;
    std::vector<Worker::VideoTrack*> openedTracks;
    Stats added;
    auto openTrack = [&](Worker::VideoTrack& track, const VideoItem& first, double fps) {
      track.writer.open(track.path, first.image.width, first.image.height, fps);
      track.nominalFps = fps;
      track.width = first.image.width;
      track.height = first.image.height;
      openedTracks.push_back(&track);
      track.writer.write(first.image);
      mediaFrames.push_back({&track, track.nextIndex++, first.t_ms});
      ++added.videoFrames;
    };
    for (Item& item : batch) {
      auto* video = std::get_if<VideoItem>(&item);
      if (!video) continue;
      auto& slot = w.tracks[video->kind];
      if (!slot) {
        if (video->kind != "robot_camera" && video->kind != "scene_camera")
          throw std::runtime_error("unknown camera kind '" + video->kind + "'");
        slot = std::make_unique<Worker::VideoTrack>();
        slot->kind = video->kind;
        const std::string dir = w.db.mediaDirectory();
        if (w.db.backend() == StoreBackend::Sqlite)
          ::mkdir(dir.c_str(), 0700);
        else if (!QDir().mkpath(QString::fromStdString(dir)) || ::chmod(dir.c_str(), 0700) != 0)
          throw std::runtime_error("cannot create the media folder " + dir);
        slot->path = dir + "/trial-" + std::to_string(w.trialId) + "-" + video->kind + VideoFileWriter::kExtension;
        newTracks.push_back(slot.get());
      }
      Worker::VideoTrack& track = *slot;
      if (!track.writer.isOpen() && !track.first) {
        track.first = std::move(*video);
        continue;
      }
      if (!track.writer.isOpen()) {
        const int64_t interval = std::max<int64_t>(1, video->t_ms - track.first->t_ms);
        openTrack(track, *track.first, std::clamp(1000.0 / interval, 1.0, 120.0));
        track.first.reset();
      }
      track.writer.write(video->image);
      mediaFrames.push_back({&track, track.nextIndex++, video->t_ms});
      ++added.videoFrames;
    }
    const bool ending =
        std::any_of(batch.begin(), batch.end(), [](const Item& i) { return std::holds_alternative<EndItem>(i); });
    if (ending) {
      for (auto& [kind, track] : w.tracks) {
        if (track->first) {  // a single frame: any rate will do
          openTrack(*track, *track->first, 10.0);
          track->first.reset();
        }
      }
    }

    WriteTransaction transaction(w.db.connection());
    for (Worker::VideoTrack* track : newTracks) {
      MediaRow row;
      row.trialId = w.trialId;
      row.kind = track->kind;
      row.path = QFileInfo(QString::fromStdString(track->path)).absoluteFilePath().toStdString();
      // Stored relative to the database file's folder so the study folder can move
      // (absolute on PostgreSQL, which has no folder).
      const std::string base = w.db.folder() + "/";
      if (base != "/" && row.path.rfind(base, 0) == 0) row.path = row.path.substr(base.size());
      row.mimeType = VideoFileWriter::kMimeType;
      track->mediaId = w.media->insert(row);
    }
    for (Worker::VideoTrack* track : openedTracks)
      w.media->setGeometry(track->mediaId, track->width, track->height, track->nominalFps);
    for (const auto& f : mediaFrames) w.media->insertFrame(f.track->mediaId, f.index, f.t_ms);

    std::optional<TrialFinish> finish;
    for (Item& item : batch) {
      if (auto* s = std::get_if<StepItem>(&item)) {
        const core::AgentSnapshot& snap = s->snapshot;
        FrameRow frame;
        frame.step = snap.step;
        frame.t_ms = snap.t_ms;
        frame.raw.assign(snap.raw.begin(), snap.raw.end());
        frame.quantised = snap.quantised;
        frame.action = std::string(core::ActionRepertoire::name(snap.executing));
        frame.reward = snap.reward;
        frame.attention = snap.attention;
        frame.hideScore = snap.hideScore;
        frame.drumScore = snap.drumScore;
        frame.experienceId = snap.created;
        frame.currentExperienceId = snap.current;
        if (snap.chosen) frame.chosenAction = std::string(core::ActionRepertoire::name(*snap.chosen));
        frame.temperature = snap.temperature;
        w.frames->insert(w.trialId, frame);
        ++added.frames;
        for (const core::ExperienceChange& change : snap.changes) {
          switch (change.kind) {
            case core::ExperienceChange::Kind::Created:
              w.experiences->insertCreated(w.trialId, change.id, change.step, snap.reward);
              break;
            case core::ExperienceChange::Kind::Merged: {
              w.experiences->updateState(w.trialId, change.id, change.value, countSum(change.actionCounts),
                                         change.actionCounts, change.step);
              w.experiences->updateState(w.trialId, change.into, change.intoValue, countSum(change.intoActionCounts),
                                         change.intoActionCounts, change.step);
              w.experiences->markMerged(w.trialId, change.id, change.into, change.step);
              break;
            }
            case core::ExperienceChange::Kind::Forgotten: {
              w.experiences->updateState(w.trialId, change.id, change.value, countSum(change.actionCounts),
                                         change.actionCounts, change.step);
              w.experiences->markForgotten(w.trialId, change.id, change.step);
              break;
            }
          }
        }
        if (snap.created) w.experiences->insertCreated(w.trialId, *snap.created, snap.step, snap.reward);
        int rank = 0;
        for (const core::Neighbour& n : snap.neighbours) {
          w.frames->insertNeighbour(w.trialId,
                                    {snap.step, rank++, n.id, n.distance, n.value, static_cast<int64_t>(n.mass)});
          w.experiences->updateState(w.trialId, n.id, n.value, static_cast<int64_t>(n.mass), n.actionCounts, snap.step);
          ++added.neighbours;
        }
      } else if (auto* e = std::get_if<EventItem>(&item)) {
        w.events->insert(w.trialId, e->event.t_ms, e->event.kind, e->event.value, e->event.detail);
        ++added.events;
      } else if (auto* x = std::get_if<ExperiencesItem>(&item)) {
        for (const ExperienceRow& row : x->rows) {
          w.experiences->insertCreated(w.trialId, row.id, row.createdStep, row.value);
          w.experiences->updateState(w.trialId, row.id, row.value, row.mass, row.actionCounts, row.valueStep);
        }
      } else if (auto* end = std::get_if<EndItem>(&item)) {
        finish = end->finish;
      }
    }
    if (finish) w.trials->finish(w.trialId, *finish);
    transaction.commit();
    if (finish) {
      for (auto& [kind, track] : w.tracks) track->writer.close();
      w.ended = true;
      if (w.lock) w.lock->release();
    }
    std::lock_guard lock(mutex_);
    stats_.frames += added.frames;
    stats_.neighbours += added.neighbours;
    stats_.events += added.events;
    stats_.videoFrames += added.videoFrames;
    ++stats_.transactions;
  };

  auto lastCommit = std::chrono::steady_clock::now();
  while (true) {
    std::deque<Item> batch;
    std::optional<TrialStart> start;
    core::SensorLayout layout;
    bool stopping = false;
    uint64_t target = 0;
    {
      std::unique_lock lock(mutex_);
      const auto deadline = lastCommit + options_.flushInterval;
      wake_.wait_until(lock, deadline, [&] {
        const bool ending = !queue_.empty() && std::holds_alternative<EndItem>(queue_.back());
        return stopping_ || flushRequested_ || videoWaiting_ || pendingStart_.has_value() || ending;
      });
      if (pendingStart_) {
        start = std::move(pendingStart_);
        pendingStart_.reset();
        layout = pendingLayout_;
      }
      if (!start) {
        batch.swap(queue_);
        target = enqueued_;
        flushRequested_ = false;
      }
      stopping = stopping_;
    }
    if (start) {
      try {
        const std::string token = QUuid::createUuid().toString(QUuid::WithoutBraces).toStdString();
        w.lock = w.db.lockRecording(token);
        WriteTransaction transaction(w.db.connection());
        const int64_t id = w.trials->insert(*start, token);
        SensorDao(w.db.connection()).insertLayout(id, layout);
        transaction.commit();
        w.trialId = id;
        std::lock_guard lock(mutex_);
        trialId_ = id;
      } catch (const std::exception& error) {
        w.lock.reset();
        std::lock_guard lock(mutex_);
        startError_ = std::string("cannot start recording into ") + path_ + ": " + error.what();
      }
      done_.notify_all();
      continue;
    }
    if (!batch.empty() && !failed) {
      if (w.trialId == 0) {
        fail("recorder received trial data before startTrial");
      } else if (w.ended) {
        qCWarning(lc_sessions) << "recorder dropped" << batch.size() << "items after the trial ended";
      } else {
        try {
          writeBatch(batch);
        } catch (const std::exception& error) {
          fail(std::string(error.what()));
        }
      }
    }
    lastCommit = std::chrono::steady_clock::now();
    const auto videoInBatch = static_cast<size_t>(std::count_if(
        batch.begin(), batch.end(), [](const Item& i) { return std::holds_alternative<VideoItem>(i); }));
    {
      std::lock_guard lock(mutex_);
      committed_ = std::max(committed_, target);
      pendingVideo_ -= std::min(pendingVideo_, videoInBatch);  // written (or dropped after a failure): memory freed
    }
    done_.notify_all();
    if (stopping) {
      std::lock_guard lock(mutex_);
      if (queue_.empty()) break;
    }
  }
  if (w.trialId != 0 && !w.ended && !failed) {
    try {
      WriteTransaction transaction(w.db.connection());
      w.trials->markFailed(w.trialId, "recording stopped before the trial ended");
      transaction.commit();
    } catch (const std::exception& error) {
      qCWarning(lc_sessions) << "cannot mark the trial interrupted:" << error.what();
    }
  }
  for (auto& [kind, track] : w.tracks) track->writer.close();
}

}  // namespace eiha::sessions
