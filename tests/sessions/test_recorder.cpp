// The Recorder: what it writes per step (frames, neighbours, experiences,
// events, video), batching, the trial's status over its life, and the faults:
// disk full (size quota and a real tiny filesystem), concurrent recorders, and
// crash recovery that must not touch a trial another recorder is still writing;
// on SQLite files and on a real PostgreSQL server.

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <QProcess>
#include <QSqlQuery>
#include <QTest>
#include <cmath>
#include <thread>

#include "sessions/database.h"
#include "sessions/event_dao.h"
#include "sessions/experience_dao.h"
#include "sessions/frame_dao.h"
#include "sessions/media_dao.h"
#include "sessions/recorder.h"
#include "sessions/recorder_lock.h"
#include "sessions/sensor_dao.h"
#include "sessions/trial_dao.h"
#include "tests/sessions/support_store.h"
#include "tests/sessions/support_synthetic.h"

using namespace eiha::sessions;
using eiha::core::SensorLayout;
using eiha::testing::scalar;
using eiha::testing::syntheticBin;
using eiha::testing::syntheticRaw;
using eiha::testing::syntheticSnapshot;

namespace {

class RecorderTest : public eiha::testing::BackendTest {
 protected:
  /// Default recorder options, media kept in the temporary folder.
  Recorder::Options recorderOptions() const {
    Recorder::Options options;
    options.store = storeOptions();
    return options;
  }
  /// A recorder thread that sleeps until the trial ends (a flush interval of an
  /// hour), so everything handed over waits in the queue, with room for 10 camera frames.
  Recorder::Options roomForTenCameraFrames() const {
    Recorder::Options options = recorderOptions();
    options.flushInterval = std::chrono::hours(1);
    options.maxPendingVideoFrames = 10;
    return options;
  }
  SensorLayout layout_ = SensorLayout::paperDefault();
  TrialStart start_{"turn-taking",
                    "P07",
                    "stm",
                    R"({"experience":{"horizon":20}})",
                    18446744073709551557ull,
                    R"({"robot":"simulated"})",
                    "first session"};
};

void recordSteps(Recorder& recorder, const SensorLayout& layout, int64_t from, int64_t to) {
  for (int64_t step = from; step < to; ++step) recorder.step(syntheticSnapshot(layout, step));
}

}  // namespace

