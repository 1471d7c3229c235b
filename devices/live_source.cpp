#include "devices/live_source.h"

#include <cmath>
#include <limits>

#include <QMetaObject>
#include <QThread>

#include "devices/logging.h"

namespace eiha::devices {

namespace {
std::string jsonEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out;
}
}  // namespace

LiveSource::LiveSource(std::string name, std::vector<std::string> variables, QObject* parent)
    : QObject(parent), name_(std::move(name)), variables_(std::move(variables)) {
  qRegisterMetaType<eiha::devices::DeviceState>("eiha::devices::DeviceState");
  for (const auto& variable : variables_) latest_[variable] = std::numeric_limits<double>::quiet_NaN();
}

LiveSource::~LiveSource() {
  // Subclasses call stop() in their destructors (the worker needs their vtable);
  // this is the last line of defence.
  if (thread_) {
    thread_->quit();
    thread_->wait();
    delete thread_;
  }
}

void LiveSource::start(SessionClock clock) {
  if (thread_) return;
  {
    std::lock_guard lock(mutex_);
    clock_ = clock;
  }
  thread_ = new QThread();
  thread_->setObjectName(QString::fromStdString(name_));
  worker_ = createWorker();
  worker_->moveToThread(thread_);
  connect(thread_, &QThread::finished, worker_, &QObject::deleteLater);
  setState(DeviceState::Connecting, "starting");
  thread_->start();
  startWorker(worker_);
}

void LiveSource::stop() {
  if (!thread_) return;
  QObject* workerObject = worker_;
  QMetaObject::invokeMethod(
      workerObject,
      [this, workerObject] {
        stopWorker(workerObject);
        QThread::currentThread()->quit();
      },
      Qt::QueuedConnection);
  thread_->wait();
  delete thread_;
  thread_ = nullptr;
  worker_ = nullptr;
  {
    std::lock_guard lock(mutex_);
    state_.store(DeviceState::Stopped);
    lastReason_ = "stopped";
  }
  emit stateChanged(QString::fromStdString(name_), DeviceState::Stopped, QStringLiteral("stopped"));
}

void LiveSource::reconnect() {
  if (!worker_) return;
  setState(DeviceState::Reconnecting, "reconnecting");
  reconnectWorker(worker_);
}

SessionClock LiveSource::clock() const {
  std::lock_guard lock(mutex_);
  return clock_;
}

std::string LiveSource::lastReason() const {
  std::lock_guard lock(mutex_);
  return lastReason_;
}

LiveSource::Status LiveSource::status() const {
  std::lock_guard lock(mutex_);
  return {state_.load(), lastReason_};
}

void LiveSource::publishValue(const std::string& variable, double value) {
  std::lock_guard lock(mutex_);
  latest_[variable] = value;
}

void LiveSource::publishPulse(const std::string& variable) {
  std::lock_guard lock(mutex_);
  pulsed_.insert(variable);
}

void LiveSource::publishEvent(eiha::core::TrialEvent event) {
  std::lock_guard lock(mutex_);
  pending_.push_back(std::move(event));
  // A trial that stops sampling must not grow memory without bound.
  constexpr size_t kMaxPending = 10000;
  if (pending_.size() > kMaxPending)
    pending_.erase(pending_.begin(), pending_.begin() + (pending_.size() - kMaxPending));
}

void LiveSource::setState(DeviceState state, const std::string& reason) {
  {
    // State and reason change together, under the mutex (status() reads both under it).
    std::lock_guard lock(mutex_);
    if (state_.load() == state) return;
    state_.store(state);
    lastReason_ = reason;
    const int64_t now = clock_.nowMs();
    const std::string detail = "{\"source\":\"" + jsonEscape(name_) + "\",\"reason\":\"" + jsonEscape(reason) + "\"}";
    if (state == DeviceState::Live) {
      if (lostAnnounced_) pending_.push_back({now, "device_back", 0.0, detail});
      lostAnnounced_ = false;
    } else if (state == DeviceState::Lost && !lostAnnounced_) {
      pending_.push_back({now, "device_lost", 0.0, detail});
      lostAnnounced_ = true;
    }
  }
  if (state == DeviceState::Lost) {
    qCWarning(lc_devices) << name_.c_str() << "lost:" << reason.c_str();
  } else {
    qCInfo(lc_devices) << name_.c_str() << deviceStateName(state) << reason.c_str();
  }
  emit stateChanged(QString::fromStdString(name_), state, QString::fromStdString(reason));
}

void LiveSource::sample(int64_t t_ms, const eiha::core::SensorLayout& layout, eiha::core::SensorimotorFrame& frame,
                        std::vector<eiha::core::TrialEvent>& events) {
  (void)t_ms;
  const bool live = state_.load() == DeviceState::Live;
  std::lock_guard lock(mutex_);
  for (const auto& [variable, value] : latest_) {
    const auto index = layout.indexOf(variable);
    if (!index || *index >= frame.values.size()) continue;
    const double current = pulsed_.count(variable) ? 1.0 : value;
    frame.values[*index] = live ? current : eiha::core::SensorimotorFrame::missing();
  }
  pulsed_.clear();
  events.insert(events.end(), pending_.begin(), pending_.end());
  pending_.clear();
}

}  // namespace eiha::devices
