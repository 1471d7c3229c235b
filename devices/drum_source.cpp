#include "devices/drum_source.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <QAudioDevice>
#include <QAudioFormat>
#include <QAudioSource>
#include <QIODevice>
#include <QLoggingCategory>
#include <QMediaDevices>
#include <QMetaObject>
#include <QThread>
#include <QTimer>

#include <rtmidi/RtMidi.h>

#include "devices/midi_parser.h"

Q_LOGGING_CATEGORY(lc_drum, "eiha.devices.drum")

namespace eiha::devices {

namespace {

/// An RtMidi input on the first MIDI system that works. RtMidi's own default
/// tries ALSA's sequencer first and throws when it is absent (no /dev/snd/seq)
/// without trying JACK, so each compiled API is tried here: the first with input
/// ports wins, else the first that opened. `api` given: that API only.
/// Throws RtMidiError naming every API's failure when none opens.
std::unique_ptr<RtMidiIn> openMidiInput(RtMidi::Api api = RtMidi::UNSPECIFIED) {
  std::vector<RtMidi::Api> apis{api};
  if (api == RtMidi::UNSPECIFIED) RtMidi::getCompiledApi(apis);
  std::unique_ptr<RtMidiIn> firstOpened;
  std::string failures;
  for (const RtMidi::Api candidate : apis) {
    try {
      auto input = std::make_unique<RtMidiIn>(candidate, "eiha drum");
      if (input->getPortCount() > 0) return input;
      if (!firstOpened) firstOpened = std::move(input);
    } catch (const RtMidiError& error) {
      if (!failures.empty()) failures += "; ";
      failures += RtMidi::getApiDisplayName(candidate);
      failures += ": ";
      failures += error.getMessage();
    }
  }
  if (firstOpened) return firstOpened;
  throw RtMidiError(failures.empty() ? "no MIDI API compiled into RtMidi" : failures, RtMidiError::DRIVER_ERROR);
}

}  // namespace

std::vector<std::string> listMidiInputPorts() {
  try {
    const auto input = openMidiInput();
    std::vector<std::string> ports;
    for (unsigned i = 0; i < input->getPortCount(); ++i) ports.push_back(input->getPortName(i));
    return ports;
  } catch (const RtMidiError& error) {
    throw std::runtime_error("no MIDI system: " + error.getMessage());
  }
}

std::vector<std::string> listAudioInputs() {
  std::vector<std::string> names;
  for (const QAudioDevice& device : QMediaDevices::audioInputs()) names.push_back(device.description().toStdString());
  return names;
}

namespace {

/// Common part of the drum workers: lives in the "drum" thread.
class DrumWorker : public QObject {
 public:
  DrumWorker(DrumConfig config, DrumSource* sink) : config_(std::move(config)), sink_(sink) {}
  virtual void open() = 0;
  virtual void close() = 0;
  void reopen() {
    close();
    open();
  }

 protected:
  const DrumConfig config_;
  DrumSource* const sink_;
};

/// RtMidi input. RtMidi calls back on its own thread; the bytes are handed to
/// the drum thread (queued) and parsed there.
class MidiDrumWorker : public DrumWorker {
 public:
  using DrumWorker::DrumWorker;
  ~MidiDrumWorker() override { close(); }

  void open() override {
    if (!checkTimer_) {
      checkTimer_ = new QTimer(this);
      connect(checkTimer_, &QTimer::timeout, this, [this] { checkPort(); });
    }
    try {
      input_ = openMidiInput();
      api_ = input_->getCurrentApi();
      int chosen = -1;
      for (unsigned i = 0; i < input_->getPortCount(); ++i) {
        if (config_.name.empty() || input_->getPortName(i).find(config_.name) != std::string::npos) {
          chosen = static_cast<int>(i);
          portName_ = input_->getPortName(i);
          break;
        }
      }
      if (chosen < 0) {
        input_.reset();
        sink_->setState(DeviceState::Lost, "no MIDI input port named '" + config_.name + "'");
        return;
      }
      input_->setCallback(&MidiDrumWorker::onMidi, this);
      input_->ignoreTypes(true, true, true);
      input_->openPort(static_cast<unsigned>(chosen), "eiha drum");
    } catch (const RtMidiError& error) {
      input_.reset();
      sink_->setState(DeviceState::Lost, "MIDI: " + error.getMessage());
      return;
    }
    sink_->setState(DeviceState::Live, "MIDI port '" + portName_ + "'");
    checkTimer_->start(config_.portCheckInterval_ms);
  }

