// The drum device: audio-file replay on the trial clock, live MIDI and audio where available.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <QTemporaryDir>

#include "core/sensor_layout.h"
#include "devices/drum_source.h"
#include "devices/drum_track.h"
#include "tests/devices/support_wait.h"

using namespace eiha::devices;
using eiha::devices::testing::waitForState;

TEST(DrumSource, FileOnsetsBecomeBeatsOnTheTrialClock) {
  if (!std::filesystem::exists(DrumTrackSpec{}.kitDir)) GTEST_SKIP() << "hydrogen-data not installed";
  DrumTrackSpec spec;
  spec.seed = 21;
  spec.duration_s = 12.0;
  spec.tempoStart_bpm = 90.0;
  spec.tempoEnd_bpm = 150.0;
  const DrumTrack track = buildDrumTrack(spec);
  QTemporaryDir dir;
  const std::string path = dir.filePath("drums.wav").toStdString();
  writeWav(track, path);

  DrumConfig config;
  config.kind = DrumConfig::Kind::File;
  config.name = path;
  DrumSource drum(config);
  drum.start(SessionClock());
  ASSERT_TRUE(waitForState(drum, DeviceState::Live)) << drum.lastReason();

  const auto layout = eiha::core::SensorLayout::paperDefault();
  const size_t beatIndex = layout.require("beat_detected");
  std::vector<eiha::core::TrialEvent> events;
  int framesWithBeat = 0;
  int framesWithHit = 0;
  // 10 Hz frames over the whole track (trial time, not wall time).
  for (int64_t t = 0; t <= 12000; t += 100) {
    eiha::core::SensorimotorFrame frame;
    frame.values.assign(layout.size(), eiha::core::SensorimotorFrame::missing());
    drum.sample(t, layout, frame, events);
    if (frame.values[beatIndex] == 1.0) ++framesWithBeat;
    ASSERT_TRUE(frame.values[beatIndex] == 0.0 || frame.values[beatIndex] == 1.0);
    // Independently: does a true hit fall in (t - 100, t]? (hits are >= 400 ms apart)
    for (double hit : track.hitTimes_s) {
      if (hit * 1000.0 > t - 100 && hit * 1000.0 <= t) {
        ++framesWithHit;
        break;
      }
    }
  }
  int beatEvents = 0;
  for (const auto& event : events) beatEvents += event.kind == "beat";
  EXPECT_EQ(beatEvents, static_cast<int>(drum.beats()));
  // Within +-2 of the truth (onsets near a frame border may fall either side).
  EXPECT_NEAR(beatEvents, static_cast<int>(track.hitTimes_s.size()), 2);
  EXPECT_NEAR(framesWithBeat, framesWithHit, 3);
}

TEST(DrumSource, MissingAudioFileIsLostNamingIt) {
  DrumConfig config;
  config.kind = DrumConfig::Kind::File;
  config.name = "/nonexistent/drums.wav";
  DrumSource drum(config);
  drum.start(SessionClock());
  ASSERT_TRUE(waitForState(drum, DeviceState::Lost));
  EXPECT_NE(drum.lastReason().find("/nonexistent/drums.wav"), std::string::npos);
}

TEST(DrumSource, LiveMidiPort) {
  std::vector<std::string> ports;
  try {
    ports = listMidiInputPorts();
  } catch (const std::exception& error) {
    GTEST_SKIP() << "no live MIDI test on this machine: " << error.what();
  }
  if (ports.empty()) GTEST_SKIP() << "no live MIDI test on this machine: the MIDI system has no input ports";
  DrumConfig config;
  config.kind = DrumConfig::Kind::Midi;
  config.name = ports.front();
  DrumSource drum(config);
  drum.start(SessionClock());
  EXPECT_TRUE(waitForState(drum, DeviceState::Live)) << drum.lastReason();
}

TEST(DrumSource, UnknownMidiPortIsLost) {
  try {
    listMidiInputPorts();
  } catch (const std::exception& error) {
    // Without a MIDI system the source must still come up as lost, with the reason.
    DrumConfig config;
    config.kind = DrumConfig::Kind::Midi;
    config.name = "no such drum";
    DrumSource drum(config);
    drum.start(SessionClock());
    ASSERT_TRUE(waitForState(drum, DeviceState::Lost));
    EXPECT_NE(drum.lastReason().find("MIDI"), std::string::npos);
    return;
  }
  DrumConfig config;
  config.kind = DrumConfig::Kind::Midi;
  config.name = "no such drum 12345";
  DrumSource drum(config);
  drum.start(SessionClock());
  ASSERT_TRUE(waitForState(drum, DeviceState::Lost));
  EXPECT_NE(drum.lastReason().find("no such drum 12345"), std::string::npos);
}

TEST(DrumSource, LiveAudioInput) {
  if (listAudioInputs().empty()) GTEST_SKIP() << "no live audio test on this machine: no audio input device";
  DrumConfig config;
  config.kind = DrumConfig::Kind::Audio;
  DrumSource drum(config);
  drum.start(SessionClock());
  EXPECT_TRUE(waitForState(drum, DeviceState::Live)) << drum.lastReason();
}
