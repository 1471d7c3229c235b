#include "devices/onset_detector.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <aubio/aubio.h>
#include <sndfile.h>

namespace eiha::devices {

struct OnsetDetector::Aubio {
  aubio_onset_t* onset = nullptr;
  fvec_t* input = nullptr;
  fvec_t* output = nullptr;
  ~Aubio() {
    if (onset) del_aubio_onset(onset);
    if (input) del_fvec(input);
    if (output) del_fvec(output);
  }
};

OnsetDetector::OnsetDetector(OnsetConfig config) : config_(std::move(config)), aubio_(std::make_unique<Aubio>()) {
  static const std::set<std::string> kMethods{"default", "energy",   "hfc", "complex", "complexdomain", "phase",
                                              "wphase",  "specdiff", "kl",  "mkl",     "specflux"};
  if (!kMethods.count(config_.method)) throw std::invalid_argument("unknown onset method '" + config_.method + "'");
  if (config_.hopSize <= 0 || config_.bufferSize < config_.hopSize) {
    throw std::invalid_argument("onset detector: need 0 < hop (" + std::to_string(config_.hopSize) + ") <= buffer (" +
                                std::to_string(config_.bufferSize) + ")");
  }
  if (config_.sampleRate <= 0) throw std::invalid_argument("onset detector: sample rate must be > 0");
  aubio_->onset = new_aubio_onset(config_.method.c_str(), config_.bufferSize, config_.hopSize, config_.sampleRate);
  if (!aubio_->onset) throw std::invalid_argument("aubio refused onset method '" + config_.method + "'");
  aubio_onset_set_threshold(aubio_->onset, static_cast<smpl_t>(config_.threshold));
  aubio_onset_set_minioi_ms(aubio_->onset, static_cast<smpl_t>(config_.minInterOnset_ms));
  aubio_onset_set_silence(aubio_->onset, static_cast<smpl_t>(config_.silence_dB));
  aubio_->input = new_fvec(config_.hopSize);
  aubio_->output = new_fvec(1);
}

OnsetDetector::~OnsetDetector() = default;

std::vector<Onset> OnsetDetector::process(const float* samples, size_t count) {
  std::vector<Onset> onsets;
  const size_t hop = static_cast<size_t>(config_.hopSize);
  size_t offset = 0;
  while (offset < count) {
    const size_t take = std::min(hop - pending_.size(), count - offset);
    pending_.insert(pending_.end(), samples + offset, samples + offset + take);
    offset += take;
    if (pending_.size() < hop) break;
    float peak = 0.0f;
    for (size_t i = 0; i < hop; ++i) {
      aubio_->input->data[i] = pending_[i];
      peak = std::max(peak, std::abs(pending_[i]));
    }
    pending_.clear();
    aubio_onset_do(aubio_->onset, aubio_->input, aubio_->output);
    consumed_ += hop;
    if (aubio_->output->data[0] != 0) {
      onsets.push_back({static_cast<double>(aubio_onset_get_last_s(aubio_->onset)), std::min(1.0, double(peak))});
    }
  }
  return onsets;
}

AudioData readAudioFile(const std::string& path) {
  SF_INFO info{};
  SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
  if (!file) throw std::runtime_error("cannot read audio file '" + path + "': " + sf_strerror(nullptr));
  AudioData audio;
  audio.sampleRate = info.samplerate;
  std::vector<float> block(4096 * std::max(1, info.channels));
  sf_count_t frames = 0;
  while ((frames = sf_readf_float(file, block.data(), 4096)) > 0) {
    for (sf_count_t f = 0; f < frames; ++f) {
      float sum = 0.0f;
      for (int c = 0; c < info.channels; ++c) sum += block[f * info.channels + c];
      audio.samples.push_back(sum / info.channels);
    }
  }
  sf_close(file);
  return audio;
}

std::vector<Onset> detectOnsetsInFile(const std::string& path, OnsetConfig config) {
  const AudioData audio = readAudioFile(path);
  config.sampleRate = audio.sampleRate;
  OnsetDetector detector(config);
  return detector.process(audio.samples.data(), audio.samples.size());
}


}  // namespace eiha::devices
