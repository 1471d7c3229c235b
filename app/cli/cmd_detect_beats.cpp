// eiha detect-beats FILE: drum onsets of an audio file (aubio via libsndfile).

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "devices/onset_detector.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha detect-beats FILE [--method M] [--threshold T] [--buffer N] [--hop N] [--min-ioi MS] [--silence DB]";

int detectBeats(const std::vector<std::string>& args) {
  const eiha::devices::OnsetConfig defaults;
  Options options;
  options
      .value("method", "aubio onset method (specdiff, hfc, energy, complex, phase, kl, mkl, specflux)", defaults.method)
      .value("threshold", "peak-picking threshold", std::to_string(defaults.threshold))
      .value("buffer", "FFT window, samples", std::to_string(defaults.bufferSize))
      .value("hop", "step, samples", std::to_string(defaults.hopSize))
      .value("min-ioi", "minimum inter-onset interval, ms", std::to_string(defaults.minInterOnset_ms))
      .value("silence", "silence gate, dB", std::to_string(defaults.silence_dB));
  if (!options.parse(args, kUsage)) return 0;
  if (options.positional().size() != 1) throw UsageError(std::string("give one audio file\n") + kUsage);
  eiha::devices::OnsetConfig config;
  config.method = options.get("method");
  config.threshold = options.getDouble("threshold");
  config.bufferSize = options.getInt("buffer");
  config.hopSize = options.getInt("hop");
  config.minInterOnset_ms = options.getDouble("min-ioi");
  config.silence_dB = options.getDouble("silence");
  const std::string path = options.positional().front();
  const eiha::devices::AudioData audio = eiha::devices::readAudioFile(path);
  config.sampleRate = audio.sampleRate;
  eiha::devices::OnsetDetector detector(config);
  const auto onsets = detector.process(audio.samples.data(), audio.samples.size());
  for (const auto& onset : onsets) std::printf("%.4f\n", onset.time_s);
  std::printf("summary: %zu onsets in %.3f s of audio (%d Hz), method %s, hop %d, threshold %.2f\n", onsets.size(),
              audio.duration_s(), audio.sampleRate, config.method.c_str(), config.hopSize, config.threshold);
  return 0;
}

const CommandRegistration kRegistration{
    {"detect-beats", "drum onsets of an audio file, in seconds, one per line", detectBeats}};

}  // namespace
}  // namespace eiha::cli
