// The window's trial life cycle at its edges, offscreen: a Start that fails
// (here after a first trial) returns the window to idle with the reason shown;
// the setup refuses a database path whose folder does not exist; and opening a
// study in the window runs the crash recovery, as the command line does,
// without touching a trial that is still being recorded.

#include <gtest/gtest.h>

#include <QFile>
#include <QLineEdit>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>

#include "app/workbench/code_page.h"
#include "app/workbench/explore_page.h"
#include "app/workbench/live_trial_controller.h"
#include "app/workbench/main_window.h"
#include "app/workbench/run_page.h"
#include "app/workbench/session_browser.h"
#include "app/workbench/trial_controls.h"
#include "app/workbench/trial_setup_panel.h"
#include "app/workbench/workbench_settings.h"
#include "core/sensor_layout.h"
#include "sessions/database.h"
#include "sessions/frame_dao.h"
#include "sessions/recorder.h"
#include "sessions/trial_dao.h"
#include "tests/app/support_workbench_fixture.h"

namespace {

using eiha::app::MainWindow;
using eiha::app::SessionBrowser;

class WorkbenchStartAndRecovery : public eiha::app::testing::WorkbenchTest {
 protected:
  const eiha::sessions::TrialStart start_{"recovery-study", "P03", "stm", "{}", 5, "{}", ""};
};

TEST_F(WorkbenchStartAndRecovery, AFailedSecondStartReturnsTheWindowToIdleWithTheReason) {
  MainWindow window;
  window.show();
  auto* run = window.runPage();
  auto* controls = run->controls();
  auto* controller = window.trialController();
  run->setup()->setDatabasePath(databasePath_);
  controls->setSpeed(0.0);
  QSignalSpy shown(controller, &eiha::app::LiveTrialController::stepsShownChanged);
  QSignalSpy finished(controller, &eiha::app::LiveTrialController::trialFinished);
  QSignalSpy failed(controller, &eiha::app::LiveTrialController::trialFailed);

  // A first trial, run and stopped.
  controls->startAction()->trigger();
  while (controller->stepsShown() < 50) ASSERT_TRUE(shown.wait(20000)) << "no progress";
  controls->stopAction()->trigger();
  ASSERT_TRUE(finished.count() > 0 || finished.wait(30000));
  ASSERT_FALSE(controller->isRunning());

  // The second goes to a file that is not a database: the setup cannot know, the recorder refuses it.
  const QString notADatabase = directory_.filePath(QStringLiteral("notes.sqlite"));
  {
    QFile file(notADatabase);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QByteArray(8192, 'x'));
  }
  run->setup()->setDatabasePath(notADatabase);
  ASSERT_TRUE(run->setup()->isValid()) << run->setup()->problems().join('\n').toStdString();
  controls->startAction()->trigger();
  ASSERT_TRUE(failed.count() > 0 || failed.wait(20000));
  const QString reason = failed.first().at(0).toString();
  EXPECT_TRUE(reason.contains(notADatabase)) << reason.toStdString();
  // Idle again: Start enabled, Stop not, the setup editable, the reason in the status bar.
  EXPECT_FALSE(controller->isRunning());
  EXPECT_TRUE(controls->startAction()->isEnabled());
  EXPECT_FALSE(controls->stopAction()->isEnabled());
  auto* databaseEdit = run->setup()->findChild<QLineEdit*>(QStringLiteral("databaseEdit"));
  ASSERT_NE(databaseEdit, nullptr);
  EXPECT_TRUE(databaseEdit->isEnabled());
  EXPECT_EQ(window.statusBar()->currentMessage(), QStringLiteral("Trial failed: %1").arg(reason));
  EXPECT_EQ(finished.count(), 1);  // nothing was started, so nothing ended

  // ... and a valid database starts a trial again.
  run->setup()->setDatabasePath(databasePath_);
  QSignalSpy started(controller, &eiha::app::LiveTrialController::trialStarted);
  controls->startAction()->trigger();
  ASSERT_TRUE(started.count() > 0 || started.wait(20000));
  EXPECT_TRUE(controller->isRunning());
  controls->stopAction()->trigger();
  ASSERT_TRUE(finished.count() > 1 || finished.wait(30000));
}

