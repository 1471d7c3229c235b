// Audio onset detection on drum tracks mixed from real drum-kit recordings
// (hydrogen-data GMRockKit) with known hit times.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <QTemporaryDir>

#include "tests/support/drum_track.h"
#include "devices/onset_detector.h"
#include "tests/support/onset_scoring.h"

using namespace eiha::devices;

namespace {
std::vector<double> times(const std::vector<Onset>& onsets) {
  std::vector<double> result;
  for (const auto& onset : onsets) result.push_back(onset.time_s);
  return result;
}
bool haveKit() { return std::filesystem::exists(DrumTrackSpec{}.kitDir + "/Kick-Med.wav"); }

/// The first held-out track (the parameters were tuned on seeds 1-3).
DrumTrack heldOutTrack() { return buildDrumTrack(heldOutDrumTrackSpecs().front()); }

/// Onsets of `track` fed in blocks of `block` samples as a live input delivers them, with
/// the stream time (s) at which each was reported: the end of the block that completed it.
struct StreamedOnsets {
  std::vector<Onset> onsets;
  std::vector<double> reportedAt_s;
};
StreamedOnsets detectInBlocks(const DrumTrack& track, const OnsetConfig& config, size_t block) {
  OnsetDetector detector(config);
  StreamedOnsets result;
  for (size_t at = 0; at < track.samples.size(); at += block) {
    const size_t count = std::min(block, track.samples.size() - at);
    for (const auto& onset : detector.process(track.samples.data() + at, count)) {
      result.onsets.push_back(onset);
      result.reportedAt_s.push_back(double(at + count) / track.sampleRate);
    }
  }
  return result;
}

/// Report time minus the true hit time (ms) of each onset within 30 ms of a hit.
std::vector<double> latencies_ms(const DrumTrack& track, const StreamedOnsets& streamed) {
  std::vector<double> result;
  for (size_t i = 0; i < streamed.onsets.size(); ++i) {
    double nearest = 1e9;
    for (double hit : track.hitTimes_s) {
      if (std::abs(hit - streamed.onsets[i].time_s) < std::abs(nearest - streamed.onsets[i].time_s)) nearest = hit;
    }
    if (std::abs(nearest - streamed.onsets[i].time_s) <= 0.030)
      result.push_back(1000.0 * (streamed.reportedAt_s[i] - nearest));
  }
  return result;
}

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double x : values) sum += x;
  return values.empty() ? 0.0 : sum / double(values.size());
}
}  // namespace

TEST(OnsetScore, CountsMatchesWithinTheWindowOnce) {
  // Reference 1.0, 2.0, 3.0; detected 1.02 (hit), 1.025 (second on the same hit: false),
  // 2.05 (too late: false), 3.0 (hit): TP 2, FP 2, FN 1 -> P 0.5, R 2/3, F = 2*0.5*0.667/1.167 = 0.5714.
  const auto score = scoreOnsets({1.0, 2.0, 3.0}, {1.02, 1.025, 2.05, 3.0});
  EXPECT_EQ(score.truePositives, 2);
  EXPECT_EQ(score.falsePositives, 2);
  EXPECT_EQ(score.falseNegatives, 1);
  EXPECT_NEAR(score.fMeasure(), 4.0 / 7.0, 1e-9);
  EXPECT_NEAR(score.meanError_ms, 10.0, 1e-6);  // (20 + 0) / 2
}

TEST(OnsetDetector, RejectsUnknownMethodsAndBadSizes) {
  OnsetConfig config;
  config.method = "magic";
  EXPECT_THROW(OnsetDetector{config}, std::invalid_argument);
  config = {};
  config.hopSize = 1024;  // > buffer 512
  EXPECT_THROW(OnsetDetector{config}, std::invalid_argument);
  EXPECT_THROW(readAudioFile("/nonexistent/drums.wav"), std::runtime_error);
}