TEST_P(RecorderTest, RecordsACompleteTrial) {
  const std::string file = store();
  int64_t trialId = 0;
  {
    Recorder recorder(file, recorderOptions());
    trialId = recorder.startTrial(start_, layout_);
    recordSteps(recorder, layout_, 0, 120);
    recorder.event({1500, "beat", 0.75, R"({"source":"midi"})"});
    recorder.event({1600, "face_lost", 0.0, ""});
    std::vector<ExperienceRow> final;
    ExperienceRow live;
    live.id = 50;  // created at step 118
    live.createdStep = 118;
    live.value = 0.625;
    live.valueStep = 119;
    live.mass = 4;
    live.actionCounts[9] = 4;
    final.push_back(live);
    recorder.finalExperiences(final);
    recorder.endTrial(
        {"complete",
         R"({"peekaboo":{"learned":true,"learning_time_s":3.5},"drumming":{"learned":false,"learning_time_s":null}})",
         12000});
    ASSERT_TRUE(recorder.flush());
    EXPECT_FALSE(recorder.failure());
    EXPECT_EQ(recorder.stats().frames, 120);
  }
  Database db;
  ASSERT_TRUE(db.open(file).ok());
  EXPECT_EQ(db.integrityCheck(), "ok");

  const TrialRow trial = TrialDao(db.connection()).get(trialId);
  EXPECT_EQ(trial.status, "complete");
  EXPECT_EQ(trial.study, "turn-taking");
  EXPECT_EQ(trial.participant, "P07");
  EXPECT_EQ(trial.seed, 18446744073709551557ull);  // above INT64_MAX: kept exactly
  EXPECT_EQ(trial.sourcesJson, R"({"robot":"simulated"})");
  ASSERT_TRUE(trial.outcomeJson);
  EXPECT_NE(trial.outcomeJson->find("\"learning_time_s\":3.5"), std::string::npos);
  ASSERT_TRUE(trial.endedAt);
  // ended_at = started_at + 12 s.
  EXPECT_EQ(QDateTime::fromString(QString::fromStdString(trial.startedAt), Qt::ISODateWithMs)
                .msecsTo(QDateTime::fromString(QString::fromStdString(*trial.endedAt), Qt::ISODateWithMs)),
            12000);

  const SensorLayout stored = SensorDao(db.connection()).layout(trialId);
  ASSERT_EQ(stored.size(), 107u);
  EXPECT_EQ(stored[0].name, "image_00");
  EXPECT_EQ(stored[106].name, "hide_score");
  EXPECT_DOUBLE_EQ(stored[0].hi, 255.0);

  FrameDao frames(db.connection());
  const auto rows = frames.frames(trialId);
  ASSERT_EQ(rows.size(), 120u);
  for (const FrameRow& f : rows) {
    ASSERT_EQ(f.raw.size(), 107u);
    ASSERT_EQ(f.quantised.size(), 107u);
    for (size_t v = 0; v < 107; ++v) {
      ASSERT_EQ(f.raw[v], static_cast<float>(syntheticRaw(layout_, f.step, v))) << "step " << f.step << " var " << v;
      ASSERT_EQ(f.quantised[v], syntheticBin(f.step, v));
    }
    EXPECT_EQ(f.t_ms, f.step * 100);
  }
  // Step 31: action index 31/15 = 2 -> no-op; attention 0.1, hide 0.75, drum 0.2 - 0.5.
  EXPECT_EQ(rows[31].action, "no-op");
  EXPECT_DOUBLE_EQ(rows[31].attention, 0.1);
  EXPECT_DOUBLE_EQ(rows[31].hideScore, 0.75);
  EXPECT_DOUBLE_EQ(rows[31].drumScore, 1.0 / 5.0 - 0.5);
  EXPECT_FALSE(rows[31].experienceId);
  EXPECT_EQ(rows[30].experienceId, 6);            // 30/2 - 9
  EXPECT_EQ(rows[30].chosenAction, "no-op");      // step 30 is a multiple of 15
  EXPECT_EQ(rows[105].action, "right-arm-wave");  // 105/15 = 7

  // Neighbours: steps 64..119 with 3 each.
  const auto neighbours = frames.neighbours(trialId);
  ASSERT_EQ(neighbours.size(), 56u * 3);
  EXPECT_EQ(neighbours[0].step, 64);
  EXPECT_EQ(neighbours[0].experienceId, 23 - 20);  // newest at step 64 is 64/2 - 9 = 23
  EXPECT_DOUBLE_EQ(neighbours[2].distance, 1.5);

  // Experiences 1..50 exist; experience e is created at step 2 * (e + 9) and settles 40 steps later:
  // 3 merged into 2 at step 24 + 40 = 64, 13 into 12 at 44 + 40 = 84, 7 forgotten at 32 + 40 = 72.
  const auto experiences = ExperienceDao(db.connection()).experiences(trialId);
  ASSERT_EQ(experiences.size(), 50u);
  EXPECT_EQ(experiences[2].mergedInto, 2);
  EXPECT_EQ(experiences[2].mergedAtStep, 64);
  EXPECT_EQ(experiences[12].mergedAtStep, 84);
  EXPECT_EQ(experiences[12].mergedInto, 12);
  EXPECT_EQ(experiences[6].forgottenAtStep, 72);
  EXPECT_FALSE(experiences[6].mergedInto);
  // Experience 1 was a neighbour at steps 64 and 65 (newest 23, rank 2) and never after:
  // value 0.01 * 65 + 2, mass 3, action counts[2] = 3.
  EXPECT_EQ(experiences[0].valueStep, 65);
  EXPECT_DOUBLE_EQ(experiences[0].value, 2.65);
  EXPECT_EQ(experiences[0].mass, 3);
  EXPECT_EQ(experiences[0].actionCounts[2], 3u);
  EXPECT_EQ(experiences[0].actionCounts[0], 0u);
  // Experience 50: created at step 118 with that frame's reward (0.8 + 0.5 + 0.6 - 0.5 = 1.4), then its final state.
  EXPECT_EQ(experiences[49].createdStep, 118);
  EXPECT_DOUBLE_EQ(experiences[49].value, 0.625);
  EXPECT_EQ(experiences[49].valueStep, 119);
  EXPECT_EQ(experiences[49].actionCounts[9], 4u);
  // Experience 49 (step 116) was never a neighbour: the value it was created with.
  EXPECT_DOUBLE_EQ(experiences[48].value, 0.6 + 0.0 + (116 % 5) / 5.0 - 0.5);

  const auto events = EventDao(db.connection()).events(trialId);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, "beat");
  EXPECT_DOUBLE_EQ(events[0].value, 0.75);
  EXPECT_EQ(events[0].detailJson, R"({"source":"midi"})");
  EXPECT_EQ(events[1].detailJson, "{}");
}

