#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace eiha::devices {

/// aubio onset detector settings. The defaults were chosen by measuring the
/// F-measure at +-30 ms and the detection latency on drum tracks built from
/// hydrogen-data samples (see docs/devices.md, "Choosing the onset detector", and
/// docs/performance.md, "Perception"). The earlier hop of 128 samples detected about
/// 3 ms later at about the same F; hop 64 lost F (0.95 and below).
struct OnsetConfig {
  std::string method = "specdiff";  ///< aubio method: hfc, energy, complex, phase, specdiff, kl, mkl, specflux
  int bufferSize = 512;             ///< FFT window, samples
  int hopSize = 80;                 ///< samples per step (1.81 ms at 44.1 kHz): the detection granularity
  double threshold = 1.0;           ///< peak-picking threshold (aubio's default is 0.3; 1.0 measured best for specdiff)
  double minInterOnset_ms = 50.0;   ///< onsets closer than this are merged
  double silence_dB = -45.0;        ///< quieter input gives no onsets (aubio default -70; -45 measured best)
  int sampleRate = 44100;           ///< Hz
};

/// One detected onset.
struct Onset {
  double time_s = 0.0;  ///< onset time from the start of the stream (aubio's delay-corrected estimate)
  double level = 0.0;   ///< peak absolute amplitude 0..1 in the hop where it was detected
};

/// Streaming onset detector over mono float samples (aubio_onset_t).
/// Thread affinity: one thread at a time (owns aubio state).
class OnsetDetector {
 public:
  /// Throws std::invalid_argument naming the bad setting (unknown method, hop > buffer...).
  explicit OnsetDetector(OnsetConfig config = {});
  ~OnsetDetector();
  OnsetDetector(const OnsetDetector&) = delete;
  OnsetDetector& operator=(const OnsetDetector&) = delete;

  /// Feeds `count` samples (-1..1) of any length; returns the onsets found in them.
  std::vector<Onset> process(const float* samples, size_t count);
  /// Samples consumed so far.
  size_t samplesProcessed() const { return consumed_; }
  const OnsetConfig& config() const { return config_; }

 private:
  struct Aubio;
  OnsetConfig config_;
  std::unique_ptr<Aubio> aubio_;
  std::vector<float> pending_;  // samples not yet filling a hop
  size_t consumed_ = 0;
};

/// Mono samples of an audio file read with libsndfile (channels averaged).
struct AudioData {
  std::vector<float> samples;
  int sampleRate = 0;  ///< Hz
  double duration_s() const { return sampleRate ? double(samples.size()) / sampleRate : 0.0; }
};
/// Reads `path`; throws std::runtime_error naming the file and libsndfile's reason.
AudioData readAudioFile(const std::string& path);

/// All onsets of an audio file (its own sample rate replaces config.sampleRate).
std::vector<Onset> detectOnsetsInFile(const std::string& path, OnsetConfig config = {});


}  // namespace eiha::devices
