// Killing the workbench while coding loses nothing coded: a child process (this
// test executable re-run with a filter and an environment naming the database)
// codes turns in the Code mode with key presses and reports each one; the
// parent kills it with SIGKILL, reopens the study and finds every event at the
// frames' capture times.

#include <gtest/gtest.h>
#include <signal.h>

#include <QProcess>
#include <QProcessEnvironment>
#include <QSettings>
#include <QTest>
#include <cstdlib>
#include <iostream>

#include "app/workbench/code_page.h"
#include "core/analysis/coded_turns.h"
#include "sessions/coding_dao.h"
#include "sessions/database.h"
#include "sessions/media_dao.h"
#include "tests/app/support_code_trial.h"
#include "tests/app/support_workbench_fixture.h"

namespace {

constexpr const char* kDbVariable = "EIHA_CODE_CHILD_DB";
constexpr const char* kTrialVariable = "EIHA_CODE_CHILD_TRIAL";
constexpr const char* kSettingsVariable = "EIHA_CODE_CHILD_SETTINGS";
/// The child codes these state events (key, first frame, last frame).
struct Coded {
  Qt::Key key;
  int from, to;
  std::string_view label;
};
const Coded kCoded[] = {{Qt::Key_R, 10, 20, eiha::core::coding_labels::kRobotPeekaboo},
                        {Qt::Key_H, 22, 31, eiha::core::coding_labels::kHumanPeekaboo},
                        {Qt::Key_D, 40, 55, eiha::core::coding_labels::kRobotDrumming},
                        {Qt::Key_B, 57, 66, eiha::core::coding_labels::kHumanDrumming}};

std::vector<int64_t> robotFrameTimes(const std::string& db, int64_t trialId) {
  eiha::sessions::Database database;
  eiha::sessions::StoreOptions options;
  options.recoverInterrupted = false;
  database.openOrThrow(db, options);
  eiha::sessions::MediaDao media(database.connection());
  for (const auto& row : media.media(trialId))
    if (row.kind == "robot_camera") return media.frameTimes(row.id);
  return {};
}

}  // namespace

/// The child's side: codes kCoded with key presses, reporting each, then waits to be killed.
TEST(CodeChild, Codes) {
  const char* db = std::getenv(kDbVariable);
  if (!db) GTEST_SKIP() << "runs only as the child of the kill test";
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                     QString::fromLocal8Bit(std::getenv(kSettingsVariable)));
  QCoreApplication::setOrganizationName(QStringLiteral("eiha-test-code-child"));
  const int64_t trialId = std::atoll(std::getenv(kTrialVariable));
  const std::vector<int64_t> frames = robotFrameTimes(db, trialId);
  eiha::app::CodePage page;
  page.show();
  page.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&page));
  ASSERT_TRUE(page.openTrial(QString::fromLocal8Bit(db), trialId));
  page.setFocus();
  page.setCoder("carol");
  int done = 0;
  for (const Coded& c : kCoded) {
    page.setPlayhead(frames[size_t(c.from)]);
    QTest::keyClick(&page, c.key);
    for (int i = c.from; i < c.to; ++i) QTest::keyClick(&page, Qt::Key_Right);
    QTest::keyClick(&page, c.key);
    std::cout << "coded " << ++done << std::endl;
  }
  for (;;) QTest::qWait(1000);  // until killed
}

class CodeKill : public eiha::app::testing::WorkbenchTest {};

TEST_F(CodeKill, SigkillWhileCodingLosesNothing) {
  if (std::getenv(kDbVariable)) GTEST_SKIP();
  const int64_t trialId = eiha::app::testing::recordCodeTrial(databasePath_, 150);
  const std::vector<int64_t> frames = robotFrameTimes(databasePath_.toStdString(), trialId);
  ASSERT_GT(frames.size(), 70u);

  QProcess child;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(kDbVariable, databasePath_);
  env.insert(kTrialVariable, QString::number(trialId));
  env.insert(kSettingsVariable, directory_.filePath("child-settings"));
  env.insert("QT_QPA_PLATFORM", "offscreen");
  child.setProcessEnvironment(env);
  child.start("/proc/self/exe", {"--gtest_filter=CodeChild.Codes"});
  ASSERT_TRUE(child.waitForStarted(10'000));
  QByteArray output;
  const QByteArray last = "coded " + QByteArray::number(int(std::size(kCoded)));
  while (!output.contains(last)) {
    ASSERT_TRUE(child.waitForReadyRead(60'000)) << output.toStdString() << child.readAllStandardError().toStdString();
    output += child.readAllStandardOutput();
  }
  ::kill(pid_t(child.processId()), SIGKILL);
  ASSERT_TRUE(child.waitForFinished(10'000));
  EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);

  eiha::sessions::Database database;
  database.openOrThrow(databasePath_.toStdString());
  const auto events = eiha::sessions::CodingDao(database).events(trialId, std::string("carol"));
  ASSERT_EQ(events.size(), std::size(kCoded));
  for (size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].label, kCoded[i].label);
    EXPECT_EQ(events[i].start_ms, frames[size_t(kCoded[i].from)]);
    EXPECT_EQ(events[i].end_ms, frames[size_t(kCoded[i].to)]);
  }
}
