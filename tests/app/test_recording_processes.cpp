// Recording from separate processes: a recorder killed with SIGKILL in the
// middle of a trial, and two processes recording into one database at once.
// The child processes are this test executable itself, re-run with a filter
// that selects RecordingChild.Records and an environment naming the database.

#include <gtest/gtest.h>
#include <signal.h>

#include <QDateTime>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QTest>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "app/runtime/trial_recording.h"
#include "sessions/database.h"
#include "sessions/frame_dao.h"
#include "sessions/trial_dao.h"
#include "tests/sessions/support_synthetic.h"

using namespace eiha;
using eiha::testing::syntheticRaw;
using eiha::testing::syntheticSnapshot;

namespace {

constexpr const char* kDbVariable = "EIHA_RECORDING_CHILD_DB";
constexpr const char* kStepsVariable = "EIHA_RECORDING_CHILD_STEPS";  // absent = run at 10 Hz until killed

/// Starts this executable as a recording child.
std::unique_ptr<QProcess> startChild(const std::string& db, std::optional<int> steps) {
  auto child = std::make_unique<QProcess>();
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(kDbVariable, QString::fromStdString(db));
  if (steps) env.insert(kStepsVariable, QString::number(*steps));
  child->setProcessEnvironment(env);
  child->setProcessChannelMode(QProcess::SeparateChannels);
  child->start("/proc/self/exe", {"--gtest_filter=RecordingChild.Records"});
  return child;
}

}  // namespace

/// The child's side: records synthetic agent steps through makeTrialRecorder.
TEST(RecordingChild, Records) {
  const char* db = std::getenv(kDbVariable);
  if (!db) GTEST_SKIP() << "runs only as the child of the recording process tests";
  const char* stepsText = std::getenv(kStepsVariable);
  const core::SensorLayout layout = core::SensorLayout::paperDefault();
  auto recorder = app::makeTrialRecorder(db);
  app::TrialInfo info{"kill-test", "P01", "stm", "{}", 7, R"({"robot":"synthetic"})", ""};
  recorder->trialStarted(info, layout);
  if (stepsText) {
    const int steps = std::atoi(stepsText);
    for (int step = 0; step < steps; ++step) {
      recorder->agentStepped(syntheticSnapshot(layout, step));
      if (step % 10 == 0) recorder->eventHappened({step * 100, "marker", 1.0, ""});
    }
    recorder->trialEnded({"complete", "", steps * 100});
    return;
  }
  // Real time: one step per 100 ms, reporting each handed-over step on stdout.
  const auto start = std::chrono::steady_clock::now();
  for (int64_t step = 0;; ++step) {
    std::this_thread::sleep_until(start + std::chrono::milliseconds(100 * step));
    recorder->agentStepped(syntheticSnapshot(layout, step));
    std::cout << "step " << step << std::endl;
  }
}

TEST(RecordingProcesses, SigkillDuringATrialLosesAtMostOneSecond) {
  if (std::getenv(kDbVariable)) GTEST_SKIP();
  QTemporaryDir dir;
  const std::string db = dir.filePath("study.sqlite").toStdString();
  auto child = startChild(db, std::nullopt);
  ASSERT_TRUE(child->waitForStarted(10000));
  int64_t lastStep = -1;
  std::string pending;
  while (lastStep < 35) {  // 3.5 s of trial
    ASSERT_TRUE(child->waitForReadyRead(10000)) << "child stopped: " << child->readAllStandardError().toStdString();
    pending += child->readAllStandardOutput().toStdString();
    for (size_t eol; (eol = pending.find('\n')) != std::string::npos; pending.erase(0, eol + 1))
      if (pending.rfind("step ", 0) == 0) lastStep = std::stoll(pending.substr(5, eol - 5));
  }
  ASSERT_EQ(::kill(static_cast<pid_t>(child->processId()), SIGKILL), 0);
  ASSERT_TRUE(child->waitForFinished(10000));
  EXPECT_EQ(child->exitStatus(), QProcess::CrashExit);

  sessions::Database store;
  const sessions::OpenResult result = store.open(db);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(result.recoveredTrials, 1);
  EXPECT_EQ(store.integrityCheck(), "ok");
  const auto trials = sessions::TrialDao(store.connection()).all();
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_EQ(trials[0].status, "interrupted");
  EXPECT_TRUE(trials[0].endedAt.has_value());
  const auto frames = sessions::FrameDao(store.connection()).frames(trials[0].id);
  ASSERT_FALSE(frames.empty());
  // The kill came after step lastStep was handed over (t = lastStep * 100 ms):
  // every frame up to 1 s before that must be there, i.e. steps 0..lastStep - 10.
  EXPECT_GE(frames.back().step, lastStep - 10) << "last step handed over " << lastStep;
  EXPECT_LE(frames.back().step, lastStep + 1);
  std::cout << "killed after step " << lastStep << ", last recorded step " << frames.back().step << "\n";
  const core::SensorLayout layout = core::SensorLayout::paperDefault();
  for (size_t i = 0; i < frames.size(); ++i) {
    ASSERT_EQ(frames[i].step, static_cast<int64_t>(i));
    ASSERT_EQ(frames[i].raw[50], static_cast<float>(syntheticRaw(layout, frames[i].step, 50)));
  }
  // A second open finds nothing more to recover.
  sessions::Database again;
  EXPECT_EQ(again.open(db).recoveredTrials, 0);
}

