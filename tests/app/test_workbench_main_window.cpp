// The workbench window end to end, offscreen: a simulated trial started and
// stopped through the controls, recorded to a temporary database, listed in
// the browser and scrubbed in the Explore mode; setup validation; layout
// restored after a restart. Settings go to a temporary folder.

#include <gtest/gtest.h>

#include <QComboBox>
#include <QCoreApplication>
#include <QDockWidget>
#include <QLabel>
#include <QFile>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <opencv2/videoio.hpp>

#include "tests/app/support_workbench_fixture.h"
#include "app/workbench/explore_page.h"
#include "app/workbench/live_trial_controller.h"
#include "app/workbench/main_window.h"
#include "app/workbench/run_page.h"
#include "app/workbench/session_browser.h"
#include "app/workbench/trial_controls.h"
#include "app/workbench/trial_setup_panel.h"
#include "core/sensor_layout.h"
#include "sessions/database.h"
#include "sessions/frame_dao.h"
#include "sessions/trial_dao.h"
#include "widgets/action_timeline.h"
#include "widgets/device_status_strip.h"
#include "widgets/experience_map_view.h"
#include "widgets/experience_table_model.h"
#include "widgets/robot_camera_view.h"
#include "widgets/robot_pose_view.h"
#include "widgets/scene_view.h"
#include "widgets/scores_plot.h"