TEST_P(RecorderTest, CommitsWithoutBeingAskedWithinHalfASecond) {
  const std::string file = store();
  Recorder recorder(file, recorderOptions());
  const int64_t trialId = recorder.startTrial(start_, layout_);
  recordSteps(recorder, layout_, 0, 5);
  Database reader;
  ASSERT_TRUE(reader.open(file).ok());
  // The trial is still running: another open must not mark it interrupted.
  EXPECT_EQ(TrialDao(reader.connection()).get(trialId).status, "running");
  // No flush(): the periodic batch (every 0.5 s) must make the frames visible.
  EXPECT_TRUE(QTest::qWaitFor([&] { return FrameDao(reader.connection()).frameCount(trialId) == 5; }, 1500));
}

TEST_P(RecorderTest, StoppingBeforeTheTrialEndsMarksItInterrupted) {
  const std::string file = store();
  int64_t trialId = 0;
  {
    Recorder recorder(file, recorderOptions());
    trialId = recorder.startTrial(start_, layout_);
    recordSteps(recorder, layout_, 0, 30);
  }
  Database db;
  ASSERT_TRUE(db.open(file).ok());
  const TrialRow trial = TrialDao(db.connection()).get(trialId);
  EXPECT_EQ(trial.status, "interrupted");
  EXPECT_EQ(trial.failure, "recording stopped before the trial ended");
  EXPECT_EQ(FrameDao(db.connection()).frameCount(trialId), 30);
}

TEST_P(RecorderTest, OpenFailureIsReportedWithTheFileName) {
  const std::string file = onPostgresql() ? store() + "_missing" : path("no-such-folder/study.sqlite");
  try {
    Recorder recorder(file, recorderOptions());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(file), std::string::npos) << error.what();
  }
}

TEST_P(RecorderTest, DiskQuotaFullStopsCleanlyAndKeepsWhatWasWritten) {
  EIHA_SQLITE_ONLY("the size quota is SQLite's max_page_count");
  const std::string file = store();
  int64_t trialId = 0;
  std::string message;
  int failures = 0;
  {
    Recorder::Options options;
    options.store.maxSizeBytes = 200 * 1024;  // about 300 frames of 107 variables fit
    options.onFailure = [&](const std::string& m) {
      message = m;
      ++failures;
    };
    Recorder recorder(file, options);
    trialId = recorder.startTrial(start_, layout_);
    recordSteps(recorder, layout_, 0, 50);
    ASSERT_TRUE(recorder.flush());
    recordSteps(recorder, layout_, 50, 3000);
    EXPECT_FALSE(recorder.flush());
    ASSERT_TRUE(recorder.failure());
    EXPECT_NE(recorder.failure()->find("full"), std::string::npos) << *recorder.failure();
    recordSteps(recorder, layout_, 3000, 3010);  // dropped, no crash
    recorder.endTrial({"complete", "", 301000});
  }
  EXPECT_EQ(failures, 1);
  EXPECT_NE(message.find("full"), std::string::npos) << message;
  Database db;
  ASSERT_TRUE(db.open(file).ok());
  EXPECT_EQ(db.integrityCheck(), "ok");
  EXPECT_EQ(TrialDao(db.connection()).get(trialId).status, "interrupted");
  // At least the batch flushed before the disk filled; frames contiguous from 0 and intact.
  const auto rows = FrameDao(db.connection()).frames(trialId);
  ASSERT_GE(rows.size(), 50u);
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].step, static_cast<int64_t>(i));
    ASSERT_EQ(rows[i].raw[7], static_cast<float>(syntheticRaw(layout_, rows[i].step, 7)));
  }
}

