#pragma once
// Real sound and MIDI servers for the live drum tests, started and stopped by the
// test itself: a JACK server with the dummy driver (MIDI, through RtMidi's JACK
// API) and a PulseAudio server with a null sink whose monitor is an audio input.
// Neither needs systemd, D-Bus or a sound card; both run as the current user
// (root included) in a private temporary folder.

#include <QProcess>
#include <QTemporaryDir>
#include <memory>
#include <string>

namespace eiha::devices::testing {

/// A server process the test owns; stopped (terminate, then kill) on destruction.
class TestServer {
 public:
  TestServer() = default;
  TestServer(const TestServer&) = delete;
  TestServer& operator=(const TestServer&) = delete;
  virtual ~TestServer();

  /// Empty when the server runs; otherwise the exact missing capability or the
  /// server's own error (to print with GTEST_SKIP or a failure).
  const std::string& unavailable() const { return unavailable_; }

 protected:
  /// Starts `program` with `arguments`; false (and unavailable() says why) when it
  /// is not installed or exits at once.
  bool launch(const QString& program, const QStringList& arguments, const QProcessEnvironment& environment);
  /// Everything the server printed so far.
  std::string output();

  QTemporaryDir dir_;
  QString logPath_;
  QProcess process_;
  std::string unavailable_;
};

/// jackd (Debian package jackd1) with the dummy driver (48 kHz, 256-frame periods:
/// 5.3 ms), no real-time scheduling, under a server name of its own. Sets
/// JACK_DEFAULT_SERVER (and JACK_NO_START_SERVER) in this process, so every JACK
/// client the test creates, RtMidi's included, talks to this server.
class JackServer : public TestServer {
 public:
  JackServer();
  ~JackServer() override;
  static constexpr int kSampleRate_hz = 48000;
  static constexpr int kPeriod_frames = 256;

 private:
  std::string previousServer_;
};

/// pulseaudio (Debian package pulseaudio) without its default script: the native
/// protocol on a private Unix socket, a null sink "eiha_drum_bus" (48 kHz mono) and
/// the source "eiha_drum_input" that records what is played into it (a remapped
/// monitor: Qt Multimedia does not list monitors as inputs). Sets PULSE_SERVER in
/// this process: start it before Qt Multimedia first lists devices.
class PulseServer : public TestServer {
 public:
  PulseServer();
  ~PulseServer() override;
  static constexpr const char* kSink = "eiha_drum_bus";
  static constexpr const char* kSource = "eiha_drum_input";

  /// Plays a WAV file into the null sink from a second client (paplay, Debian
  /// package pulseaudio-utils); returns once playback has started, or false with the reason.
  bool startPlaying(const std::string& wavPath, std::string& reason);
  /// Waits for the playback to end; false when it failed.
  bool waitPlayed(int timeout_ms, std::string& reason);

 private:
  std::string socketPath_;
  QProcess player_;
};

}  // namespace eiha::devices::testing
