// The simulated trial runner: observer protocol, determinism, time limit, overrides, rendering.
#include <gtest/gtest.h>

#include <regex>

#include "app/runtime/experiment.h"
#include "app/runtime/trial_runner.h"

using namespace eiha::app;

namespace {

struct Collector : TrialObserver {
  std::vector<std::string> calls;
  std::vector<eiha::core::TrialEvent> events;
  std::vector<eiha::core::AgentSnapshot> snapshots;
  std::vector<std::pair<std::string, cv::Size>> videos;
  std::optional<TrialEnd> end;
  void trialStarted(const TrialInfo& info, const eiha::core::SensorLayout& layout) override {
    calls.push_back("started " + info.condition + " " + std::to_string(layout.size()));
  }
  void agentStepped(const eiha::core::AgentSnapshot& s) override { snapshots.push_back(s); }
  void eventHappened(const eiha::core::TrialEvent& e) override { events.push_back(e); }
  void trialEnded(const TrialEnd& e) override {
    calls.push_back("ended " + e.status);
    end = e;
  }
  void videoFrame(const std::string& kind, int64_t, const cv::Mat& bgr) override {
    videos.emplace_back(kind, bgr.size());
  }
  /// Number of video frames of `kind`, each expected to be of `size`.
  int videosOf(const std::string& kind, cv::Size size) const {
    int n = 0;
    for (const auto& [k, s] : videos) {
      if (k != kind) continue;
      ++n;
      EXPECT_EQ(s, size) << kind;
    }
    return n;
  }
};

TrialRunnerConfig shortTrial(double seconds, uint64_t seed, const std::string& condition = "stm") {
  TrialRunnerConfig c = trialConfigFor(condition, seed, seconds / 60.0, eiha::devices::SimPerception::Truth);
  return c;
}

std::vector<std::string> lines(const std::vector<eiha::core::TrialEvent>& events) {
  std::vector<std::string> out;
  for (const auto& e : events)
    out.push_back(std::to_string(e.t_ms) + " " + e.kind + " " + e.detail + " " + std::to_string(e.value));
  return out;
}

}  // namespace

// 30 s at 10 Hz: frames at 0, 100, ..., 30000 ms = 301 agent steps; the trial ends at 30000 ms.
TEST(TrialRunner, RunsToTheTimeLimitAndNotifiesInOrder) {
  TrialRunner trial(shortTrial(30, 3));
  Collector c;
  trial.addObserver(&c);
  const TrialEnd end = trial.runToEnd();
  ASSERT_EQ(c.calls.size(), 2u);
  EXPECT_EQ(c.calls.front(), "started stm 107");
  EXPECT_EQ(c.calls.back(), "ended complete");
  EXPECT_EQ(c.snapshots.size(), 301u);
  EXPECT_EQ(c.snapshots.back().t_ms, 30000);
  EXPECT_EQ(end.endedAt_ms, 30000);
  EXPECT_FALSE(trial.stepFrame());
  for (size_t i = 1; i < c.events.size(); ++i) EXPECT_LE(c.events[i - 1].t_ms, c.events[i].t_ms) << i;
  // Every action that started is announced with its name; the first at t = 0 (the robot starts idle).
  ASSERT_FALSE(c.events.empty());
  const auto firstAction =
      std::find_if(c.events.begin(), c.events.end(), [](const auto& e) { return e.kind == "action_start"; });
  ASSERT_NE(firstAction, c.events.end());
  EXPECT_EQ(firstAction->t_ms, 0);
  EXPECT_TRUE(std::regex_match(firstAction->detail, std::regex(R"(\{"action":"[a-z-]+"\})")));
  EXPECT_TRUE(std::regex_match(
      end.outcomeJson, std::regex(R"(\{"peekaboo": \{"learned": (true|false), "learning_time_s": ([0-9.]+|null)\}, )"
                                  R"("drumming": \{"learned": (true|false), "learning_time_s": ([0-9.]+|null)\}\})")));
  EXPECT_TRUE(c.videos.empty());  // truth mode renders no full images by default
  EXPECT_EQ(trial.jointAngles_deg().size(), 38u);
}