TEST_P(RecorderTest, RealFullFilesystemStopsCleanly) {
  EIHA_SQLITE_ONLY("the database file sits on the full filesystem");
  // A 1 MiB tmpfs: needs the right to mount (root in the test machine); skipped otherwise.
  const std::string mountPoint = path("tiny");
  ASSERT_EQ(::mkdir(mountPoint.c_str(), 0700), 0);
  if (::mount("tmpfs", mountPoint.c_str(), "tmpfs", 0, "size=1m") != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  struct Unmount {
    std::string point;
    ~Unmount() { ::umount2(point.c_str(), MNT_DETACH); }
  } unmount{mountPoint};
  const std::string file = mountPoint + "/study.sqlite";
  int64_t trialId = 0;
  {
    Recorder recorder(file, recorderOptions());
    trialId = recorder.startTrial(start_, layout_);
    recordSteps(recorder, layout_, 0, 50);
    ASSERT_TRUE(recorder.flush());
    recordSteps(recorder, layout_, 50, 6000);
    EXPECT_FALSE(recorder.flush());
    ASSERT_TRUE(recorder.failure());
    EXPECT_NE(recorder.failure()->find("full"), std::string::npos) << *recorder.failure();
  }
  Database db;
  const OpenResult result = db.open(file);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(db.integrityCheck(), "ok");
  EXPECT_NE(TrialDao(db.connection()).get(trialId).status, "running");
  const auto rows = FrameDao(db.connection()).frames(trialId);
  ASSERT_GE(rows.size(), 50u);
  for (size_t i = 0; i < rows.size(); ++i) ASSERT_EQ(rows[i].step, static_cast<int64_t>(i));
}

TEST_P(RecorderTest, ParallelRecordersOnOneFileLoseNothing) {
  const std::string file = store();
  constexpr int kRecorders = 4;
  constexpr int kSteps = 400;
  std::vector<int64_t> ids(kRecorders);
  std::vector<std::thread> threads;
  for (int r = 0; r < kRecorders; ++r) {
    threads.emplace_back([&, r] {
      Recorder recorder(file, recorderOptions());
      TrialStart start = start_;
      start.participant = "P" + std::to_string(r);
      ids[r] = recorder.startTrial(start, layout_);
      for (int64_t step = 0; step < kSteps; ++step) {
        recorder.step(syntheticSnapshot(layout_, step));
        if (step % 50 == 0) recorder.event({step * 100, "marker", double(r), ""});
      }
      recorder.endTrial({"complete", "", kSteps * 100});
    });
  }
  for (auto& t : threads) t.join();
  Database db;
  ASSERT_TRUE(db.open(file).ok());
  for (int r = 0; r < kRecorders; ++r) {
    EXPECT_EQ(TrialDao(db.connection()).get(ids[r]).status, "complete");
    EXPECT_EQ(FrameDao(db.connection()).frameCount(ids[r]), kSteps);
    EXPECT_EQ(EventDao(db.connection()).events(ids[r]).size(), 8u);
  }
}

TEST_P(RecorderTest, RecordsVideoWithFrameTimes) {
  const std::string file = store();
  int64_t trialId = 0;
  {
    Recorder recorder(file, recorderOptions());
    trialId = recorder.startTrial(start_, layout_);
    for (int i = 0; i < 12; ++i) {
      VideoImage image{64, 48, std::vector<uint8_t>(64 * 48 * 3, static_cast<uint8_t>(i * 20))};
      recorder.videoFrame("robot_camera", 1000 + i * 100 + (i % 3), std::move(image));
    }
    recorder.endTrial({"complete", "", 3000});
  }
  Database db;
  ASSERT_TRUE(db.open(file).ok());
  MediaDao media(db.connection());
  const auto files = media.media(trialId);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].kind, "robot_camera");
  // Relative to the database file's folder on SQLite; absolute in the media folder on PostgreSQL.
  const std::string name = "trial-" + std::to_string(trialId) + "-robot_camera.avi";
  const std::string mediaFolder = onPostgresql() ? path("media") : path("study.sqlite-media");
  EXPECT_EQ(files[0].path, onPostgresql() ? mediaFolder + "/" + name : "study.sqlite-media/" + name);
  EXPECT_EQ(files[0].width, 64);
  EXPECT_EQ(files[0].height, 48);
  ASSERT_TRUE(files[0].nominalFps);
  EXPECT_NEAR(*files[0].nominalFps, 1000.0 / 101.0, 1e-9);  // first interval: 1101 - 1000 ms
  const auto times = media.frameTimes(files[0].id);
  ASSERT_EQ(times.size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(times[i], 1000 + i * 100 + (i % 3));
  const std::string videoFile = onPostgresql() ? files[0].path : path(files[0].path);
  const std::string video = eiha::testing::readFileBytes(videoFile);
  ASSERT_GT(video.size(), 12u * 100);
  EXPECT_EQ(video.substr(0, 4), "RIFF");
  EXPECT_EQ(video.substr(8, 3), "AVI");
  EXPECT_EQ(eiha::testing::permissions(videoFile), 0600u);
  EXPECT_EQ(eiha::testing::permissions(mediaFolder), 0700u);
}