TEST_F(WorkbenchStartAndRecovery, SetupRefusesADatabaseFolderThatDoesNotExist) {
  MainWindow window;
  auto* setup = window.runPage()->setup();
  const QString missing = directory_.filePath(QStringLiteral("no-such-folder"));
  setup->setDatabasePath(missing + QStringLiteral("/study.sqlite"));
  EXPECT_EQ(setup->problems(), QStringList{QStringLiteral("database: folder \"%1\" does not exist").arg(missing)});
  EXPECT_FALSE(window.runPage()->controls()->startAction()->isEnabled());
  EXPECT_FALSE(setup->request().has_value());

  // A file where the folder should be.
  const QString file = directory_.filePath(QStringLiteral("plain-file"));
  {
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  }
  setup->setDatabasePath(file + QStringLiteral("/study.sqlite"));
  EXPECT_EQ(setup->problems(), QStringList{QStringLiteral("database: \"%1\" is not a folder").arg(file)});
  // A folder where the file should be.
  setup->setDatabasePath(directory_.path());
  EXPECT_EQ(setup->problems(), QStringList{QStringLiteral("database: \"%1\" is not a file").arg(directory_.path())});

  // A lab's PostgreSQL database is a URL, checked by its form (the server answers when the trial starts).
  setup->setDatabasePath(QStringLiteral("postgresql://anna@db.lab.example:5433/turn_taking"));
  EXPECT_TRUE(setup->problems().isEmpty()) << setup->problems().join('\n').toStdString();
  setup->setDatabasePath(QStringLiteral("postgresql://anna:secret@db.lab.example/turn_taking"));
  ASSERT_EQ(setup->problems().size(), 1);
  EXPECT_TRUE(setup->problems()[0].startsWith(
      QStringLiteral("database: invalid database URL 'postgresql://anna:secret@db.lab.example/turn_taking'")))
      << setup->problems()[0].toStdString();

  setup->setDatabasePath(databasePath_);
  EXPECT_TRUE(setup->isValid()) << setup->problems().join('\n').toStdString();
  EXPECT_TRUE(window.runPage()->controls()->startAction()->isEnabled());
}

TEST_F(WorkbenchStartAndRecovery, OpeningTheStudyRecoversACrashedTrialNotARecordedOne) {
  const auto layout = eiha::core::SensorLayout::paperDefault();
  // What a recorder killed mid-trial leaves: the row still `running`, frames up
  // to 2.5 s, and no live lock for its token.
  int64_t crashedId = 0;
  {
    eiha::sessions::Database database;
    eiha::sessions::StoreOptions options;
    options.recoverInterrupted = false;
    ASSERT_TRUE(database.open(databasePath_.toStdString(), options).ok());
    crashedId = eiha::sessions::TrialDao(database.connection()).insert(start_, "token-of-a-dead-recorder");
    eiha::sessions::FrameDao frames(database.connection());
    for (int64_t step = 0; step <= 25; ++step) {
      eiha::sessions::FrameRow frame;
      frame.step = step;
      frame.t_ms = step * 100;
      frame.raw.assign(layout.size(), 0.0f);
      frame.quantised.assign(layout.size(), 0);
      frame.action = "no-op";
      frames.insert(crashedId, frame);
    }
  }
  ASSERT_EQ(trialRow(crashedId).status, "running");
  // A trial this process is recording right now (its recorder holds the lock;
  // opened without recovery, so the crashed trial is left to the window).
  eiha::sessions::Recorder::Options recordOnly;
  recordOnly.store.recoverInterrupted = false;
  eiha::sessions::Recorder live(databasePath_.toStdString(), recordOnly);
  const int64_t liveId = live.startTrial(start_, layout);

  eiha::app::WorkbenchSettings::setValue(eiha::app::WorkbenchSettings::DatabasePath, databasePath_);
  MainWindow window;
  window.show();
  SessionBrowser* browser = window.explorePage()->browser();
  ASSERT_EQ(browser->databasePath(), databasePath_);
  ASSERT_TRUE(eiha::app::testing::waitForList(browser));
  ASSERT_EQ(browser->trialCount(), 2) << browser->statusText().toStdString();
  EXPECT_EQ(browser->text(crashedId, SessionBrowser::StatusColumn), QStringLiteral("interrupted"));
  EXPECT_EQ(browser->text(liveId, SessionBrowser::StatusColumn), QStringLiteral("running"));
  // Ended at its last recorded frame, 2.5 s after its start: 0:02.
  EXPECT_EQ(browser->text(crashedId, SessionBrowser::DurationColumn), QStringLiteral("0:02"));
  // Both lists of the window read the study at start; whichever opened it first
  // ran the recovery, and both say so.
  EXPECT_TRUE(browser->statusText().contains(QStringLiteral("1 trial(s) found still running after a crash")))
      << browser->statusText().toStdString();
  SessionBrowser* codeBrowser = window.codePage()->browser();
  ASSERT_TRUE(eiha::app::testing::waitForList(codeBrowser));
  EXPECT_TRUE(codeBrowser->statusText().contains(QStringLiteral("1 trial(s) found still running after a crash")))
      << codeBrowser->statusText().toStdString();
  EXPECT_EQ(trialRow(crashedId).status, "interrupted");
  EXPECT_EQ(trialRow(liveId).status, "running");

  live.endTrial({"complete", "", 1000});
  ASSERT_TRUE(live.flush());
  EXPECT_EQ(trialRow(liveId).status, "complete");
}

}  // namespace
