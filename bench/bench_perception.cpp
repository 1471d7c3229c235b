// Perception benchmarks: face detection per 320x240 frame of Megamind.avi with the
// paper's Haar settings and the faster configurations (scale factor, minimum size,
// region-of-interest tracking, LBP cascade), each with its detection rate; drum
// onset detection latency and F-measure for the old and the new hop. All in one run,
// so every figure has its same-run baseline (docs/performance.md, "Perception").

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tests/support/drum_track.h"
#include "devices/face_detector.h"
#include "devices/onset_detector.h"
#include "tests/support/onset_scoring.h"

using namespace eiha::devices;

namespace {
const std::string kData = std::string(EIHA_SOURCE_DIR) + "/tests/data";

/// All 270 frames of Megamind.avi, resized to 320x240 (decoded once, outside the timing).
const std::vector<cv::Mat>& megamind320x240() {
  static const std::vector<cv::Mat> frames = [] {
    std::vector<cv::Mat> result;
    cv::VideoCapture capture(kData + "/video/Megamind.avi");
    cv::Mat frame;
    while (capture.read(frame)) {
      cv::Mat resized;
      cv::resize(frame, resized, {320, 240}, 0, 0, cv::INTER_AREA);
      result.push_back(resized);
    }
    return result;
  }();
  return frames;
}

/// The paper's detector (Haar, scale factor 1.1, min size 30 px) on every frame, computed
/// once outside the timing: the reference the other settings are compared with.
const std::vector<std::vector<cv::Rect>>& baselineFaces() {
  static const std::vector<std::vector<cv::Rect>> faces = [] {
    const FaceDetector detector;
    std::vector<std::vector<cv::Rect>> result;
    for (const cv::Mat& frame : megamind320x240()) result.push_back(detector.detect(frame));
    return result;
  }();
  return faces;
}

/// True when `found` agrees with the baseline of the frame: both empty, or the largest
/// box found overlaps a baseline box by intersection over union >= 0.5.
bool agreesWithBaseline(const std::vector<cv::Rect>& found, const std::vector<cv::Rect>& baseline) {
  if (found.empty() || baseline.empty()) return found.empty() == baseline.empty();
  for (const cv::Rect& box : baseline) {
    const double overlap = (found.front() & box).area();
    if (overlap / double(found.front().area() + box.area() - overlap) >= 0.5) return true;
  }
  return false;
}

struct FaceSetting {
  std::string name;
  FaceDetectorConfig detector;
  FaceTrackingConfig tracking;
};

FaceSetting setting(std::string name, const std::string& cascade, double scaleFactor, int minSize_px, bool roi,
                    int fullEvery = 10) {
  FaceSetting s{std::move(name), {}, {}};
  s.detector.cascadePath = faceCascadePath(cascade);
  s.detector.scaleFactor = scaleFactor;
  s.detector.minSize_px = minSize_px;
  s.tracking.enabled = roi;
  s.tracking.fullSearchEvery_frames = fullEvery;
  return s;
}

/// One iteration = the whole clip in order (a fresh tracker each pass), one thread.
void faceDetection(benchmark::State& state, const FaceSetting& s) {
  cv::setNumThreads(1);  // one core: OpenCV's cascade would otherwise use its own thread pool
  const auto& frames = megamind320x240();
  const auto& baseline = baselineFaces();
  int64_t withFace = 0, agreeing = 0, images = 0, regions = 0, wholes = 0;
  for (auto _ : state) {
    FaceTracker tracker(s.detector, s.tracking);
    for (size_t i = 0; i < frames.size(); ++i) {
      const auto found = tracker.detect(frames[i]);
      if (!found.empty()) ++withFace;
      if (agreesWithBaseline(found, baseline[i])) ++agreeing;
      ++images;
    }
    regions += tracker.regionSearches();
    wholes += tracker.wholeImageSearches();
  }
  state.SetItemsProcessed(images);
  state.counters["frames_per_s"] = benchmark::Counter(double(images), benchmark::Counter::kIsRate);
  state.counters["detect_pct"] = 100.0 * double(withFace) / double(std::max<int64_t>(1, images));
  state.counters["agree_pct"] = 100.0 * double(agreeing) / double(std::max<int64_t>(1, images));
  state.counters["whole_pct"] = 100.0 * double(wholes) / double(std::max<int64_t>(1, images));
  state.counters["region_tries"] = double(regions) / double(std::max<int64_t>(1, state.iterations()));
}

const std::vector<FaceSetting>& faceSettings() {
  static const std::vector<FaceSetting> settings{
      setting("Haar_sf1.1_min30_baseline", "haar", 1.1, 30, false),
      setting("Haar_sf1.2_min30", "haar", 1.2, 30, false),
      setting("Haar_sf1.1_min40", "haar", 1.1, 40, false),
      setting("Haar_sf1.2_min40", "haar", 1.2, 40, false),
      setting("Haar_sf1.1_min30_roi10", "haar", 1.1, 30, true),
      setting("Haar_sf1.2_min30_roi10", "haar", 1.2, 30, true),
      setting("Haar_sf1.2_min40_roi10", "haar", 1.2, 40, true),
      setting("Haar_sf1.2_min40_roi30", "haar", 1.2, 40, true, 30),
      setting("Haar_sf1.2_min40_roiOnLoss", "haar", 1.2, 40, true, 0),
      setting("LBP_sf1.1_min30", "lbp", 1.1, 30, false),
      setting("LBPold_sf1.1_min30", "/usr/share/opencv4/lbpcascades/lbpcascade_frontalface.xml", 1.1, 30, false),
      setting("LBP_sf1.2_min30", "lbp", 1.2, 30, false),
      setting("LBP_sf1.1_min30_roi10", "lbp", 1.1, 30, true),
      setting("LBP_sf1.2_min40_roi10", "lbp", 1.2, 40, true),
  };
  return settings;
}

/// The held-out drum tracks (tests/support/drum_track.h; the onset
/// parameters were tuned on other seeds): 60 s, 141 hits of real GMRockKit samples.
const std::vector<DrumTrack>& heldOutTracks() {
  static const std::vector<DrumTrack> tracks = [] {
    std::vector<DrumTrack> built;
    for (const DrumTrackSpec& spec : heldOutDrumTrackSpecs()) built.push_back(buildDrumTrack(spec));
    return built;
  }();
  return tracks;
}

struct OnsetSetting {
  std::string name;
  OnsetConfig config;
  size_t block_samples;  ///< input block; 0 = one hop (the detector's own delay only)
};

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double x : values) sum += x;
  return values.empty() ? 0.0 : sum / double(values.size());
}