TEST(TrialRunner, SameSeedSameTrialDifferentSeedDifferentTrial) {
  auto run = [](uint64_t seed) {
    TrialRunner trial(shortTrial(60, seed));
    Collector c;
    trial.addObserver(&c);
    trial.runToEnd();
    std::vector<std::string> out = lines(c.events);
    for (const auto& s : c.snapshots) out.push_back(std::to_string(s.reward) + " " + std::to_string(s.experienceCount));
    out.push_back(c.end->outcomeJson);
    return out;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

// The outcome is the turn analysis of the logged events.
TEST(TrialRunner, OutcomeMatchesAnalysisOfTheLoggedEvents) {
  TrialRunner trial(shortTrial(120, 2));
  Collector c;
  trial.addObserver(&c);
  trial.runToEnd();
  const auto analysis = eiha::core::analyseTurns(eiha::core::InteractionLog::fromEvents(c.events));
  EXPECT_EQ(eiha::core::outcomeJson(analysis), c.end->outcomeJson);
  EXPECT_GT(analysis.outcome(eiha::core::Behaviour::Peekaboo).robotTurns +
                analysis.outcome(eiha::core::Behaviour::Drumming).robotTurns + static_cast<int>(c.events.size()),
            0);
}

namespace {
/// A live source that reports the partner as never looking at the robot.
struct NoAttention : eiha::devices::FrameSource {
  std::string name() const override { return "eye-tracker"; }
  std::vector<std::string> variables() const override { return {"attention"}; }
  void sample(int64_t, const eiha::core::SensorLayout& layout, eiha::core::SensorimotorFrame& frame,
              std::vector<eiha::core::TrialEvent>&) override {
    frame.values[layout.require("attention")] = 0.0;
  }
  eiha::devices::DeviceState state() const override { return eiha::devices::DeviceState::Live; }
};
}  // namespace

TEST(TrialRunner, ExtraSourcesOverrideSimulatedVariables) {
  TrialRunnerConfig config = shortTrial(20, 4);
  config.extraSources.push_back(std::make_shared<NoAttention>());
  TrialRunner trial(config);
  Collector c;
  trial.addObserver(&c);
  trial.runToEnd();
  const size_t attention = trial.agent().layout().require("attention");
  for (const auto& s : c.snapshots) EXPECT_EQ(s.raw[attention], 0.0);
  TrialRunner plain(shortTrial(20, 4));
  Collector p;
  plain.addObserver(&p);
  plain.runToEnd();
  double seen = 0;
  for (const auto& s : p.snapshots) seen += s.raw[attention];
  EXPECT_GT(seen, 0.0);  // the simulated partner does look at the robot
}

// Real perception: the Haar detector on rendered frames; both cameras are sent as video.
TEST(TrialRunner, RealPerceptionRendersAndSendsBothCameras) {
  TrialRunnerConfig config = trialConfigFor("stm", 5, 3.0 / 60.0, eiha::devices::SimPerception::Real);
  TrialRunner trial(config);
  Collector c;
  trial.addObserver(&c);
  trial.runToEnd();
  EXPECT_EQ(c.videosOf("robot_camera", cv::Size(320, 240)), 31);
  EXPECT_EQ(c.videosOf("scene_camera", cv::Size(640, 480)), 31);
  EXPECT_EQ(trial.robotCameraImage().size(), cv::Size(320, 240));
  EXPECT_TRUE(trial.robotFaceBox().has_value());
}

namespace {
/// A camera that delivers a new 160x120 image on every other frame, the first on frame 1.
struct EveryOtherFrameCamera : eiha::devices::FrameSource {
  int calls = 0;
  std::string name() const override { return "camera"; }
  std::vector<std::string> variables() const override { return {"face_detected"}; }
  void sample(int64_t, const eiha::core::SensorLayout&, eiha::core::SensorimotorFrame&,
              std::vector<eiha::core::TrialEvent>&) override {}
  eiha::devices::DeviceState state() const override { return eiha::devices::DeviceState::Live; }
  std::vector<std::string> replacesImageKinds() const override { return {"robot_camera"}; }
  void takeImages(std::vector<eiha::devices::SourceImage>& out) override {
    if (calls++ % 2 == 1) out.push_back({"robot_camera", 0, cv::Mat(120, 160, CV_8UC3, cv::Scalar(0, 0, 0))});
  }
};
}  // namespace

// A real camera's images go to the observers (the recorder's video) in place of the
// rendered robot camera from the first frame on, also before its first image; the
// rendered scene camera stays. 3 s = 31 frames: the camera delivers on frames 1, 3, ...,
// 29 = 15 images, and no rendered (320x240) robot-camera image is sent.
TEST(TrialRunner, RealCameraImagesReplaceTheRenderedOnes) {
  TrialRunnerConfig config = trialConfigFor("stm", 5, 3.0 / 60.0, eiha::devices::SimPerception::Real);
  config.extraSources.push_back(std::make_shared<EveryOtherFrameCamera>());
  TrialRunner trial(config);
  Collector c;
  trial.addObserver(&c);
  trial.runToEnd();
  EXPECT_EQ(c.videosOf("robot_camera", cv::Size(160, 120)), 15);
  EXPECT_EQ(c.videosOf("scene_camera", cv::Size(640, 480)), 31);
}

// The experiment's results do not depend on the number of worker threads.
TEST(Experiment, DeterministicAcrossJobs) {
  ExperimentConfig config;
  config.conditions = {"stm", "none"};
  config.trials = 2;
  config.minutes = 0.5;
  config.seed = 9;
  config.jobs = 1;
  const ExperimentResults one = runExperiment(config);
  config.jobs = 2;
  const ExperimentResults two = runExperiment(config);
  ASSERT_EQ(one.trials.size(), 4u);
  ASSERT_EQ(two.trials.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(one.trials[i].condition, two.trials[i].condition);
    EXPECT_EQ(one.trials[i].seed, two.trials[i].seed);
    EXPECT_EQ(one.trials[i].outcomeJson, two.trials[i].outcomeJson);
    EXPECT_EQ(one.trials[i].steps, two.trials[i].steps);
    EXPECT_EQ(one.trials[i].experiences, two.trials[i].experiences);
  }
  // Trial i of every condition uses the same derived seed.
  EXPECT_EQ(one.trials[0].seed, one.trials[2].seed);
  EXPECT_EQ(one.trials[0].seed, eiha::core::deriveSeed(9, 0));
}
