#include "tests/support/drum_track.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

#include <sndfile.h>

#include "devices/onset_detector.h"

namespace eiha::devices {

DrumTrack buildDrumTrack(const DrumTrackSpec& spec) {
  static const char* kDrums[] = {"Kick", "Snare", "Tom1", "Tom2", "TomFloor"};
  static const char* kVelocities[] = {"Softest", "Soft", "Med", "Hard", "Hardest"};
  std::map<std::string, AudioData> samples;
  std::vector<std::string> names;
  for (const char* drum : kDrums) {
    for (const char* velocity : kVelocities) {
      const std::string name = std::string(drum) + "-" + velocity + ".wav";
      AudioData audio = readAudioFile(spec.kitDir + "/" + name);
      if (audio.sampleRate != 44100) throw std::runtime_error("drum sample '" + name + "' is not 44.1 kHz");
      samples[name] = std::move(audio);
      names.push_back(name);
    }
  }
  DrumTrack track;
  track.sampleRate = 44100;
  track.samples.assign(static_cast<size_t>(spec.duration_s * track.sampleRate), 0.0f);
  std::mt19937_64 random(spec.seed);
  std::uniform_real_distribution<double> jitter(-spec.timingJitter_ms / 1000.0, spec.timingJitter_ms / 1000.0);
  std::uniform_int_distribution<size_t> pick(0, names.size() - 1);
  std::normal_distribution<double> noise(0.0, spec.noiseLevel);
  double beat_s = 0.5;
  while (beat_s < spec.duration_s - 1.0) {
    const double fraction = beat_s / spec.duration_s;
    const double bpm = spec.tempoStart_bpm + (spec.tempoEnd_bpm - spec.tempoStart_bpm) * fraction;
    const double at_s = beat_s + jitter(random);
    const std::string& name = names[pick(random)];
    const AudioData& hit = samples[name];
    // The attack: first sample above -40 dBFS (0.01) in the recording.
    size_t attack = 0;
    while (attack < hit.samples.size() && std::abs(hit.samples[attack]) < 0.01f) ++attack;
    const size_t start = static_cast<size_t>(std::max(0.0, at_s) * track.sampleRate);
    for (size_t i = 0; i < hit.samples.size() && start + i < track.samples.size(); ++i) {
      track.samples[start + i] += hit.samples[i];
    }
    track.hitTimes_s.push_back(double(start + attack) / track.sampleRate);
    track.hitSamples.push_back(name);
    beat_s += 60.0 / bpm;
  }
  for (float& sample : track.samples) sample = std::clamp(float(sample + noise(random)), -1.0f, 1.0f);
  return track;
}

void writeWav(const DrumTrack& track, const std::string& path) {
  SF_INFO info{};
  info.samplerate = track.sampleRate;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  if (!file) throw std::runtime_error("cannot write '" + path + "': " + sf_strerror(nullptr));
  const sf_count_t written = sf_writef_float(file, track.samples.data(), static_cast<sf_count_t>(track.samples.size()));
  sf_close(file);
  if (written != static_cast<sf_count_t>(track.samples.size()))
    throw std::runtime_error("short write to '" + path + "'");
}

std::vector<DrumTrackSpec> heldOutDrumTrackSpecs() {
  DrumTrackSpec fast;
  fast.seed = 7;
  fast.duration_s = 40.0;
  fast.tempoStart_bpm = 100.0;
  fast.tempoEnd_bpm = 210.0;
  fast.noiseLevel = 0.01;
  DrumTrackSpec slow;
  slow.seed = 11;
  slow.duration_s = 20.0;
  slow.tempoStart_bpm = 140.0;
  slow.tempoEnd_bpm = 90.0;
  slow.noiseLevel = 0.003;
  return {fast, slow};
}

}  // namespace eiha::devices