/// Onset latency and F-measure. The input arrives in blocks; an onset counts as reported
/// at the end of the block that completes it. Latency = that time minus the true hit time;
/// stamp error = the onset's own time stamp minus the true hit time. Scoring as scoreOnsets
/// (+-30 ms, each hit matched once), over all held-out tracks.
void onsetLatency(benchmark::State& state, const OnsetSetting& s) {
  const auto& tracks = heldOutTracks();
  const size_t block = s.block_samples ? s.block_samples : static_cast<size_t>(s.config.hopSize);
  OnsetScore score;
  std::vector<double> latencies_ms, errors_ms;
  double audio_s = 0.0;
  for (auto _ : state) {
    score = {};
    latencies_ms.clear();
    errors_ms.clear();
    for (const DrumTrack& track : tracks) {
      OnsetDetector detector(s.config);
      std::vector<double> detected;
      for (size_t at = 0; at < track.samples.size(); at += block) {
        const size_t count = std::min(block, track.samples.size() - at);
        for (const auto& onset : detector.process(track.samples.data() + at, count)) {
          detected.push_back(onset.time_s);
          double nearest = 1e9;
          for (double hit : track.hitTimes_s) {
            if (std::abs(hit - onset.time_s) < std::abs(nearest - onset.time_s)) nearest = hit;
          }
          if (std::abs(nearest - onset.time_s) > 0.030) continue;
          latencies_ms.push_back(1000.0 * (double(at + count) / track.sampleRate - nearest));
          errors_ms.push_back(1000.0 * (onset.time_s - nearest));
        }
      }
      const OnsetScore one = scoreOnsets(track.hitTimes_s, detected);
      score.truePositives += one.truePositives;
      score.falsePositives += one.falsePositives;
      score.falseNegatives += one.falseNegatives;
      audio_s += double(track.samples.size()) / track.sampleRate;
    }
  }
  std::sort(latencies_ms.begin(), latencies_ms.end());
  state.counters["F"] = score.fMeasure();
  state.counters["precision"] = score.precision();
  state.counters["recall"] = score.recall();
  state.counters["latency_mean_ms"] = mean(latencies_ms);
  state.counters["latency_p95_ms"] =
      latencies_ms.empty() ? 0.0 : latencies_ms[std::min(latencies_ms.size() - 1, latencies_ms.size() * 95 / 100)];
  state.counters["latency_max_ms"] = latencies_ms.empty() ? 0.0 : latencies_ms.back();
  state.counters["stamp_error_ms"] = mean(errors_ms);
  state.counters["hop_ms"] = 1000.0 * s.config.hopSize / tracks.front().sampleRate;
  // CPU time per second of audio (printed with its unit, e.g. 4ms).
  state.counters["cpu_per_audio_s"] =
      benchmark::Counter(audio_s, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

OnsetConfig onsetConfig(int hop, double threshold, double silence_dB) {
  OnsetConfig c;
  c.hopSize = hop;
  c.bufferSize = 512;
  c.threshold = threshold;
  c.silence_dB = silence_dB;
  return c;
}

const std::vector<OnsetSetting>& onsetSettings() {
  static const std::vector<OnsetSetting> settings{
      {"hop128_block441_old", onsetConfig(128, 1.0, -45.0), 441},
      {"hop128_blockHop_old", onsetConfig(128, 1.0, -45.0), 0},
      {"hop80_blockHop_new", onsetConfig(80, 1.0, -45.0), 0},
      {"hop80_block441_new", onsetConfig(80, 1.0, -45.0), 441},
      {"hop80_block160_new", onsetConfig(80, 1.0, -45.0), 160},
      {"hop64_blockHop", onsetConfig(64, 1.0, -45.0), 0},
      {"hop64_th0.9_sil-35_blockHop", onsetConfig(64, 0.9, -35.0), 0},
      {"hop32_blockHop", onsetConfig(32, 1.0, -45.0), 0},
  };
  return settings;
}

const bool kRegistered = [] {
  for (const auto& s : faceSettings()) {
    benchmark::RegisterBenchmark(("BM_Face320x240/" + s.name).c_str(),
                                 [&s](benchmark::State& state) { faceDetection(state, s); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(2.0);
  }
  for (const auto& s : onsetSettings()) {
    benchmark::RegisterBenchmark(("BM_Onset/" + s.name).c_str(), [&s](benchmark::State& state) {
      onsetLatency(state, s);
    })->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
