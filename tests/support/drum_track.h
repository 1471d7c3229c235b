#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace eiha::devices {

/// A mono drum track with known hit times, mixed from real drum-kit samples
/// (Debian hydrogen-data, GMRockKit: kick, snare, toms at five velocities).
/// Used to choose and test the onset detector and in the benchmarks (test support).
struct DrumTrack {
  std::vector<float> samples;           ///< mono, -1..1
  int sampleRate = 44100;               ///< Hz
  std::vector<double> hitTimes_s;       ///< where each hit's attack starts (first sample above -40 dBFS)
  std::vector<std::string> hitSamples;  ///< the sample file of each hit
};

/// How a track is built.
struct DrumTrackSpec {
  std::string kitDir = "/usr/share/hydrogen/data/drumkits/GMRockKit";
  double duration_s = 30.0;
  double tempoStart_bpm = 80.0;  ///< the tempo glides linearly from start to end
  double tempoEnd_bpm = 180.0;
  double timingJitter_ms = 15.0;  ///< uniform +- jitter of each hit
  double noiseLevel = 0.01;       ///< white background noise RMS (0.01 = -40 dBFS)
  uint64_t seed = 1;
};

/// Builds a track: one hit per beat of the gliding tempo, sample chosen at
/// random among kick, snare, tom1, tom2, floor tom at five velocities
/// (Softest..Hardest), plus white noise. Throws std::runtime_error naming a
/// sample file it cannot read.
DrumTrack buildDrumTrack(const DrumTrackSpec& spec);

/// The held-out tracks the onset detector is judged on (its parameters were
/// tuned on seeds 1-3): seed 7, 40 s gliding 100 -> 210 bpm at -40 dBFS noise,
/// and seed 11, 20 s gliding 140 -> 90 bpm at -50 dBFS noise.
std::vector<DrumTrackSpec> heldOutDrumTrackSpecs();

/// Writes `track` as a 16-bit PCM WAV file; throws std::runtime_error naming the file on failure.
void writeWav(const DrumTrack& track, const std::string& path);

}  // namespace eiha::devices