namespace {

using eiha::app::MainWindow;

class WorkbenchWindow : public eiha::app::testing::WorkbenchTest {};

TEST_F(WorkbenchWindow, SimulatedTrialRunsIsRecordedListedAndExplored) {
  MainWindow window;
  window.show();
  auto* run = window.runPage();
  auto* controls = run->controls();
  run->setup()->setDatabasePath(databasePath_);
  run->setup()->setSeed(7);
  // Full speed through the speed box, then a click on Start.
  auto* speed = controls->findChild<QComboBox*>(QStringLiteral("speedCombo"));
  ASSERT_NE(speed, nullptr);
  speed->setCurrentIndex(speed->count() - 1);
  EXPECT_EQ(controls->speed(), 0.0);
  QToolButton* start = buttonOf(controls, controls->startAction());
  ASSERT_NE(start, nullptr);
  ASSERT_TRUE(start->isEnabled());
  auto* controller = window.trialController();
  QSignalSpy shown(controller, &eiha::app::LiveTrialController::stepsShownChanged);
  QSignalSpy finished(controller, &eiha::app::LiveTrialController::trialFinished);
  QTest::mouseClick(start, Qt::LeftButton);
  ASSERT_TRUE(controller->isRunning());
  EXPECT_FALSE(controls->startAction()->isEnabled());

  // 300 steps = 30 s of trial time.
  while (controller->stepsShown() < 300) ASSERT_TRUE(shown.wait(20000)) << "no progress";
  const qint64 steps = controller->stepsShown();
  // Every step gives one sample to each score graph, in the same batch as the state.
  EXPECT_EQ(run->scores()->sampleCount(), steps);
  EXPECT_FALSE(run->timeline()->blocks().empty());
  EXPECT_GT(run->map()->pointCount(), 0u);
  EXPECT_TRUE(run->robotCamera()->hasImage());
  EXPECT_TRUE(run->scene()->hasImage());
  EXPECT_EQ(run->pose()->jointAngles().size(), 38u);
  EXPECT_FALSE(run->pose()->actionName().isEmpty());
  EXPECT_FALSE(controls->elapsedText().isEmpty());
  EXPECT_TRUE(window.statusStrip()->deviceText(QStringLiteral("simulation")).endsWith(QStringLiteral("live")));

  QTest::mouseClick(buttonOf(controls, controls->stopAction()), Qt::LeftButton);
  ASSERT_TRUE(finished.count() > 0 || finished.wait(30000));
  const qint64 trialId = finished.first().at(2).toLongLong();
  ASSERT_GT(trialId, 0);
  EXPECT_FALSE(controller->isRunning());
  EXPECT_TRUE(controls->startAction()->isEnabled());
  const qint64 finalSteps = controller->stepsShown();
  EXPECT_GE(finalSteps, steps);

  // The database holds the complete record: ended, every step as a frame.
  {
    eiha::sessions::Database database;
    eiha::sessions::StoreOptions options;
    options.recoverInterrupted = false;
    ASSERT_TRUE(database.open(databasePath_.toStdString(), options).ok());
    const auto trial = eiha::sessions::TrialDao(database.connection()).get(trialId);
    EXPECT_EQ(trial.status, "complete");  // the researcher's stop completes the trial
    EXPECT_TRUE(trial.endedAt.has_value());
    // The outcome is computed as at the limit: both games with their learned flag.
    ASSERT_TRUE(trial.outcomeJson.has_value());
    EXPECT_NE(trial.outcomeJson->find("\"peekaboo\""), std::string::npos) << *trial.outcomeJson;
    EXPECT_NE(trial.outcomeJson->find("\"drumming\""), std::string::npos) << *trial.outcomeJson;
    EXPECT_EQ(trial.seed, 7u);
    EXPECT_EQ(eiha::sessions::FrameDao(database.connection()).frameCount(trialId), finalSteps);
  }
  // ... and is listed in the browser.
  auto* browser = window.explorePage()->browser();
  ASSERT_TRUE(eiha::app::testing::waitForList(browser));  // read on a loader thread after the trial
  EXPECT_EQ(browser->trialCount(), 1);
  EXPECT_EQ(browser->text(trialId, eiha::app::SessionBrowser::StatusColumn), QStringLiteral("complete"));
  EXPECT_FALSE(browser->text(trialId, eiha::app::SessionBrowser::LearnedColumn).isEmpty());
  EXPECT_EQ(browser->text(trialId, eiha::app::SessionBrowser::ConditionColumn), QStringLiteral("stm"));

  // Explore: the frame shown for a chosen time.
  auto* explore = window.explorePage();
  QSignalSpy loaded(explore, &eiha::app::ExplorePage::trialLoaded);
  window.setMode(MainWindow::Mode::Explore);
  explore->openTrial(trialId);
  ASSERT_TRUE(loaded.wait(30000));
  ASSERT_NE(explore->data(), nullptr);
  EXPECT_EQ(static_cast<qint64>(explore->data()->frames.size()), finalSteps);
  explore->slider()->setValue(123);  // 12.3 s at 10 frames per second
  EXPECT_DOUBLE_EQ(explore->time_s(), 12.3);
  // The recorded frame shown is the last one at or before 12.3 s (frames are 100 ms apart).
  const auto& frames = explore->data()->frames;
  const auto shownFrame =
      std::find_if(frames.begin(), frames.end(), [&](const auto& f) { return f.step == explore->shownStep(); });
  ASSERT_NE(shownFrame, frames.end());
  EXPECT_LE(shownFrame->t_ms, 12300);
  EXPECT_GT(shownFrame->t_ms, 12200);
  // The camera view states the recorded face_detected of that frame (its box is not recorded).
  const size_t faceIndex = eiha::core::SensorLayout::paperDefault().require("face_detected");
  ASSERT_TRUE(explore->camera()->faceDetected().has_value());
  EXPECT_EQ(*explore->camera()->faceDetected(), shownFrame->raw[faceIndex] == 1.0f);
  EXPECT_GT(explore->map()->pointCount(), 0u);
  EXPECT_EQ(explore->table()->rowCount(), static_cast<int>(explore->map()->pointCount()));
  EXPECT_EQ(explore->scores()->sampleCount(), finalSteps);
  // The camera shows the recorded video frame taken at or just before 12.3 s,
  // decoded here independently.
  ASSERT_FALSE(explore->data()->robotVideoPath.isEmpty());
  const auto& times = explore->data()->robotVideoFrameTimes;
  size_t expected = 0;
  for (size_t i = 0; i < times.size(); ++i)
    if (times[i] <= 12300) expected = i;
  ASSERT_TRUE(explore->shownVideoFrame().has_value());
  EXPECT_EQ(*explore->shownVideoFrame(), expected);
  // Decoded on the reader thread: shown once it arrives.
  ASSERT_TRUE(QTest::qWaitFor([&] { return explore->displayedVideoFrame() == expected; }, 10000));
  cv::VideoCapture video(explore->data()->robotVideoPath.toStdString());
  ASSERT_TRUE(video.isOpened());
  cv::Mat bgr;
  for (size_t i = 0; i <= expected; ++i) ASSERT_TRUE(video.read(bgr));
  const QImage image = explore->camera()->image();
  ASSERT_EQ(image.width(), bgr.cols);
  ASSERT_EQ(image.height(), bgr.rows);
  const cv::Vec3b centre = bgr.at<cv::Vec3b>(bgr.rows / 2, bgr.cols / 2);
  const QColor pixel = image.pixelColor(bgr.cols / 2, bgr.rows / 2);
  EXPECT_NEAR(pixel.blue(), centre[0], 2);
  EXPECT_NEAR(pixel.green(), centre[1], 2);
  EXPECT_NEAR(pixel.red(), centre[2], 2);
}

TEST_F(WorkbenchWindow, SetupNamesABadParameterAndBlocksTheStart) {
  MainWindow window;
  auto* setup = window.runPage()->setup();
  auto* controls = window.runPage()->controls();
  setup->setDatabasePath(databasePath_);
  ASSERT_TRUE(setup->isValid()) << setup->problems().join('\n').toStdString();
  EXPECT_EQ(setup->parameterText(QStringLiteral("stm.mem_length_s")), QStringLiteral("4"));  // STM preset: 4 s

  ASSERT_TRUE(setup->setParameterText(QStringLiteral("stm.mem_length_s"), QStringLiteral("-1")));
  EXPECT_FALSE(setup->isValid());
  ASSERT_EQ(setup->problems().size(), 1);
  EXPECT_EQ(setup->problems().first(), QStringLiteral("stm.mem_length_s must be > 0 s (got -1)"));
  EXPECT_TRUE(setup->problemLabel()->text().contains(QStringLiteral("stm.mem_length_s")));
  EXPECT_FALSE(controls->startAction()->isEnabled());
  controls->startAction()->trigger();
  EXPECT_FALSE(window.trialController()->isRunning());

  ASSERT_TRUE(setup->setParameterText(QStringLiteral("experience.horizon"), QStringLiteral("twenty")));
  EXPECT_TRUE(setup->problems().contains(QStringLiteral("experience.horizon must be a number (got \"twenty\")")))
      << setup->problems().join('\n').toStdString();

  setup->setParameterText(QStringLiteral("stm.mem_length_s"), QStringLiteral("1"));
  setup->setParameterText(QStringLiteral("experience.horizon"), QStringLiteral("20"));
  EXPECT_TRUE(setup->isValid());
  EXPECT_TRUE(controls->startAction()->isEnabled());
  const auto request = setup->request();
  ASSERT_TRUE(request.has_value());
  EXPECT_DOUBLE_EQ(request->parameters.stm.memLength_s, 1.0);
  EXPECT_EQ(request->info.condition, "custom");  // edited away from the STM preset

  // Choosing the truncated preset loads its 1 s memory.
  setup->setCondition(QStringLiteral("truncated"));
  EXPECT_EQ(setup->parameterText(QStringLiteral("stm.mem_length_s")), QStringLiteral("1"));
  EXPECT_EQ(setup->request()->info.condition, "truncated");
}

// The partner and robot timing chosen in the setup reach the trial: the recorded trial's
// sources name them (TrialRunner writes simulation.partner and simulation.robot_profile).
// Both choices are locked while the trial runs, like the rest of the setup.
TEST_F(WorkbenchWindow, PartnerAndRobotTimingChoicesReachTheTrial) {
  MainWindow window;
  window.show();
  auto* run = window.runPage();
  auto* setup = run->setup();
  auto* controls = run->controls();
  setup->setDatabasePath(databasePath_);
  setup->setSeed(3);

  // The choices as a researcher sees them; defaults: the trained teacher, iCub timing.
  auto* partner = setup->findChild<QComboBox*>(QStringLiteral("partnerCombo"));
  auto* timing = setup->findChild<QComboBox*>(QStringLiteral("robotTimingCombo"));
  ASSERT_NE(partner, nullptr);
  ASSERT_NE(timing, nullptr);
  ASSERT_EQ(partner->count(), 2);
  EXPECT_EQ(partner->itemText(0), QStringLiteral("Teacher (trained)"));
  EXPECT_EQ(partner->itemText(1), QStringLiteral("Naive"));
  ASSERT_EQ(timing->count(), 2);
  EXPECT_EQ(timing->itemText(0), QStringLiteral("iCub"));
  EXPECT_EQ(timing->itemText(1), QStringLiteral("Fast"));
  EXPECT_EQ(setup->partner(), eiha::devices::PartnerProfile::Teacher);
  EXPECT_EQ(setup->robotProfile(), QStringLiteral("icub"));
  {
    const auto request = setup->request();
    ASSERT_TRUE(request.has_value());
    EXPECT_EQ(request->partner, eiha::devices::PartnerProfile::Teacher);
    EXPECT_EQ(request->robotProfile, "icub");
  }
  // The condition lists the six presets.
  auto* condition = setup->findChild<QComboBox*>(QStringLiteral("conditionCombo"));
  ASSERT_NE(condition, nullptr);
  QStringList presets;
  for (int i = 0; i < condition->count(); ++i) presets << condition->itemData(i).toString();
  EXPECT_EQ(presets, (QStringList{"stm", "truncated", "none", "original-stm", "original-truncated", "original-none"}));

  partner->setCurrentIndex(1);
  timing->setCurrentIndex(1);
  EXPECT_EQ(setup->partner(), eiha::devices::PartnerProfile::Naive);
  EXPECT_EQ(setup->robotProfile(), QStringLiteral("fast"));
  auto* speed = controls->findChild<QComboBox*>(QStringLiteral("speedCombo"));
  ASSERT_NE(speed, nullptr);
  speed->setCurrentIndex(speed->count() - 1);  // as fast as possible

  auto* controller = window.trialController();
  QSignalSpy shown(controller, &eiha::app::LiveTrialController::stepsShownChanged);
  QSignalSpy finished(controller, &eiha::app::LiveTrialController::trialFinished);
  QTest::mouseClick(buttonOf(controls, controls->startAction()), Qt::LeftButton);
  ASSERT_TRUE(controller->isRunning());
  EXPECT_FALSE(partner->isEnabled());
  EXPECT_FALSE(timing->isEnabled());
  EXPECT_FALSE(condition->isEnabled());
  while (controller->stepsShown() < 50) ASSERT_TRUE(shown.wait(20000)) << "no progress";
  QTest::mouseClick(buttonOf(controls, controls->stopAction()), Qt::LeftButton);
  ASSERT_TRUE(finished.count() > 0 || finished.wait(30000));
  EXPECT_TRUE(partner->isEnabled());
  EXPECT_TRUE(timing->isEnabled());
  const qint64 trialId = finished.first().at(2).toLongLong();
  ASSERT_GT(trialId, 0);

  eiha::sessions::Database database;
  eiha::sessions::StoreOptions options;
  options.recoverInterrupted = false;
  ASSERT_TRUE(database.open(databasePath_.toStdString(), options).ok());
  const auto trial = eiha::sessions::TrialDao(database.connection()).get(trialId);
  EXPECT_NE(trial.sourcesJson.find("\"partner\":\"naive\""), std::string::npos) << trial.sourcesJson;
  EXPECT_NE(trial.sourcesJson.find("\"robot_profile\":\"fast\""), std::string::npos) << trial.sourcesJson;
}

TEST_F(WorkbenchWindow, LayoutAndChoicesAreRestoredAfterARestart) {
  {
    MainWindow window;
    window.show();
    window.setMode(MainWindow::Mode::Explore);
    window.runPage()->controls()->setSpeed(5.0);
    window.runPage()->controls()->setTimeLimitMinutes(7);
    window.runPage()->setup()->setCondition(QStringLiteral("original-none"));
    window.runPage()->setup()->setPartner(eiha::devices::PartnerProfile::Naive);
    window.runPage()->setup()->setRobotProfile(QStringLiteral("fast"));
    QDockWidget* drum = window.runPage()->findChild<QDockWidget*>(QStringLiteral("drumDock"));
    ASSERT_NE(drum, nullptr);
    drum->hide();
    window.close();  // saves the settings
  }
  MainWindow window;
  window.show();
  EXPECT_EQ(window.mode(), MainWindow::Mode::Explore);
  EXPECT_EQ(window.runPage()->controls()->speed(), 5.0);
  EXPECT_EQ(window.runPage()->controls()->timeLimitMinutes(), 7);
  EXPECT_EQ(window.runPage()->setup()->condition(), QStringLiteral("original-none"));
  EXPECT_EQ(window.runPage()->setup()->partner(), eiha::devices::PartnerProfile::Naive);
  EXPECT_EQ(window.runPage()->setup()->robotProfile(), QStringLiteral("fast"));
  EXPECT_EQ(window.runPage()->setup()->parameterText(QStringLiteral("layout.bins")), QStringLiteral("5"));
  QDockWidget* drum = window.runPage()->findChild<QDockWidget*>(QStringLiteral("drumDock"));
  ASSERT_NE(drum, nullptr);
  EXPECT_TRUE(drum->isHidden());
  QDockWidget* scores = window.runPage()->findChild<QDockWidget*>(QStringLiteral("scoresDock"));
  ASSERT_NE(scores, nullptr);
  EXPECT_FALSE(scores->isHidden());
}

}  // namespace

// The window's program answers --help and --version on a machine without a
// display (no DISPLAY, no WAYLAND_DISPLAY, no platform chosen), as the README promises.
TEST(WorkbenchProgram, HelpAndVersionNeedNoDisplay) {
  const QString program = QStringLiteral(EIHA_BINARY_DIR "/app/eiha-workbench");
  if (!QFile::exists(program)) GTEST_SKIP() << "eiha-workbench not built";
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY"}) env.remove(name);
  for (const QString& option : {QStringLiteral("--help"), QStringLiteral("--version")}) {
    QProcess process;
    process.setProcessEnvironment(env);
    process.start(program, {option});
    ASSERT_TRUE(process.waitForFinished(30000)) << option.toStdString();
    EXPECT_EQ(process.exitStatus(), QProcess::NormalExit) << option.toStdString();
    EXPECT_EQ(process.exitCode(), 0) << option.toStdString() << ": " << process.readAllStandardError().toStdString();
    const QString out = QString::fromUtf8(process.readAllStandardOutput());
    EXPECT_TRUE(out.contains(option == QLatin1String("--help") ? QStringLiteral("Usage:") : QStringLiteral("eiha-workbench ")))
        << option.toStdString() << ": " << out.toStdString();
  }
}
