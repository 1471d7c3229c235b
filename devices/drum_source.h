#pragma once

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include "devices/live_source.h"
#include "devices/onset_detector.h"

namespace eiha::devices {

/// Where the drum's beats come from.
struct DrumConfig {
  enum class Kind { Midi, Audio, File };
  Kind kind = Kind::Midi;
  /// Midi: port name (or part of it; empty = first port). Audio: input device
  /// description or id (or part of it; empty/"default" = the default input). File: audio file path.
  std::string name;
  OnsetConfig onsets;               ///< Audio and File
  int portCheckInterval_ms = 1000;  ///< Midi: how often the port is checked to still exist
};

/// MIDI input port names; throws std::runtime_error with RtMidi's reason when
/// no MIDI system is available (e.g. no ALSA sequencer).
std::vector<std::string> listMidiInputPorts();
/// Audio input devices (description), as Qt Multimedia lists them.
std::vector<std::string> listAudioInputs();

/// The drum as a FrameSource ("drum": beat_detected). beat_detected is 1 in
/// the frame after a hit and 0 otherwise; each hit is a "beat" event whose
/// value is the velocity 0..1 (MIDI velocity / 127, or the audio peak level).
///
/// Midi: RtMidi note-on events (velocity > 0) from the named port. Audio: aubio
/// onsets on a Qt Multimedia input (QAudioSource, float mono). File: the
/// onsets of an audio file, replayed on the trial's clock (a hit at file time
/// x s is a beat at trial time x s, whether the trial runs in real time or faster).
/// Thread affinity: see LiveSource; the worker runs in the "drum" thread.
class DrumSource : public LiveSource {
  Q_OBJECT

 public:
  explicit DrumSource(DrumConfig config, QObject* parent = nullptr);
  ~DrumSource() override;

  void sample(int64_t t_ms, const eiha::core::SensorLayout& layout, eiha::core::SensorimotorFrame& frame,
              std::vector<eiha::core::TrialEvent>& events) override;

  const DrumConfig& config() const { return config_; }
  /// Beats reported so far. Thread safe.
  int64_t beats() const { return beats_.load(); }

  // --- called from the worker (thread safe) ---
  /// Records a hit at session time t_ms with velocity 0..1.
  void publishBeat(int64_t t_ms, double velocity, const std::string& detail);
  /// File mode: the onsets of the whole file (seconds), set once loaded.
  void setFileOnsets(std::vector<Onset> onsets);

 signals:
  /// A hit (emitted from the drum thread).
  void beat(qint64 t_ms, double velocity);

 protected:
  QObject* createWorker() override;
  void startWorker(QObject* worker) override;
  void reconnectWorker(QObject* worker) override;
  void stopWorker(QObject* worker) override;

 private:
  const DrumConfig config_;  // immutable
  std::atomic<int64_t> beats_{0};
  std::mutex fileMutex_;  // guards the file replay members
  std::vector<Onset> fileOnsets_;
  size_t nextFileOnset_ = 0;
  int64_t lastSample_ms_ = -1;
};

}  // namespace eiha::devices
