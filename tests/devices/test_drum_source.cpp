// The drum device: audio-file replay on the trial clock, live MIDI through a JACK server
// and live audio through a PulseAudio server, both started by the tests.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <memory>
#include <tuple>
#include <rtmidi/RtMidi.h>

#include "core/sensor_layout.h"
#include "devices/drum_source.h"
#include "tests/support/drum_track.h"
#include "tests/devices/support_sound_servers.h"
#include "tests/devices/support_wait.h"

using namespace eiha::devices;
using eiha::devices::testing::JackServer;
using eiha::devices::testing::PulseServer;
using eiha::devices::testing::waitForState;
using eiha::devices::testing::waitUntil;

namespace {

/// A synthesized drum track (tempo gliding from start to end) and the WAV file it is written to in `dir`.
struct WrittenTrack {
  DrumTrack track;
  std::string path;
};

WrittenTrack writeDrumTrack(const QTemporaryDir& dir, uint64_t seed, double duration_s, double tempoStart_bpm,
                            double tempoEnd_bpm) {
  DrumTrackSpec spec;
  spec.seed = seed;
  spec.duration_s = duration_s;
  spec.tempoStart_bpm = tempoStart_bpm;
  spec.tempoEnd_bpm = tempoEnd_bpm;
  WrittenTrack written{buildDrumTrack(spec), dir.filePath("drums.wav").toStdString()};
  writeWav(written.track, written.path);
  return written;
}

}  // namespace

