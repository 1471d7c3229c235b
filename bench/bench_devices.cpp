// Device benchmarks: face detection per frame, onset detection CPU and latency,
// Pupil gaze message throughput over loopback ZeroMQ.

#include <benchmark/benchmark.h>

#include <chrono>
#include <thread>

#include <QCoreApplication>
#include <QThread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <zmq.hpp>

#include "tests/support/drum_track.h"
#include "devices/face_detector.h"
#include "devices/intensity_grid.h"
#include "devices/onset_detector.h"
#include "devices/pupil_messages.h"

using namespace eiha::devices;

namespace {
const std::string kData = std::string(EIHA_SOURCE_DIR) + "/tests/data";

std::vector<cv::Mat> megamindFrames(cv::Size size) {
  std::vector<cv::Mat> frames;
  cv::VideoCapture capture(kData + "/video/Megamind.avi");
  cv::Mat frame;
  while (capture.read(frame) && frames.size() < 60) {
    cv::Mat resized;
    cv::resize(frame, resized, size);
    frames.push_back(resized);
  }
  return frames;
}

void faceDetection(benchmark::State& state, cv::Size size) {
  const auto frames = megamindFrames(size);
  FaceDetector detector;
  size_t i = 0, faces = 0;
  for (auto _ : state) {
    faces += detector.detect(frames[i++ % frames.size()]).size();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["frames_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
void BM_FaceDetection_320x240(benchmark::State& state) { faceDetection(state, {320, 240}); }
void BM_FaceDetection_640x480(benchmark::State& state) { faceDetection(state, {640, 480}); }
BENCHMARK(BM_FaceDetection_320x240)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FaceDetection_640x480)->Unit(benchmark::kMillisecond);

/// Baseline in the same run: the 8x8 intensity image of a 640x480 frame.
void BM_IntensityGrid_640x480(benchmark::State& state) {
  const auto frames = megamindFrames({640, 480});
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(intensityGrid8x8(frames[i++ % frames.size()]));
}
BENCHMARK(BM_IntensityGrid_640x480)->Unit(benchmark::kMillisecond);

/// Onset detection CPU per second of audio: one iteration = 10 s of a drum track.
void BM_OnsetDetection_10s(benchmark::State& state) {
  DrumTrackSpec spec;
  spec.duration_s = 10.0;
  spec.seed = 5;
  const DrumTrack track = buildDrumTrack(spec);
  OnsetConfig config;
  config.hopSize = static_cast<int>(state.range(0));
  double latencySum_ms = 0.0;
  int matched = 0;
  for (auto _ : state) {
    OnsetDetector detector(config);
    const size_t block = 441;  // 10 ms blocks, as a live input delivers them
    for (size_t at = 0; at < track.samples.size(); at += block) {
      const size_t count = std::min(block, track.samples.size() - at);
      for (const auto& onset : detector.process(track.samples.data() + at, count)) {
        for (double hit : track.hitTimes_s) {
          if (std::abs(hit - onset.time_s) <= 0.030) {
            latencySum_ms += 1000.0 * (double(at + count) / track.sampleRate - hit);
            ++matched;
            break;
          }
        }
      }
    }
  }
  state.counters["cpu_ms_per_audio_s"] =
      benchmark::Counter(double(state.iterations()) * 10.0, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["latency_ms"] = matched ? latencySum_ms / matched : 0.0;
}
BENCHMARK(BM_OnsetDetection_10s)->Arg(128)->Arg(256)->Arg(512)->Unit(benchmark::kMillisecond);

/// Gaze datum decoding alone (baseline for the socket throughput).
void BM_PupilGazeDecode(benchmark::State& state) {
  const std::string bytes = encodeGazeDatum({"gaze.3d.01.", 0.4, 0.6, 0.9, 1234.5});
  for (auto _ : state) benchmark::DoNotOptimize(decodeGazeDatum("gaze.3d.01.", bytes.data(), bytes.size()));
  state.counters["messages_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PupilGazeDecode);

/// Gaze messages through real loopback sockets (PUB -> SUB, TCP 127.0.0.1), received and decoded.
void BM_PupilGazeThroughput(benchmark::State& state) {
  zmq::context_t context(1);
  zmq::socket_t pub(context, zmq::socket_type::pub);
  pub.set(zmq::sockopt::sndhwm, 0);
  pub.bind("tcp://127.0.0.1:*");
  const std::string endpoint = pub.get(zmq::sockopt::last_endpoint);
  zmq::socket_t sub(context, zmq::socket_type::sub);
  sub.set(zmq::sockopt::rcvhwm, 0);
  sub.connect(endpoint);
  sub.set(zmq::sockopt::subscribe, "gaze.");
  const std::string topic = "gaze.3d.01.";
  const std::string payload = encodeGazeDatum({topic, 0.4, 0.6, 0.9, 1234.5});
  // Wait for the subscription to join.
  for (bool joined = false; !joined;) {
    pub.send(zmq::buffer(topic), zmq::send_flags::sndmore);
    pub.send(zmq::buffer(payload));
    zmq::message_t part;
    if (sub.recv(part, zmq::recv_flags::dontwait)) {
      joined = true;
      sub.recv(part);
    }
  }
  constexpr int kBatch = 1000;
  for (auto _ : state) {
    for (int i = 0; i < kBatch; ++i) {
      pub.send(zmq::buffer(topic), zmq::send_flags::sndmore);
      pub.send(zmq::buffer(payload));
    }
    for (int i = 0; i < kBatch; ++i) {
      zmq::message_t t, p;
      (void)sub.recv(t);
      (void)sub.recv(p);
      benchmark::DoNotOptimize(decodeGazeDatum(t.to_string(), p.data(), p.size()));
    }
  }
  state.counters["messages_per_s"] =
      benchmark::Counter(double(state.iterations()) * kBatch, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PupilGazeThroughput)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
