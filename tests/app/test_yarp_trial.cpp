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
#include "app/runtime/trial_runner.h"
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

  TrialRunnerConfig config;
  config.timeLimit_s = 3.0;
  config.stopWhenBothLearned = false;
  config.realTime = true;
  config.extraSources = DeviceSources::sharedFrameSources(devices);
  config.robotBody = DeviceSources::sharedRobotBody(devices);
  TrialRunner trial(config);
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

namespace {

/// A robot body whose every action takes 700 ms of wall time, whatever the action:
/// unlike any duration of the simulated iCub.
class SevenHundredMillisecondBody : public eiha::devices::RobotBody {
 public:
  std::vector<double> jointAngles_deg() const override { return std::vector<double>(38, 0.0); }
  void execute(eiha::core::ActionId action) override {
    current_ = action;
    started_ = std::chrono::steady_clock::now();
  }
  bool actionFinished() const override {
    return !current_ || std::chrono::steady_clock::now() - started_ >= std::chrono::milliseconds(700);
  }
  std::optional<eiha::core::ActionId> currentAction() const override {
    return actionFinished() ? std::nullopt : current_;
  }

 private:
  std::optional<eiha::core::ActionId> current_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace

TEST_F(YarpTrialTest, TheTrialsActionEndsAreTheRealRobotsAndTheSimulatedOnesAreKeptApart) {
  TrialRunnerConfig config;
  config.timeLimit_s = 4.0;
  config.robotProfile = "fast";  // simulated actions shorter than the real body's 700 ms
  config.stopWhenBothLearned = false;
  config.realTime = true;
  config.robotBody = std::make_shared<SevenHundredMillisecondBody>();
  TrialRunner trial(config);
  trial.runToEnd();
  // Each action_end follows its action_start by the real body's 700 ms, seen at the first
  // 10 Hz frame after it: 700 or 800 ms later (a frame late under load at most: 900).
  std::optional<int64_t> started_ms;
  int ends = 0;
  for (const auto& e : trial.events()) {
    if (e.kind == "action_start") {
      EXPECT_FALSE(started_ms) << "an action started at " << e.t_ms << " before the last one ended";
      started_ms = e.t_ms;
    } else if (e.kind == "action_end") {
      ASSERT_TRUE(started_ms) << "action_end at " << e.t_ms << " without an action running";
      EXPECT_GE(e.t_ms - *started_ms, 700) << e.t_ms;
      EXPECT_LE(e.t_ms - *started_ms, 900) << e.t_ms;
      EXPECT_EQ(e.detail.rfind(R"({"action":")", 0), 0u) << e.detail;
      started_ms.reset();
      ++ends;
    }
  }
  // 4 s of trial and actions of 0.7-0.9 s, the next chosen in the frame the last one ended.
  EXPECT_GE(ends, 2);
  // The simulated body's own ends are recorded under their own name, never as action_end.
  EXPECT_TRUE(std::any_of(trial.events().begin(), trial.events().end(),
                          [](const auto& e) { return e.kind == "sim_action_end"; }));
}