TEST(OnsetDetector, SilenceAndNoiseGiveNoOnsets) {
  std::vector<float> silence(44100 * 2, 0.0f);
  OnsetDetector detector;
  EXPECT_TRUE(detector.process(silence.data(), silence.size()).empty());
  // Whole hops only: 88200 samples = 1102 hops of 80 (88160) + 40 pending.
  EXPECT_EQ(detector.samplesProcessed(), 88160u);
}

TEST(OnsetDetector, FMeasureOnAHeldOutDrumTrackIsAtLeast095) {
  if (!haveKit()) GTEST_SKIP() << "hydrogen-data GMRockKit not installed";
  const DrumTrack track = heldOutTrack();
  ASSERT_GT(track.hitTimes_s.size(), 80u);
  // Fed in 10 ms blocks as a live input would.
  const StreamedOnsets streamed = detectInBlocks(track, OnsetConfig{}, 441);
  const auto score = scoreOnsets(track.hitTimes_s, times(streamed.onsets));
  const auto latency = latencies_ms(track, streamed);
  std::printf(
      "hits %zu, onsets %zu, TP %d FP %d FN %d, F %.3f, timing error %.1f ms, detection latency mean %.1f ms "
      "max %.1f ms (10 ms blocks)\n",
      track.hitTimes_s.size(), streamed.onsets.size(), score.truePositives, score.falsePositives, score.falseNegatives,
      score.fMeasure(), score.meanError_ms, mean(latency),
      latency.empty() ? 0.0 : *std::max_element(latency.begin(), latency.end()));
  RecordProperty("f_measure", std::to_string(score.fMeasure()));
  EXPECT_GE(score.fMeasure(), 0.95);
  // Beats are reported within a few hops plus one block: well under one 10 Hz frame.
  ASSERT_FALSE(latency.empty());
  EXPECT_LT(*std::max_element(latency.begin(), latency.end()), 100.0);
}

TEST(OnsetDetector, DefaultHopReportsHitsWithin10msOnAverageAtFAbove095) {
  if (!haveKit()) GTEST_SKIP() << "hydrogen-data GMRockKit not installed";
  // Stream time, not wall time: the delay the hop, the window and aubio's peak picking
  // imply, with the input delivered one hop at a time.
  const DrumTrack track = heldOutTrack();
  const OnsetConfig current;
  const StreamedOnsets streamed = detectInBlocks(track, current, static_cast<size_t>(current.hopSize));
  EXPECT_GE(scoreOnsets(track.hitTimes_s, times(streamed.onsets)).fMeasure(), 0.95);
  const double latency_ms = mean(latencies_ms(track, streamed));
  EXPECT_LE(latency_ms, 10.0);
  // The earlier hop of 128 samples reports later: at least the 48 samples (1.1 ms) the
  // hops differ by.
  OnsetConfig earlier;
  earlier.hopSize = 128;
  const StreamedOnsets earlierStreamed = detectInBlocks(track, earlier, 128);
  EXPECT_GT(mean(latencies_ms(track, earlierStreamed)), latency_ms + 1000.0 * 48 / 44100.0);
}

TEST(OnsetDetector, FileDetectionThroughLibsndfileMatchesTheTrack) {
  if (!haveKit()) GTEST_SKIP() << "hydrogen-data GMRockKit not installed";
  DrumTrackSpec spec;
  spec.seed = 11;
  spec.duration_s = 20.0;
  spec.tempoStart_bpm = 140.0;
  spec.tempoEnd_bpm = 90.0;
  spec.noiseLevel = 0.003;
  const DrumTrack track = buildDrumTrack(spec);
  QTemporaryDir dir;
  const std::string path = dir.filePath("drums.wav").toStdString();
  writeWav(track, path);
  const auto onsets = detectOnsetsInFile(path);
  const auto score = scoreOnsets(track.hitTimes_s, times(onsets));
  EXPECT_GE(score.fMeasure(), 0.95) << "TP " << score.truePositives << " FP " << score.falsePositives << " FN "
                                    << score.falseNegatives;
}
