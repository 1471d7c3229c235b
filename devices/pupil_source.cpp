#include "devices/pupil_source.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <QLoggingCategory>
#include <QMetaObject>
#include <QThread>

#include <zmq.hpp>

#include "devices/gaze_attention.h"

Q_LOGGING_CATEGORY(lc_pupil, "eiha.devices.pupil")

namespace eiha::devices {

uint64_t PupilTrafficStats::rejectedTotal() const {
  uint64_t total = 0;
  for (uint64_t count : rejected) total += count;
  return total;
}

namespace {

std::string endpoint(const std::string& host, int port) { return "tcp://" + host + ":" + std::to_string(port); }

std::unique_ptr<zmq::socket_t> makeSocket(zmq::context_t& context, zmq::socket_type type, int timeout_ms) {
  auto socket = std::make_unique<zmq::socket_t>(context, type);
  socket->set(zmq::sockopt::linger, 0);
  socket->set(zmq::sockopt::rcvtimeo, timeout_ms);
  socket->set(zmq::sockopt::sndtimeo, timeout_ms);
  return socket;
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

}  // namespace

PupilWorker::PupilWorker(PupilConfig config, LiveSource* sink) : config_(std::move(config)), sink_(sink) {}

PupilWorker::~PupilWorker() { close(); }

PupilTrafficStats PupilWorker::stats() const {
  std::lock_guard lock(statsMutex_);
  return stats_;
}

std::optional<double> PupilWorker::clockOffset_s() const {
  std::lock_guard lock(statsMutex_);
  return clockOffset_s_;
}

void PupilWorker::openRemote() {
  const std::string where = endpoint(config_.host, config_.remotePort);
  try {
    auto socket = makeSocket(*context_, zmq::socket_type::req, config_.requestTimeout_ms);
    socket->connect(where);
    remote_ = std::move(socket);
  } catch (const zmq::error_t& error) {
    throw std::runtime_error("cannot connect to Pupil Remote at " + where + ": " + error.what());
  }
}

std::optional<std::string> PupilWorker::request(const std::string& command) {
  if (!remote_) openRemote();  // throws for an endpoint ZeroMQ refuses: the slot's guard makes the device lost
  try {
    if (!remote_->send(zmq::buffer(command), zmq::send_flags::none)) throw zmq::error_t();
    zmq::message_t reply;
    if (!remote_->recv(reply, zmq::recv_flags::none)) {
      remote_.reset();  // a REQ socket without its reply cannot send again: start over
      return std::nullopt;
    }
    while (reply.more()) {  // a REP peer should send one frame; drain any extra
      zmq::message_t extra;
      if (!remote_->recv(extra, zmq::recv_flags::none)) break;
    }
    return reply.to_string();
  } catch (const zmq::error_t& error) {
    qCWarning(lc_pupil) << "Pupil Remote request" << command.c_str() << "failed:" << error.what();
    remote_.reset();
    return std::nullopt;
  }
}

std::optional<std::string> PupilWorker::notify(const std::string& topic, const std::string& payload) {
  if (!remote_) openRemote();
  try {
    if (!remote_->send(zmq::buffer(topic), zmq::send_flags::sndmore) ||
        !remote_->send(zmq::buffer(payload), zmq::send_flags::none)) {
      throw zmq::error_t();
    }
    zmq::message_t reply;
    if (!remote_->recv(reply, zmq::recv_flags::none)) {
      remote_.reset();
      return std::nullopt;
    }
    return reply.to_string();
  } catch (const zmq::error_t&) {
    remote_.reset();
    return std::nullopt;
  }
}

bool PupilWorker::syncClock() {
  const SessionClock clock = sink_->clock();
  const double before_s = clock.nowS();
  const auto reply = request("t");
  const double after_s = clock.nowS();
  if (!reply) return false;
  try {
    size_t used = 0;
    const double pupilTime_s = std::stod(*reply, &used);
    if (used == 0 || !std::isfinite(pupilTime_s)) return false;
    std::lock_guard lock(statsMutex_);
    clockOffset_s_ = pupilTime_s - 0.5 * (before_s + after_s);  // offset at the round trip's midpoint
    return true;
  } catch (const std::exception&) {
    qCWarning(lc_pupil) << "Pupil Remote 't' reply is not a number:" << reply->substr(0, 40).c_str();
    return false;
  }
}

void PupilWorker::guarded(const char* step, const std::function<void()>& body) {
  try {
    body();
  } catch (const std::exception& error) {
    lose(std::string(step) + " failed: " + error.what());
  } catch (...) {
    lose(std::string(step) + " failed with an unknown error");
  }
}

void PupilWorker::open() {
  guarded("connecting to Pupil Capture", [this] { connectToCapture(); });
}

void PupilWorker::connectToCapture() {
  if (!pollTimer_) {
    pollTimer_ = new QTimer(this);
    connect(pollTimer_, &QTimer::timeout, this, &PupilWorker::poll);
  }
  if (!detector_) {
    try {
      detector_ = std::make_unique<FaceDetector>(config_.face);
    } catch (const std::exception& error) {
      lose(error.what());
      return;
    }
  }
  if (!context_) context_ = std::make_unique<zmq::context_t>(1);
  const std::string where = endpoint(config_.host, config_.remotePort);
  const auto subPort = request("SUB_PORT");
  if (!subPort) return lose("Pupil Remote at " + where + " does not answer SUB_PORT");
  const auto pubPort = request("PUB_PORT");
  if (!pubPort) return lose("Pupil Remote at " + where + " does not answer PUB_PORT");
  int sub = 0, pub = 0;
  try {
    sub = std::stoi(*subPort);
    pub = std::stoi(*pubPort);
  } catch (const std::exception&) {
    return lose("Pupil Remote at " + where + " sent non-numeric ports '" + subPort->substr(0, 20) + "', '" +
                pubPort->substr(0, 20) + "'");
  }
  if (sub <= 0 || sub > 65535 || pub <= 0 || pub > 65535) return lose("Pupil Remote sent ports out of range");
  if (!syncClock()) return lose("Pupil Remote at " + where + " does not answer 't' with a time");
  const auto version = request("v");
  try {
    subscriber_ = makeSocket(*context_, zmq::socket_type::sub, 0);
    // Guard memory: ZeroMQ drops a peer that sends a frame larger than this.
    subscriber_->set(zmq::sockopt::maxmsgsize, static_cast<int64_t>(config_.maxImageBytes * 2));
    subscriber_->set(zmq::sockopt::rcvhwm, 10000);
    subscriber_->connect(endpoint(config_.host, sub));
    subscriber_->set(zmq::sockopt::subscribe, "gaze.");
    subscriber_->set(zmq::sockopt::subscribe, "frame.world");
    publisher_ = makeSocket(*context_, zmq::socket_type::pub, config_.requestTimeout_ms);
    publisher_->connect(endpoint(config_.host, pub));
  } catch (const zmq::error_t& error) {
    return lose(std::string("cannot connect to the Pupil IPC backbone: ") + error.what());
  }
  if (config_.startAnnotationPlugin) notify("notify.start_plugin", encodeStartPluginNotification("Annotation_Capture"));
  if (config_.startFramePublisher) notify("notify.start_plugin", encodeStartPluginNotification("Frame_Publisher"));
  lastTraffic_ms_ = sink_->clock().nowMs();
  lastGaze_ms_ = -1;
  haveScene_ = false;
  sink_->publishValue("attention", std::numeric_limits<double>::quiet_NaN());
  sink_->setState(DeviceState::Live, "Pupil Capture " + version.value_or("?") + " at " + where + ", SUB " +
                                         std::to_string(sub) + ", PUB " + std::to_string(pub));
  pollTimer_->start(config_.pollInterval_ms);
}

void PupilWorker::reopen() {
  close();
  open();
}

void PupilWorker::close() {
  if (pollTimer_) pollTimer_->stop();
  subscriber_.reset();
  publisher_.reset();
  remote_.reset();
}

void PupilWorker::lose(const std::string& reason) {
  close();
  sink_->setState(DeviceState::Lost, reason);
}

void PupilWorker::sendAnnotation(const QString& label, double sessionTime_s) {
  try {
    publishAnnotation(label, sessionTime_s);
  } catch (const std::exception& error) {  // an annotation lost is logged; the gaze goes on
    qCWarning(lc_pupil) << "annotation" << label << "not sent:" << error.what();
  }
}

void PupilWorker::publishAnnotation(const QString& label, double sessionTime_s) {
  const auto offset = clockOffset_s();
  if (!publisher_ || !offset) {
    qCWarning(lc_pupil) << "annotation" << label << "not sent: eye tracker not connected";
    return;
  }
  const std::string payload = encodeAnnotation(label.toStdString(), sessionTime_s + *offset, 0.0);
  try {
    const std::string topic = "annotation";
    if (publisher_->send(zmq::buffer(topic), zmq::send_flags::sndmore | zmq::send_flags::dontwait) &&
        publisher_->send(zmq::buffer(payload), zmq::send_flags::dontwait)) {
      std::lock_guard lock(statsMutex_);
      ++stats_.annotationsSent;
    }
  } catch (const zmq::error_t& error) {
    qCWarning(lc_pupil) << "annotation not sent:" << error.what();
  }
}

void PupilWorker::poll() {
  guarded("reading Pupil Capture's data", [this] { drainSubscriber(); });
}

void PupilWorker::drainSubscriber() {
  if (!subscriber_) return;
  const SessionClock clock = sink_->clock();
  constexpr int kMaxMessagesPerPoll = 5000;  // keep the event loop responsive under a flood
  for (int received = 0; received < kMaxMessagesPerPoll; ++received) {
    std::vector<std::string> parts;
    try {
      zmq::message_t part;
      if (!subscriber_->recv(part, zmq::recv_flags::dontwait)) break;
      parts.push_back(part.to_string());
      while (part.more()) {
        if (!subscriber_->recv(part, zmq::recv_flags::dontwait)) break;
        parts.push_back(part.to_string());
      }
    } catch (const zmq::error_t& error) {
      qCWarning(lc_pupil) << "subscriber receive failed:" << error.what();
      break;
    }
    lastTraffic_ms_ = clock.nowMs();
    handleMessage(parts);
  }
  const int64_t now = clock.nowMs();
  if (lastGaze_ms_ >= 0 && now - lastGaze_ms_ > config_.gazeStaleAfter_ms) {
    sink_->publishValue("attention", std::numeric_limits<double>::quiet_NaN());
  }
  if (now - lastTraffic_ms_ > config_.silenceBeforePing_ms) {
    // Silence: is Pupil Capture still there? (Also refreshes the clock offset.)
    if (!syncClock())
      return lose("no traffic for " + std::to_string(now - lastTraffic_ms_) + " ms and Pupil Remote does not answer");
    lastTraffic_ms_ = clock.nowMs();
  }
}

void PupilWorker::reject(PupilMessageError error, const std::string& topic, const std::string& reason) {
  uint64_t count = 0;
  {
    std::lock_guard lock(statsMutex_);
    count = ++stats_.rejected[static_cast<int>(error)];
  }
  if (count <= 20 || count % 1000 == 0) {
    qCWarning(lc_pupil).noquote() << "rejected" << pupilMessageErrorName(error) << "message on topic '"
                                  << QString::fromStdString(topic.substr(0, 64)) << "':" << reason.c_str() << "(#"
                                  << count << ")";
  }
}

void PupilWorker::handleMessage(std::vector<std::string>& parts) {
  {
    std::lock_guard lock(statsMutex_);
    ++stats_.messages;
  }
  const std::string& topic = parts.front();
  if (topic.size() > 256) return reject(PupilMessageError::Oversized, topic, "topic longer than 256 bytes");
  if (parts.size() < 2) return reject(PupilMessageError::MissingKey, topic, "no payload frame");
  if (parts[1].size() > config_.maxPayloadBytes) {
    return reject(PupilMessageError::Oversized, topic, "payload of " + std::to_string(parts[1].size()) + " bytes");
  }
  if (topic.rfind("gaze.", 0) == 0) return handleGaze(topic, parts[1]);
  if (topic.rfind("frame.world", 0) == 0) return handleSceneFrame(parts);
  std::lock_guard lock(statsMutex_);
  ++stats_.unknownTopic;
}

void PupilWorker::handleGaze(const std::string& topic, const std::string& payload) {
  const auto decoded = decodeGazeDatum(topic, payload.data(), payload.size());
  if (!decoded.value) return reject(decoded.error, topic, decoded.reason);
  const GazeDatum& gaze = *decoded.value;
  if (!std::isfinite(gaze.normX) || !std::isfinite(gaze.normY) || !std::isfinite(gaze.timestamp_s)) {
    return reject(PupilMessageError::WrongType, topic, "non-finite gaze values");
  }
  if (gaze.confidence < config_.confidenceThreshold) {
    std::lock_guard lock(statsMutex_);
    ++stats_.lowConfidence;
    return;
  }
  const SessionClock clock = sink_->clock();
  const auto offset = clockOffset_s();
  const int64_t now_ms = clock.nowMs();
  // Gaze time on the session clock; a datum stamped in the future or far past is clamped to now.
  int64_t t_ms = offset ? static_cast<int64_t>(std::llround((gaze.timestamp_s - *offset) * 1000.0)) : now_ms;
  if (t_ms > now_ms || t_ms < now_ms - 10000) t_ms = now_ms;
  const bool attention = haveScene_ && gazeOnFace(gaze.normX, gaze.normY, sceneSize_, sceneFaces_);
  lastGaze_ms_ = now_ms;
  sink_->publishValue("attention", haveScene_ ? (attention ? 1.0 : 0.0) : std::numeric_limits<double>::quiet_NaN());
  if (config_.gazeEventInterval_ms == 0 || now_ms - lastGazeEvent_ms_ >= config_.gazeEventInterval_ms) {
    lastGazeEvent_ms_ = now_ms;
    sink_->publishEvent({t_ms, "gaze", gaze.normX,
                         "{\"x\":" + jsonNumber(gaze.normX) + ",\"y\":" + jsonNumber(gaze.normY) +
                             ",\"confidence\":" + jsonNumber(gaze.confidence) +
                             ",\"attention\":" + (haveScene_ ? (attention ? "1" : "0") : "null") +
                             ",\"pupil_timestamp\":" + jsonNumber(gaze.timestamp_s) + "}"});
  }
  {
    std::lock_guard lock(statsMutex_);
    ++stats_.gaze;  // counted last: a reader seeing the count also sees the value and event
  }
  emit gazeAccepted(t_ms, gaze.normX, gaze.normY, gaze.confidence, attention);
}

void PupilWorker::handleSceneFrame(const std::vector<std::string>& parts) {
  const std::string& topic = parts.front();
  const auto header = decodeSceneFrameDatum(parts[1].data(), parts[1].size());
  if (!header.value) return reject(header.error, topic, header.reason);
  if (parts.size() < 3) return reject(PupilMessageError::MissingKey, topic, "no image frame after the header");
  if (parts[2].size() > config_.maxImageBytes) {
    return reject(PupilMessageError::Oversized, topic, "image of " + std::to_string(parts[2].size()) + " bytes");
  }
  const int64_t now_ms = sink_->clock().nowMs();
  if (haveScene_ && now_ms - lastFaceDetection_ms_ < config_.faceDetectionInterval_ms) return;  // throttle
  const auto image = decodeSceneImage(*header.value, parts[2].data(), parts[2].size());
  if (!image.value) return reject(image.error, topic, image.reason);
  lastFaceDetection_ms_ = now_ms;
  sceneSize_ = image.value->size();
  sceneFaces_ = detector_->detect(*image.value);
  haveScene_ = true;
  {
    std::lock_guard lock(statsMutex_);
    ++stats_.sceneFrames;
  }
  CameraFrame frame;
  frame.t_ms = now_ms;
  frame.index = header.value->index;
  frame.faces = sceneFaces_;
  frame.image = *image.value;
  emit sceneFrameProcessed(frame);
}

PupilSource::PupilSource(PupilConfig config, QObject* parent)
    : LiveSource("eye-tracker", {"attention"}, parent), config_(std::move(config)) {
  qRegisterMetaType<eiha::devices::CameraFrame>("eiha::devices::CameraFrame");
}

PupilSource::~PupilSource() { stop(); }

void PupilSource::sendAnnotation(const std::string& label) {
  std::lock_guard lock(statsMutex_);
  PupilWorker* worker = worker_.load();
  if (!worker) return;
  const double now_s = clock().nowS();
  QMetaObject::invokeMethod(worker, "sendAnnotation", Qt::QueuedConnection,
                            Q_ARG(QString, QString::fromStdString(label)), Q_ARG(double, now_s));
}

PupilTrafficStats PupilSource::stats() const {
  std::lock_guard lock(statsMutex_);
  PupilWorker* worker = worker_.load();
  return worker ? worker->stats() : finalStats_;
}

std::optional<double> PupilSource::clockOffset_s() const {
  std::lock_guard lock(statsMutex_);
  PupilWorker* worker = worker_.load();
  return worker ? worker->clockOffset_s() : std::nullopt;
}

void PupilSource::takeImages(std::vector<SourceImage>& out) {
  std::lock_guard lock(sceneMutex_);
  if (sceneTaken_ || latestScene_.bgr.empty()) return;
  out.push_back(latestScene_);
  sceneTaken_ = true;
}

QObject* PupilSource::createWorker() {
  auto* worker = new PupilWorker(config_, this);
  connect(worker, &PupilWorker::sceneFrameProcessed, this, &PupilSource::sceneFrameProcessed, Qt::DirectConnection);
  connect(
      worker, &PupilWorker::sceneFrameProcessed, this,
      [this](const CameraFrame& frame) {
        std::lock_guard lock(sceneMutex_);
        latestScene_ = {"scene_camera", frame.t_ms, frame.image};
        sceneTaken_ = false;
      },
      Qt::DirectConnection);
  std::lock_guard lock(statsMutex_);
  worker_.store(worker);
  return worker;
}

void PupilSource::startWorker(QObject* worker) {
  QMetaObject::invokeMethod(static_cast<PupilWorker*>(worker), &PupilWorker::open, Qt::QueuedConnection);
}

void PupilSource::reconnectWorker(QObject* worker) {
  QMetaObject::invokeMethod(static_cast<PupilWorker*>(worker), &PupilWorker::reopen, Qt::QueuedConnection);
}

void PupilSource::stopWorker(QObject* worker) {
  auto* pupil = static_cast<PupilWorker*>(worker);
  pupil->close();
  std::lock_guard lock(statsMutex_);
  finalStats_ = pupil->stats();
  worker_.store(nullptr);
}

}  // namespace eiha::devices
