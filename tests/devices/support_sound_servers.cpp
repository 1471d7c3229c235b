#include "tests/devices/support_sound_servers.h"

#include <unistd.h>

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <cstdlib>

#include "tests/devices/support_wait.h"

namespace eiha::devices::testing {

namespace {

constexpr int kStartTimeout_ms = 15000;

std::string environmentValue(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

void restoreEnvironment(const char* name, const std::string& previous) {
  if (previous.empty())
    unsetenv(name);
  else
    setenv(name, previous.c_str(), 1);
}

}  // namespace

TestServer::~TestServer() {
  if (process_.state() == QProcess::NotRunning) return;
  process_.terminate();
  if (!process_.waitForFinished(5000)) {
    process_.kill();
    process_.waitForFinished(5000);
  }
}

bool TestServer::launch(const QString& program, const QStringList& arguments,
                        const QProcessEnvironment& environment) {
  if (!dir_.isValid()) {
    unavailable_ = "cannot create a temporary folder for the " + program.toStdString() + " server";
    return false;
  }
  const QString path = QStandardPaths::findExecutable(program);
  if (path.isEmpty()) {
    unavailable_ = program.toStdString() + " is not installed (not on PATH)";
    return false;
  }
  // Its output goes to a file: an unread pipe would fill and stall the server.
  logPath_ = dir_.filePath(program + ".log");
  process_.setProcessChannelMode(QProcess::MergedChannels);
  process_.setStandardOutputFile(logPath_);
  process_.setProcessEnvironment(environment);
  process_.setWorkingDirectory(dir_.path());
  process_.start(path, arguments);
  if (!process_.waitForStarted(kStartTimeout_ms)) {
    unavailable_ = program.toStdString() + " did not start: " + process_.errorString().toStdString();
    return false;
  }
  return true;
}

std::string TestServer::output() {
  QFile log(logPath_);
  return log.open(QIODevice::ReadOnly) ? log.readAll().toStdString() : "";
}

JackServer::JackServer() : previousServer_(environmentValue("JACK_DEFAULT_SERVER")) {
  const QString name = QStringLiteral("eiha-test-%1").arg(QCoreApplication::applicationPid());
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert("JACK_NO_AUDIO_RESERVATION", "1");  // no D-Bus device reservation
  // JACK 1 keeps its metadata under the JACK_DEFAULT_SERVER name, not --name; without
  // this it looks in ".../default/", fails, and exits when a client closes.
  environment.insert("JACK_DEFAULT_SERVER", name);
  if (!QFileInfo(QStringLiteral("/dev/shm")).isWritable()) {
    unavailable_ = "no writable /dev/shm (the JACK server keeps its sockets and shared memory there)";
    return;
  }
  const QStringList arguments{"--no-realtime", "--name", name,        "-d",
                              "dummy",         "-r",     QString::number(kSampleRate_hz), "-p",
                              QString::number(kPeriod_frames)};
  if (!launch("jackd", arguments, environment)) {
    unavailable_ += " (Debian package jackd1)";
    return;
  }
  // JACK 1 serves its clients on a socket in /dev/shm/jack-UID/NAME/.
  const QString socket = QStringLiteral("/dev/shm/jack-%1/%2/jack_0").arg(getuid()).arg(name);
  const bool ready = waitUntil(
      [&] { return QFileInfo::exists(socket) || process_.state() == QProcess::NotRunning; }, kStartTimeout_ms);
  if (!ready || process_.state() == QProcess::NotRunning) {
    unavailable_ = "jackd (dummy driver) did not come up: " + output();
    return;
  }
  setenv("JACK_DEFAULT_SERVER", name.toUtf8().constData(), 1);
  setenv("JACK_NO_START_SERVER", "1", 1);
}

JackServer::~JackServer() { restoreEnvironment("JACK_DEFAULT_SERVER", previousServer_); }

PulseServer::PulseServer() {
  if (!dir_.isValid()) {
    unavailable_ = "cannot create a temporary folder for the PulseAudio server";
    return;
  }
  socketPath_ = dir_.filePath("native").toStdString();
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  // Its own home and runtime folder: no user session, no D-Bus, no systemd.
  environment.insert("HOME", dir_.path());
  environment.insert("XDG_RUNTIME_DIR", dir_.path());
  environment.insert("XDG_CONFIG_HOME", dir_.filePath("config"));
  environment.remove("DBUS_SESSION_BUS_ADDRESS");
  const QStringList arguments{
      "-n",  // no default script: only the modules below
      "--daemonize=no", "--use-pid-file=no", "--exit-idle-time=-1", "--disallow-module-loading=no",
      "--log-target=stderr", "-L",
      QStringLiteral("module-native-protocol-unix socket=%1 auth-anonymous=1").arg(QString::fromStdString(socketPath_)),
      "-L", QStringLiteral("module-null-sink sink_name=%1 rate=48000 channels=1").arg(kSink),
      // Qt Multimedia lists no monitor sources: a remapped source of the monitor is an input it lists.
      "-L",
      QStringLiteral("module-remap-source source_name=%1 master=%2.monitor channels=1 "
                     "source_properties=device.description=%1")
          .arg(kSource, kSink)};
  if (!launch("pulseaudio", arguments, environment)) {
    unavailable_ += " (Debian package pulseaudio)";
    return;
  }
  const bool ready = waitUntil(
      [&] {
        return QFileInfo::exists(QString::fromStdString(socketPath_)) || process_.state() == QProcess::NotRunning;
      },
      kStartTimeout_ms);
  if (!ready || process_.state() == QProcess::NotRunning) {
    unavailable_ = "pulseaudio did not come up: " + output();
    return;
  }
  setenv("PULSE_SERVER", ("unix:" + socketPath_).c_str(), 1);
}

PulseServer::~PulseServer() {
  if (player_.state() != QProcess::NotRunning) {
    player_.kill();
    player_.waitForFinished(5000);
  }
  unsetenv("PULSE_SERVER");
}

bool PulseServer::startPlaying(const std::string& wavPath, std::string& reason) {
  const QString paplay = QStandardPaths::findExecutable("paplay");
  if (paplay.isEmpty()) {
    reason = "paplay is not installed (Debian package pulseaudio-utils)";
    return false;
  }
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert("PULSE_SERVER", QString::fromStdString("unix:" + socketPath_));
  player_.setProcessEnvironment(environment);
  player_.setProcessChannelMode(QProcess::MergedChannels);
  player_.setStandardOutputFile(dir_.filePath("paplay.log"));
  player_.start(paplay, {QStringLiteral("--device=%1").arg(kSink), QString::fromStdString(wavPath)});
  if (!player_.waitForStarted(kStartTimeout_ms)) {
    reason = "paplay did not start: " + player_.errorString().toStdString();
    return false;
  }
  return true;
}

bool PulseServer::waitPlayed(int timeout_ms, std::string& reason) {
  const bool ended = waitUntil([&] { return player_.state() == QProcess::NotRunning; }, timeout_ms);
  if (!ended) {
    reason = "paplay still playing after " + std::to_string(timeout_ms) + " ms";
    return false;
  }
  if (player_.exitStatus() != QProcess::NormalExit || player_.exitCode() != 0) {
    QFile log(dir_.filePath("paplay.log"));
    reason = "paplay failed: " + (log.open(QIODevice::ReadOnly) ? log.readAll().toStdString() : std::string());
    return false;
  }
  return true;
}

}  // namespace eiha::devices::testing
