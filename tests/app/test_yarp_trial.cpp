// A trial on the real robot over YARP, against the in-test control boards on 127.0.0.1:
// the window's Robot choice, the emergency stop key, and a robot that vanishes mid-trial.

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTest>
#include <thread>

#include "app/runtime/device_sources.h"
#include "app/runtime/simulated_trial.h"
#include "app/workbench/robot_choice_widget.h"
#include "app/workbench/run_page.h"
#include "app/workbench/trial_setup_panel.h"
#include "tests/app/support_workbench_fixture.h"
// The YARP peer of the device tests (one translation unit, linked only here).
#include "tests/devices/support_yarp_peer.cpp"  // NOLINT(bugprone-suspicious-include)

using namespace eiha::app;
using eiha::devices::testing::BoardMode;
using eiha::devices::testing::PeerControlBoard;
using eiha::devices::testing::PeerNameServer;

namespace {

class YarpTrialTest : public eiha::app::testing::WorkbenchTest {};

}  // namespace

TEST_F(YarpTrialTest, TheSetupOffersTheRealRobotWithItsNameServer) {
  RunPage page;
  page.resize(1400, 900);
  TrialSetupPanel* setup = page.setup();
  RobotChoiceWidget* robot = setup->robotChoice();
  ASSERT_NE(robot, nullptr);
  setup->setDatabasePath(databasePath_);
  EXPECT_FALSE(robot->real());
  robot->set(true, QStringLiteral("yarp://10.0.0.1:99999/icub"));
  EXPECT_FALSE(setup->isValid());
  const QStringList problems = setup->problems();
  ASSERT_FALSE(problems.isEmpty());
  EXPECT_TRUE(problems.back().startsWith(QLatin1String("robot: "))) << problems.back().toStdString();
  EXPECT_TRUE(problems.back().contains(QLatin1String("99999"))) << problems.back().toStdString();
  robot->set(true, QStringLiteral("yarp://10.0.0.1:10001/icubSim"), eiha::devices::yarp::YarpDialect::V4);
  EXPECT_TRUE(setup->isValid()) << setup->problems().join('\n').toStdString();
  EXPECT_TRUE(setup->usesRealSources());
  const auto request = setup->request();
  ASSERT_TRUE(request);
  ASSERT_TRUE(request->devices.robot);
  EXPECT_EQ(request->devices.robot->nameServer.host, "10.0.0.1");
  EXPECT_EQ(request->devices.robot->nameServer.port, 10001);
  EXPECT_EQ(request->devices.robot->robotPrefix, "/icubSim");
  EXPECT_EQ(request->devices.robot->dialect, eiha::devices::yarp::YarpDialect::V4);
  ASSERT_TRUE(request->devices.robotCamera);
  EXPECT_EQ(request->devices.robotCamera->port, "/icubSim/cam/left");
  EXPECT_NE(request->info.sourcesJson.find(R"("robot":"yarp://10.0.0.1:10001/icubSim")"), std::string::npos)
      << request->info.sourcesJson;
  page.show();
  QApplication::processEvents();
  page.grab().save(QStringLiteral(EIHA_BINARY_DIR "/yarp_robot_setup.png"));
}

TEST_F(YarpTrialTest, EscInRunModeAsksForTheEmergencyStop) {
  RunPage page;
  page.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&page));
  QSignalSpy stops(&page, &RunPage::emergencyStopRequested);
  page.setup()->setFocus();
  QTest::keyClick(page.setup(), Qt::Key_Escape);
  EXPECT_EQ(stops.count(), 1);
}

TEST_F(YarpTrialTest, ARobotThatVanishesMidTrialIsRecordedAndTheTrialGoesOn) {
  PeerNameServer names;
  auto board = std::make_unique<PeerControlBoard>(names);
  DeviceSourceSpec spec;
  spec.robot =
      parseYarpRobotSpec("yarp://127.0.0.1:" + std::to_string(names.port()), eiha::devices::yarp::YarpDialect::V3);
  spec.robot->rpcTimeout_ms = 300;
  spec.robot->pollInterval_ms = 10;
  auto devices = std::make_shared<DeviceSources>(spec);
  ASSERT_NE(devices->robotBody(), nullptr);
  waitForRobot(*devices->robotBody(), 5000);
  moveRobotToRest(*devices->robotBody());

  SimulatedTrialConfig config;
  config.timeLimit_s = 3.0;
  config.stopWhenBothLearned = false;
  config.realTime = true;
  config.extraSources = DeviceSources::sharedFrameSources(devices);
  config.robotBody = DeviceSources::sharedRobotBody(devices);
  SimulatedTrial trial(config);
  std::thread vanish([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    board->shutdown();
  });
  const TrialEnd end = trial.runToEnd();
  vanish.join();
  EXPECT_EQ(end.status, "complete");
  EXPECT_EQ(trial.framesStepped(), 31);  // 0 .. 3000 ms at 10 Hz: the trial ran to its limit
  const auto& events = trial.events();
  const auto lost = std::find_if(events.begin(), events.end(), [](const auto& e) { return e.kind == "device_lost"; });
  ASSERT_NE(lost, events.end());
  EXPECT_NE(lost->detail.find("robot"), std::string::npos) << lost->detail;
  EXPECT_GE(lost->t_ms, 1400);
  EXPECT_NE(trial.info().sourcesJson.find(R"("robot":"real")"), std::string::npos) << trial.info().sourcesJson;
  // Actions the agent chose before the loss reached the robot.
  const auto requests = board->requests();
  EXPECT_TRUE(std::any_of(requests.begin(), requests.end(),
                          [](const std::string& r) { return r.find(": get don ") != std::string::npos; }));
}