TEST(RecordingProcesses, SigkillOfEihaRunLosesAtMostOneSecond) {
  if (std::getenv(kDbVariable)) GTEST_SKIP();
  const QString eiha = QString(EIHA_BINARY_DIR) + "/app/eiha";
  if (!QFileInfo::exists(eiha)) GTEST_SKIP() << "build the eiha target first";
  QTemporaryDir dir;
  const std::string db = dir.filePath("study.sqlite").toStdString();
  QProcess child;
  child.start(eiha, {"run", "--real-time", "--minutes", "2", "--seed", "5", "--db", QString::fromStdString(db)});
  ASSERT_TRUE(child.waitForStarted(10000));
  // Wait (through a second connection) until 3 s of the trial are committed, then kill.
  sessions::Database watcher;
  std::optional<int64_t> trialId;
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        if (!watcher.isOpen() && !watcher.open(db).ok()) return false;
        auto trials = sessions::TrialDao(watcher.connection()).all();
        if (trials.empty()) return false;
        trialId = trials[0].id;
        return sessions::FrameDao(watcher.connection()).frameCount(*trialId) >= 30;
      },
      30000));
  const std::string startedAt = sessions::TrialDao(watcher.connection()).get(*trialId).startedAt;
  ASSERT_EQ(::kill(static_cast<pid_t>(child.processId()), SIGKILL), 0);
  const QDateTime killedAt = QDateTime::currentDateTimeUtc();
  ASSERT_TRUE(child.waitForFinished(10000));
  watcher.close();

  sessions::Database store;
  const sessions::OpenResult result = store.open(db);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(result.recoveredTrials, 1);
  EXPECT_EQ(store.integrityCheck(), "ok");
  EXPECT_EQ(sessions::TrialDao(store.connection()).get(*trialId).status, "interrupted");
  const auto frames = sessions::FrameDao(store.connection()).frames(*trialId);
  ASSERT_FALSE(frames.empty());
  // The real-time trial had reached about (kill - start) / 100 ms steps; frames up to 1 s
  // (10 steps) before that must be there (one more step covers the start-up before step 0).
  const int64_t elapsed_ms =
      QDateTime::fromString(QString::fromStdString(startedAt), Qt::ISODateWithMs).msecsTo(killedAt);
  std::cout << "eiha run killed " << elapsed_ms << " ms after the trial started, last recorded step "
            << frames.back().step << "\n";
  EXPECT_GE(frames.back().step, elapsed_ms / 100 - 11);
  for (size_t i = 0; i < frames.size(); ++i) ASSERT_EQ(frames[i].step, static_cast<int64_t>(i));
}

TEST(RecordingProcesses, TwoProcessesRecordIntoOneDatabase) {
  if (std::getenv(kDbVariable)) GTEST_SKIP();
  QTemporaryDir dir;
  const std::string db = dir.filePath("study.sqlite").toStdString();
  constexpr int kSteps = 3000;
  auto first = startChild(db, kSteps);
  auto second = startChild(db, kSteps);
  ASSERT_TRUE(first->waitForFinished(120000));
  ASSERT_TRUE(second->waitForFinished(120000));
  EXPECT_EQ(first->exitCode(), 0) << first->readAllStandardError().toStdString();
  EXPECT_EQ(second->exitCode(), 0) << second->readAllStandardError().toStdString();
  sessions::Database store;
  ASSERT_TRUE(store.open(db).ok());
  EXPECT_EQ(store.integrityCheck(), "ok");
  const auto trials = sessions::TrialDao(store.connection()).all();
  ASSERT_EQ(trials.size(), 2u);
  for (const auto& trial : trials) {
    EXPECT_EQ(trial.status, "complete");
    EXPECT_EQ(sessions::FrameDao(store.connection()).frameCount(trial.id), kSteps);
  }
}