TEST_P(RecorderTest, BackPressureDropsCameraFramesNeverSteps) {
  // Everything handed over waits in the queue: exactly what a recorder that
  // cannot keep up sees. With room for 10 camera frames, frames 10..24 of 25
  // are dropped, one run of 15 (t = 1000 + 100 i ms, i = 10..24); every step
  // and event is kept.
  const std::string file = store();
  int64_t trialId = 0;
  Recorder::Stats stats;
  {
    Recorder recorder(file, roomForTenCameraFrames());
    trialId = recorder.startTrial(start_, layout_);
    for (int i = 0; i < 25; ++i) {
      recorder.step(syntheticSnapshot(layout_, i));
      recorder.event({i * 100, "marker", static_cast<double>(i), ""});
      recorder.videoFrame("robot_camera", 1000 + i * 100, VideoImage{32, 24, std::vector<uint8_t>(32 * 24 * 3, 7)});
    }
    EXPECT_EQ(recorder.stats().videoFramesDropped, 15);  // counted at once, before anything is written
    recorder.endTrial({"complete", "", 3500});
    ASSERT_TRUE(recorder.flush());
    stats = recorder.stats();
  }
  EXPECT_EQ(stats.frames, 25);
  EXPECT_EQ(stats.videoFrames, 10);
  EXPECT_EQ(stats.videoFramesDropped, 15);
  Database db;
  ASSERT_TRUE(db.open(file).ok());
  EXPECT_EQ(FrameDao(db.connection()).frameCount(trialId), 25);
  EventDao events(db.connection());
  EXPECT_EQ(events.events(trialId, "marker").size(), 25u);
  const auto dropped = events.events(trialId, "video_frames_dropped");
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0].t_ms, 2000);
  EXPECT_EQ(dropped[0].value, 15.0);
  EXPECT_EQ(dropped[0].detailJson, R"({"frames":15,"from_ms":2000,"to_ms":3400})");
  MediaDao media(db.connection());
  const auto files = media.media(trialId);
  ASSERT_EQ(files.size(), 1u);
  const auto times = media.frameTimes(files[0].id);
  ASSERT_EQ(times.size(), 10u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(times[i], 1000 + i * 100);
}

TEST_P(RecorderTest, WaitForWriterKeepsEveryCameraFrameOfAnOfflineRun) {
  // The same 25 frames with room for 10, but an offline run that may wait: the
  // producer waits for the writer (woken although its flush interval is an hour)
  // and all 25 frames are written at t = 1000 + 100 i ms; nothing is dropped.
  const std::string file = store();
  int64_t trialId = 0;
  Recorder::Stats stats;
  {
    Recorder::Options options = roomForTenCameraFrames();
    options.videoBackPressure = Recorder::Options::VideoBackPressure::WaitForWriter;
    Recorder recorder(file, std::move(options));
    trialId = recorder.startTrial(start_, layout_);
    for (int i = 0; i < 25; ++i) {
      recorder.step(syntheticSnapshot(layout_, i));
      recorder.videoFrame("robot_camera", 1000 + i * 100, VideoImage{32, 24, std::vector<uint8_t>(32 * 24 * 3, 7)});
    }
    recorder.endTrial({"complete", "", 3500});
    ASSERT_TRUE(recorder.flush());
    stats = recorder.stats();
  }
  EXPECT_EQ(stats.videoFrames, 25);
  EXPECT_EQ(stats.videoFramesDropped, 0);
  Database db;
  ASSERT_TRUE(db.open(file).ok());
  EXPECT_TRUE(EventDao(db.connection()).events(trialId, "video_frames_dropped").empty());
  MediaDao media(db.connection());
  const auto files = media.media(trialId);
  ASSERT_EQ(files.size(), 1u);
  const auto times = media.frameTimes(files[0].id);
  ASSERT_EQ(times.size(), 25u);
  for (int i = 0; i < 25; ++i) EXPECT_EQ(times[i], 1000 + i * 100);
}