TEST(DrumSource, FileOnsetsBecomeBeatsOnTheTrialClock) {
  if (!std::filesystem::exists(DrumTrackSpec{}.kitDir)) GTEST_SKIP() << "hydrogen-data not installed";
  QTemporaryDir dir;
  const auto [track, path] = writeDrumTrack(dir, 21, 12.0, 90.0, 150.0);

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

namespace {

/// The beat events among `events`, in order.
std::vector<eiha::core::TrialEvent> beatEvents(const std::vector<eiha::core::TrialEvent>& events) {
  std::vector<eiha::core::TrialEvent> beats;
  for (const auto& event : events)
    if (event.kind == "beat") beats.push_back(event);
  return beats;
}

}  // namespace

// A real MIDI system: a JACK server (dummy driver) started by the test, a second
// JACK client playing note-ons on its output port, the drum on RtMidi's JACK API.
TEST(DrumSource, LiveMidiPort) {
  JackServer jack;
  if (!jack.unavailable().empty()) GTEST_SKIP() << "no live MIDI test on this machine: " << jack.unavailable();
  auto drummer = std::make_unique<RtMidiOut>(RtMidi::UNIX_JACK, "eiha test drummer");
  drummer->openVirtualPort("pads");
  const std::vector<std::string> ports = listMidiInputPorts();
  ASSERT_NE(std::find(ports.begin(), ports.end(), "eiha test drummer:pads"), ports.end());

  DrumConfig config;
  config.kind = DrumConfig::Kind::Midi;
  config.name = "eiha test drummer:pads";
  config.portCheckInterval_ms = 200;
  DrumSource drum(config);
  const SessionClock clock;
  drum.start(clock);
  ASSERT_TRUE(waitForState(drum, DeviceState::Live)) << drum.lastReason();

  struct Hit {
    int channel, note, velocity;
  };
  // General MIDI drums on channel 10 (status 0x99) and one on channel 1.
  const std::vector<Hit> hits{{9, 36, 100}, {9, 38, 64}, {9, 42, 127}, {0, 38, 1}, {9, 49, 90}};
  std::vector<int64_t> sent_ms;
  for (const Hit& hit : hits) {
    std::vector<unsigned char> noteOn{static_cast<unsigned char>(0x90 | hit.channel),
                                      static_cast<unsigned char>(hit.note), static_cast<unsigned char>(hit.velocity)};
    sent_ms.push_back(clock.nowMs());
    drummer->sendMessage(&noteOn);
    // Not hits: the note-off, a note-on with velocity 0 (a note-off too) and a controller.
    std::vector<unsigned char> noteOff{static_cast<unsigned char>(0x80 | hit.channel),
                                       static_cast<unsigned char>(hit.note), 64};
    std::vector<unsigned char> zeroVelocity{static_cast<unsigned char>(0x90 | hit.channel),
                                            static_cast<unsigned char>(hit.note), 0};
    std::vector<unsigned char> controller{0xB9, 7, 100};
    QTest::qWait(40);
    drummer->sendMessage(&noteOff);
    drummer->sendMessage(&zeroVelocity);
    drummer->sendMessage(&controller);
    QTest::qWait(110);  // hits 150 ms apart
  }
  ASSERT_TRUE(waitUntil([&] { return drum.beats() >= static_cast<int64_t>(hits.size()); }, 5000))
      << drum.beats() << " beats of " << hits.size();
  QTest::qWait(1200);  // anything extra would arrive now; sampling is now after every bound below

  const auto layout = eiha::core::SensorLayout::paperDefault();
  eiha::core::SensorimotorFrame frame;
  frame.values.assign(layout.size(), eiha::core::SensorimotorFrame::missing());
  std::vector<eiha::core::TrialEvent> events;
  drum.sample(clock.nowMs(), layout, frame, events);
  EXPECT_EQ(frame.values[layout.require("beat_detected")], 1.0);
  const auto beats = beatEvents(events);
  ASSERT_EQ(beats.size(), hits.size());
  // Stamped on arrival: JACK delivers a message within a period or two (5.3 ms
  // each) on an idle machine; the bound leaves room for a loaded shared one, and
  // still tells an arrival stamp from a stamp at sampling (1.2 s after the last hit).
  constexpr int64_t kMaxLatency_ms = 1000;
  for (size_t i = 0; i < hits.size(); ++i) {
    SCOPED_TRACE("hit " + std::to_string(i));
    EXPECT_GE(beats[i].t_ms, sent_ms[i]);
    EXPECT_LE(beats[i].t_ms, sent_ms[i] + kMaxLatency_ms);
    if (i > 0) EXPECT_GE(beats[i].t_ms, beats[i - 1].t_ms);
    EXPECT_DOUBLE_EQ(beats[i].value, hits[i].velocity / 127.0);
    EXPECT_EQ(beats[i].detail, "{\"source\":\"midi\",\"note\":" + std::to_string(hits[i].note) +
                                   ",\"velocity\":" + std::to_string(hits[i].velocity) +
                                   ",\"channel\":" + std::to_string(hits[i].channel) + "}");
  }

  // The drummer's client goes away: the port check notices it.
  drummer.reset();
  ASSERT_TRUE(waitForState(drum, DeviceState::Lost, 5000));
  EXPECT_NE(drum.lastReason().find("'eiha test drummer:pads' disappeared"), std::string::npos) << drum.lastReason();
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

// A real sound server: PulseAudio started by the test, a drum track played by a
// second client (paplay) into a null sink, recorded by a source of that sink's monitor: the
// drum's Qt Multimedia input.
TEST(DrumSource, LiveAudioInput) {
  if (!std::filesystem::exists(DrumTrackSpec{}.kitDir))
    GTEST_SKIP() << "no live audio test on this machine: hydrogen-data (drum samples) not installed";
  PulseServer pulse;
  if (!pulse.unavailable().empty()) GTEST_SKIP() << "no live audio test on this machine: " << pulse.unavailable();
  const std::vector<std::string> inputs = listAudioInputs();
  ASSERT_FALSE(inputs.empty()) << "the PulseAudio server started but Qt Multimedia lists no audio input";

  QTemporaryDir dir;
  constexpr double kDuration_s = 8.0;
  const auto [track, path] = writeDrumTrack(dir, 5, kDuration_s, 100.0, 140.0);

  DrumConfig config;
  config.kind = DrumConfig::Kind::Audio;
  config.name = PulseServer::kSource;
  DrumSource drum(config);
  const SessionClock clock;
  drum.start(clock);
  ASSERT_TRUE(waitForState(drum, DeviceState::Live)) << drum.lastReason();
  QTest::qWait(300);  // the input is recording before the first hit

  std::string reason;
  const int64_t playStart_ms = clock.nowMs();
  ASSERT_TRUE(pulse.startPlaying(path, reason)) << reason;
  ASSERT_TRUE(pulse.waitPlayed(static_cast<int>(kDuration_s * 1000) + 15000, reason)) << reason;
  QTest::qWait(500);  // the last buffers reach the detector

  const auto layout = eiha::core::SensorLayout::paperDefault();
  eiha::core::SensorimotorFrame frame;
  frame.values.assign(layout.size(), eiha::core::SensorimotorFrame::missing());
  std::vector<eiha::core::TrialEvent> events;
  drum.sample(clock.nowMs(), layout, frame, events);
  const auto beats = beatEvents(events);
  ASSERT_FALSE(beats.empty()) << "no beat detected from the sound server";

  // Playback starts after an unknown latency (paplay's start, the server's buffers):
  // take the one that puts the most beats on the track's hits (every beat-hit pair
  // is a candidate); then every hit must be heard at its place in the track.
  constexpr double kTolerance_ms = 40.0;
  auto matchedHits = [&](double latency_ms) {
    int matched = 0;
    for (double hit_s : track.hitTimes_s) {
      const double expected_ms = playStart_ms + latency_ms + hit_s * 1000.0;
      matched += std::any_of(beats.begin(), beats.end(),
                             [&](const auto& beat) { return std::abs(beat.t_ms - expected_ms) <= kTolerance_ms; });
    }
    return matched;
  };
  double latency_ms = 0.0;
  int matched = -1;
  for (const auto& beat : beats) {
    for (double hit_s : track.hitTimes_s) {
      const double candidate_ms = beat.t_ms - playStart_ms - hit_s * 1000.0;
      if (const int m = matchedHits(candidate_ms); m > matched) std::tie(matched, latency_ms) = std::tie(m, candidate_ms);
    }
  }
  const int hits = static_cast<int>(track.hitTimes_s.size());
  EXPECT_GE(latency_ms, 0.0);
  EXPECT_LE(latency_ms, 3000.0);
  EXPECT_GE(matched, hits - 1) << beats.size() << " beats, " << hits << " hits, latency " << latency_ms << " ms";
  // Extra onsets: at most the start of the sound itself (the track's noise floor) and one more.
  EXPECT_LE(static_cast<int>(beats.size()), hits + 2);
}