  void close() override {
    if (checkTimer_) checkTimer_->stop();
    if (input_) {
      try {
        input_->cancelCallback();
        input_->closePort();
      } catch (const RtMidiError&) {
      }
      input_.reset();
    }
  }

 private:
  static void onMidi(double, std::vector<unsigned char>* message, void* self) {
    auto* worker = static_cast<MidiDrumWorker*>(self);
    const int64_t t_ms = worker->sink_->clock().nowMs();  // stamp on arrival, before the queue
    std::vector<unsigned char> bytes = *message;
    QMetaObject::invokeMethod(
        worker, [worker, bytes = std::move(bytes), t_ms] { worker->parse(bytes, t_ms); }, Qt::QueuedConnection);
  }

  void parse(const std::vector<unsigned char>& bytes, int64_t t_ms) {
    for (const MidiNoteOn& note : parser_.feed(bytes.data(), bytes.size())) {
      sink_->publishBeat(t_ms, note.velocity / 127.0,
                         "{\"source\":\"midi\",\"note\":" + std::to_string(note.note) + ",\"velocity\":" +
                             std::to_string(note.velocity) + ",\"channel\":" + std::to_string(note.channel) + "}");
    }
  }

  void checkPort() {
    try {
      const auto probe = openMidiInput(api_);
      for (unsigned i = 0; i < probe->getPortCount(); ++i) {
        if (probe->getPortName(i) == portName_) return;
      }
    } catch (const RtMidiError&) {
    }
    close();
    sink_->setState(DeviceState::Lost, "MIDI port '" + portName_ + "' disappeared");
  }

  std::unique_ptr<RtMidiIn> input_;
  RtMidi::Api api_ = RtMidi::UNSPECIFIED;  // the MIDI system input_ was opened on
  MidiParser parser_;
  std::string portName_;
  QTimer* checkTimer_ = nullptr;
};

/// Qt Multimedia input (float mono) into the aubio onset detector.
class AudioDrumWorker : public DrumWorker {
 public:
  using DrumWorker::DrumWorker;
  ~AudioDrumWorker() override { close(); }

  void open() override {
    QAudioDevice device = QMediaDevices::defaultAudioInput();
    if (!config_.name.empty() && config_.name != "default") {
      device = QAudioDevice();
      for (const QAudioDevice& candidate : QMediaDevices::audioInputs()) {
        if (candidate.description().contains(QString::fromStdString(config_.name)) ||
            candidate.id() == QByteArray::fromStdString(config_.name)) {
          device = candidate;
          break;
        }
      }
    }
    if (device.isNull()) {
      sink_->setState(DeviceState::Lost, "no audio input '" + config_.name + "'");
      return;
    }
    QAudioFormat format;
    format.setSampleRate(config_.onsets.sampleRate);
    format.setChannelCount(1);
    format.setSampleFormat(QAudioFormat::Float);
    if (!device.isFormatSupported(format)) format = device.preferredFormat();
    format_ = format;
    OnsetConfig onsetConfig = config_.onsets;
    onsetConfig.sampleRate = format.sampleRate();
    try {
      detector_ = std::make_unique<OnsetDetector>(onsetConfig);
    } catch (const std::exception& error) {
      sink_->setState(DeviceState::Lost, error.what());
      return;
    }
    source_ = std::make_unique<QAudioSource>(device, format);
    source_->setBufferSize(format.bytesForDuration(20000));  // 20 ms
    connect(source_.get(), &QAudioSource::stateChanged, this, [this](QAudio::State) {
      if (source_ && source_->error() != QAudio::NoError) {
        const std::string reason = "audio input error " + std::to_string(int(source_->error()));
        close();
        sink_->setState(DeviceState::Lost, reason);
      }
    });
    io_ = source_->start();
    if (!io_ || source_->error() != QAudio::NoError) {
      close();
      sink_->setState(DeviceState::Lost, "cannot start audio input '" + device.description().toStdString() + "'");
      return;
    }
    connect(io_, &QIODevice::readyRead, this, [this] { read(); });
    sink_->setState(DeviceState::Live, "audio input '" + device.description().toStdString() + "'");
  }

  void close() override {
    if (source_) {
      source_->disconnect(this);
      source_->stop();
    }
    io_ = nullptr;
    source_.reset();
  }