TEST_P(RecorderTest, CameraFramesAreAcceptedAgainOnceWritten) {
  // Two rounds of 15 frames with room for 10: each round drops 5, and the
  // frames written in between make room again (two runs, two events).
  const std::string file = store();
  int64_t trialId = 0;
  {
    Recorder recorder(file, roomForTenCameraFrames());
    trialId = recorder.startTrial(start_, layout_);
    for (int round = 0; round < 2; ++round) {
      for (int i = 0; i < 15; ++i) {
        const int64_t t_ms = round * 10000 + i * 100;
        recorder.step(syntheticSnapshot(layout_, round * 15 + i));
        recorder.videoFrame("robot_camera", t_ms, VideoImage{32, 24, std::vector<uint8_t>(32 * 24 * 3, 9)});
      }
      ASSERT_TRUE(recorder.flush());
    }
    recorder.endTrial({"complete", "", 12000});
    ASSERT_TRUE(recorder.flush());
    EXPECT_EQ(recorder.stats().videoFrames, 20);
    EXPECT_EQ(recorder.stats().videoFramesDropped, 10);
  }
  Database db;
  ASSERT_TRUE(db.open(file).ok());
  const auto dropped = EventDao(db.connection()).events(trialId, "video_frames_dropped");
  ASSERT_EQ(dropped.size(), 2u);
  EXPECT_EQ(dropped[0].detailJson, R"({"frames":5,"from_ms":1000,"to_ms":1400})");
  EXPECT_EQ(dropped[1].detailJson, R"({"frames":5,"from_ms":11000,"to_ms":11400})");
}

TEST_P(RecorderTest, OpeningMarksInterruptedOnlyTrialsWhoseRecorderIsGone) {
  // Two running trials as recorders leave them: one whose recorder still holds its
  // liveness lock (a lock file on SQLite, an advisory lock of its connection on
  // PostgreSQL), one whose recorder died (nobody holds its token), with frames to 2.5 s.
  const std::string db = store();
  Database recorderSide;
  ASSERT_TRUE(recorderSide.open(db, storeOptions()).ok());
  TrialDao trials(recorderSide.connection());
  const int64_t live = trials.insert(start_, "token-live");
  const int64_t dead = trials.insert(start_, "token-dead");
  FrameDao frames(recorderSide.connection());
  for (int64_t step = 0; step <= 25; ++step) {
    const eiha::core::AgentSnapshot snapshot = syntheticSnapshot(layout_, step);
    FrameRow row;
    row.step = step;
    row.t_ms = step * 100;
    row.raw.assign(snapshot.raw.begin(), snapshot.raw.end());
    row.quantised = snapshot.quantised;
    row.action = "home";
    frames.insert(dead, row);
  }
  const auto lock = recorderSide.lockRecording("token-live");

  Database other;  // another process or desk opening the study
  const OpenResult opened = other.open(db, storeOptions());
  ASSERT_TRUE(opened.ok()) << opened.message;
  EXPECT_EQ(opened.recoveredTrials, 1);
  EXPECT_EQ(TrialDao(other.connection()).get(live).status, "running");
  const TrialRow recovered = TrialDao(other.connection()).get(dead);
  EXPECT_EQ(recovered.status, "interrupted");
  ASSERT_TRUE(recovered.endedAt);
  EXPECT_EQ(QDateTime::fromString(QString::fromStdString(recovered.startedAt), Qt::ISODateWithMs)
                .msecsTo(QDateTime::fromString(QString::fromStdString(*recovered.endedAt), Qt::ISODateWithMs)),
            2500);
  EXPECT_TRUE(other.recordingIsLive("token-live"));
  EXPECT_FALSE(other.recordingIsLive("token-dead"));
}

EIHA_ON_EVERY_BACKEND(RecorderTest);
