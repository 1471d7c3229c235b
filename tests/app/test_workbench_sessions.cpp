// How trials that did not end normally appear in the workbench, offscreen: a
// trial whose recording stopped before its end is listed as interrupted and
// still opens in the Explore mode; a trial running when the window closes is
// recorded as aborted without a question, and the status bar says so.

#include <gtest/gtest.h>

#include <QComboBox>
#include <QCoreApplication>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include "tests/app/support_workbench_fixture.h"
#include "app/runtime/trial_runner.h"
#include "app/runtime/trial_recording.h"
#include "app/workbench/explore_page.h"
#include "app/workbench/live_trial_controller.h"
#include "app/workbench/main_window.h"
#include "app/workbench/run_page.h"
#include "app/workbench/session_browser.h"
#include "app/workbench/trial_controls.h"
#include "app/workbench/trial_setup_panel.h"
#include "sessions/database.h"
#include "sessions/frame_dao.h"
#include "sessions/trial_dao.h"
#include "widgets/robot_camera_view.h"
#include "widgets/scores_plot.h"

namespace {

using eiha::app::MainWindow;

class WorkbenchSessions : public eiha::app::testing::WorkbenchTest {};

TEST_F(WorkbenchSessions, InterruptedTrialIsListedAsSuchAndOpensInExplore) {
  // 80 steps (8 s) of a simulated trial recorded, then the recording stops
  // before the trial ends: the store marks the trial interrupted.
  constexpr int kSteps = 80;
  int64_t trialId = 0;
  {
    eiha::app::TrialRunnerConfig config;
    config.seed = 11;
    config.study = "crash-study";
    config.participant = "P07";
    eiha::app::TrialRunner trial(config);
    auto recorder = eiha::app::makeTrialRecorder(databasePath_.toStdString());
    auto* recording = dynamic_cast<eiha::app::TrialRecording*>(recorder.get());
    ASSERT_NE(recording, nullptr);
    trial.addObserver(recorder.get());
    trial.setRenderImages(true);
    for (int i = 0; i < kSteps; ++i) ASSERT_TRUE(trial.stepFrame());
    ASSERT_TRUE(recording->flush());
    trialId = *recording->trialId();
    recorder.reset();  // the recorder goes while the trial is still running
  }
  ASSERT_EQ(trialRow(trialId).status, "interrupted");

  MainWindow window;
  window.show();
  window.runPage()->setup()->setDatabasePath(databasePath_);
  auto* explore = window.explorePage();
  explore->browser()->refresh(databasePath_);
  ASSERT_TRUE(eiha::app::testing::waitForList(explore->browser()));
  ASSERT_EQ(explore->browser()->trialCount(), 1);
  EXPECT_EQ(explore->browser()->text(trialId, eiha::app::SessionBrowser::StatusColumn), QStringLiteral("interrupted"));
  EXPECT_EQ(explore->browser()->text(trialId, eiha::app::SessionBrowser::ParticipantColumn), QStringLiteral("P07"));
  // Ended at its last recorded frame: 79 * 100 ms = 7.9 s, shown as 0:07.
  EXPECT_EQ(explore->browser()->text(trialId, eiha::app::SessionBrowser::DurationColumn), QStringLiteral("0:07"));

  QSignalSpy loaded(explore, &eiha::app::ExplorePage::trialLoaded);
  QSignalSpy loadFailed(explore, &eiha::app::ExplorePage::loadFailed);
  window.setMode(MainWindow::Mode::Explore);
  explore->openTrial(trialId);
  ASSERT_TRUE(loaded.wait(30000)) << (loadFailed.isEmpty() ? "" : loadFailed.first().at(0).toString().toStdString());
  ASSERT_NE(explore->data(), nullptr);
  EXPECT_EQ(explore->data()->trial.status, "interrupted");
  EXPECT_EQ(static_cast<int>(explore->data()->frames.size()), kSteps);
  EXPECT_EQ(explore->scores()->sampleCount(), kSteps);
  explore->slider()->setValue(40);  // 4.0 s
  EXPECT_EQ(explore->shownStep(), 40);
  EXPECT_TRUE(QTest::qWaitFor([&] { return explore->camera()->hasImage(); }, 10000));  // decoded on its thread
}

TEST_F(WorkbenchSessions, ClosingTheWindowMidTrialRecordsItAborted) {
  MainWindow window;
  window.show();
  auto* run = window.runPage();
  run->setup()->setDatabasePath(databasePath_);
  run->controls()->setSpeed(0.0);
  auto* controller = window.trialController();
  QSignalSpy started(controller, &eiha::app::LiveTrialController::trialStarted);
  QSignalSpy shown(controller, &eiha::app::LiveTrialController::stepsShownChanged);
  QSignalSpy finished(controller, &eiha::app::LiveTrialController::trialFinished);
  run->controls()->startAction()->trigger();
  ASSERT_TRUE(started.count() > 0 || started.wait(20000));
  while (controller->stepsShown() < 100) ASSERT_TRUE(shown.wait(20000)) << "no progress";
  const qint64 trialId = started.first().at(0).toLongLong();

  window.close();  // no dialog: the trial is ended as aborted
  EXPECT_EQ(window.statusBar()->currentMessage(),
            QStringLiteral("Trial %1 was still running when the window closed: recorded as aborted.").arg(trialId));
  ASSERT_TRUE(finished.count() > 0 || finished.wait(30000));
  EXPECT_EQ(finished.first().at(0).toString(), QStringLiteral("aborted"));
  const auto trial = trialRow(trialId);
  EXPECT_EQ(trial.status, "aborted");
  EXPECT_TRUE(trial.endedAt.has_value());
}

}  // namespace