 private:
  void read() {
    if (!io_) return;
    const QByteArray bytes = io_->readAll();
    const int channels = std::max(1, format_.channelCount());
    const int frames = format_.bytesPerFrame() ? bytes.size() / format_.bytesPerFrame() : 0;
    mono_.resize(frames);
    for (int f = 0; f < frames; ++f) {
      float sum = 0.0f;
      const char* frame = bytes.constData() + f * format_.bytesPerFrame();
      for (int c = 0; c < channels; ++c) sum += format_.normalizedSampleValue(frame + c * format_.bytesPerSample());
      mono_[f] = sum / channels;
    }
    const double now_s = sink_->clock().nowS();
    const auto onsets = detector_->process(mono_.data(), mono_.size());
    const double streamEnd_s = double(detector_->samplesProcessed()) / format_.sampleRate();
    for (const Onset& onset : onsets) {
      // The newest sample arrived about now: place the onset back by its distance from the stream end.
      const int64_t t_ms = static_cast<int64_t>(std::llround(1000.0 * (now_s - (streamEnd_s - onset.time_s))));
      sink_->publishBeat(t_ms, onset.level, "{\"source\":\"audio\"}");
    }
  }

  std::unique_ptr<QAudioSource> source_;
  QIODevice* io_ = nullptr;
  QAudioFormat format_;
  std::unique_ptr<OnsetDetector> detector_;
  std::vector<float> mono_;
};

/// Detects the onsets of an audio file once (in the drum thread); the facade replays them.
class FileDrumWorker : public DrumWorker {
 public:
  using DrumWorker::DrumWorker;
  void open() override {
    try {
      sink_->setFileOnsets(detectOnsetsInFile(config_.name, config_.onsets));
    } catch (const std::exception& error) {
      sink_->setState(DeviceState::Lost, error.what());
      return;
    }
    sink_->setState(DeviceState::Live, "audio file '" + config_.name + "'");
  }
  void close() override {}
};

}  // namespace

DrumSource::DrumSource(DrumConfig config, QObject* parent)
    : LiveSource("drum", {"beat_detected"}, parent), config_(std::move(config)) {
  publishValue("beat_detected", 0.0);
}

DrumSource::~DrumSource() { stop(); }

void DrumSource::publishBeat(int64_t t_ms, double velocity, const std::string& detail) {
  publishPulse("beat_detected");
  publishEvent({t_ms, "beat", velocity, detail});
  beats_.fetch_add(1);
  emit beat(t_ms, velocity);
}

void DrumSource::setFileOnsets(std::vector<Onset> onsets) {
  std::lock_guard lock(fileMutex_);
  fileOnsets_ = std::move(onsets);
  nextFileOnset_ = 0;
}

void DrumSource::sample(int64_t t_ms, const eiha::core::SensorLayout& layout, eiha::core::SensorimotorFrame& frame,
                        std::vector<eiha::core::TrialEvent>& events) {
  if (config_.kind == DrumConfig::Kind::File && state() == DeviceState::Live) {
    std::lock_guard lock(fileMutex_);
    // Replay on the trial clock: every onset in (last sample, t_ms] is a beat now.
    while (nextFileOnset_ < fileOnsets_.size() && fileOnsets_[nextFileOnset_].time_s * 1000.0 <= double(t_ms)) {
      const Onset& onset = fileOnsets_[nextFileOnset_++];
      publishBeat(static_cast<int64_t>(std::llround(onset.time_s * 1000.0)), onset.level, "{\"source\":\"file\"}");
    }
    lastSample_ms_ = t_ms;
  }
  LiveSource::sample(t_ms, layout, frame, events);
}

QObject* DrumSource::createWorker() {
  switch (config_.kind) {
    case DrumConfig::Kind::Midi:
      return new MidiDrumWorker(config_, this);
    case DrumConfig::Kind::Audio:
      return new AudioDrumWorker(config_, this);
    case DrumConfig::Kind::File:
      return new FileDrumWorker(config_, this);
  }
  return nullptr;
}

void DrumSource::startWorker(QObject* worker) {
  auto* drum = static_cast<DrumWorker*>(worker);
  QMetaObject::invokeMethod(
      drum, [drum] { drum->open(); }, Qt::QueuedConnection);
}

void DrumSource::reconnectWorker(QObject* worker) {
  auto* drum = static_cast<DrumWorker*>(worker);
  QMetaObject::invokeMethod(
      drum, [drum] { drum->reopen(); }, Qt::QueuedConnection);
}

void DrumSource::stopWorker(QObject* worker) { static_cast<DrumWorker*>(worker)->close(); }

}  // namespace eiha::devices
