// Replay of a Pupil Player gaze_positions.csv export with its scene video.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <QTemporaryDir>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/sensor_layout.h"
#include "devices/gaze_csv_replay.h"
#include "tests/devices/support_wait.h"

using namespace eiha::devices;

TEST(GazeCsvReplay, AttentionFollowsTheRecordedGazeOverTheSceneFace) {
  QTemporaryDir dir;
  // Scene video: 3 frames of messi5.jpg (face by eye at x 222..262, y 92..130 of 548x342).
  const cv::Mat scene = cv::imread(std::string(EIHA_TEST_DATA_DIR) + "/faces/messi5.jpg");
  const std::string video = dir.filePath("world.avi").toStdString();
  {
    cv::VideoWriter writer(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, scene.size());
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 3; ++i) writer.write(scene);
  }
  const std::string csv = dir.filePath("gaze_positions.csv").toStdString();
  {
    std::ofstream out(csv);
    out << "gaze_timestamp,world_index,confidence,norm_pos_x,norm_pos_y,base_data\n";
    // t = 0 s: on the face (242/548, 1 - 111/342); t = 0.2 s: far corner;
    // t = 0.4 s: on the face but confidence 0.2 (ignored); t = 0.6 s: on the face.
    out << "5000.0,0,0.95," << 242.0 / 548 << "," << 1 - 111.0 / 342 << ",\"x y\"\n";
    out << "5000.2,1,0.95,0.95,0.05,\n";
    out << "5000.4,1,0.2," << 242.0 / 548 << "," << 1 - 111.0 / 342 << ",\n";
    out << "5000.6,2,0.9," << 242.0 / 548 << "," << 1 - 111.0 / 342 << ",\n";
  }
  GazeReplayConfig config;
  config.csvPath = csv;
  config.sceneVideoPath = video;
  GazeCsvReplaySource replay(config);
  replay.start(SessionClock());
  ASSERT_TRUE(eiha::devices::testing::waitForState(replay, DeviceState::Live)) << replay.lastReason();
  ASSERT_TRUE(eiha::devices::testing::waitUntil([&] { return replay.sceneFramesAnalysed() >= 3; }));

  const auto layout = eiha::core::SensorLayout::paperDefault();
  const size_t attention = layout.require("attention");
  auto at = [&](int64_t t_ms) {
    eiha::core::SensorimotorFrame frame;
    frame.values.assign(layout.size(), 0.0);
    std::vector<eiha::core::TrialEvent> events;
    replay.sample(t_ms, layout, frame, events);
    return frame.values[attention];
  };
  EXPECT_EQ(at(0), 1.0);
  EXPECT_EQ(at(200), 0.0);
  EXPECT_EQ(at(400), 0.0);  // low confidence row ignored: still the previous value
  EXPECT_EQ(at(600), 1.0);
  EXPECT_TRUE(std::isnan(at(800)));  // past the end of the recording
}

TEST(GazeCsvReplay, MissingColumnIsNamed) {
  QTemporaryDir dir;
  const std::string csv = dir.filePath("gaze.csv").toStdString();
  std::ofstream(csv) << "gaze_timestamp,confidence,norm_pos_x,norm_pos_y\n1,1,0.5,0.5\n";
  try {
    readGazeCsv(csv);
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("world_index"), std::string::npos);
  }
}
