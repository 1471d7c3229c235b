#include "devices/device_manager.h"

#include <algorithm>

#include <QThread>
#include <QTimer>

#include "devices/logging.h"

namespace eiha::devices {

DeviceManager::DeviceManager(DeviceManagerConfig config, QObject* parent) : QObject(parent), config_(config) {}

DeviceManager::~DeviceManager() { stop(); }

void DeviceManager::add(std::unique_ptr<LiveSource> source) {
  connect(source.get(), &LiveSource::stateChanged, this, &DeviceManager::deviceStateChanged, Qt::DirectConnection);
  std::lock_guard lock(mutex_);
  entries_.push_back(Entry{std::move(source)});
}

void DeviceManager::start(SessionClock clock) {
  if (watchdogThread_) return;
  clock_ = clock;
  for (auto& entry : entries_) entry.source->start(clock);
  watchdogThread_ = new QThread();
  watchdogThread_->setObjectName(QStringLiteral("device-manager"));
  watchdogTimer_ = new QTimer();
  watchdogTimer_->setInterval(config_.checkInterval_ms);
  watchdogTimer_->moveToThread(watchdogThread_);
  connect(
      watchdogTimer_, &QTimer::timeout, watchdogTimer_, [this] { checkDevices(); }, Qt::DirectConnection);
  connect(watchdogThread_, &QThread::started, watchdogTimer_, qOverload<>(&QTimer::start));
  connect(watchdogThread_, &QThread::finished, watchdogTimer_, &QObject::deleteLater);
  watchdogThread_->start();
}

void DeviceManager::stop() {
  if (watchdogThread_) {
    QMetaObject::invokeMethod(
        watchdogTimer_,
        [timer = watchdogTimer_] {
          timer->stop();
          QThread::currentThread()->quit();
        },
        Qt::QueuedConnection);
    watchdogThread_->wait();
    delete watchdogThread_;
    watchdogThread_ = nullptr;
    watchdogTimer_ = nullptr;
  }
  for (auto& entry : entries_) entry.source->stop();
}

std::vector<LiveSource*> DeviceManager::sources() const {
  std::lock_guard lock(mutex_);
  std::vector<LiveSource*> result;
  for (const auto& entry : entries_) result.push_back(entry.source.get());
  return result;
}

std::vector<std::pair<std::string, DeviceState>> DeviceManager::states() const {
  std::lock_guard lock(mutex_);
  std::vector<std::pair<std::string, DeviceState>> result;
  for (const auto& entry : entries_) result.emplace_back(entry.source->name(), entry.source->state());
  return result;
}

int DeviceManager::reconnectAttempts(const std::string& name) const {
  std::lock_guard lock(mutex_);
  for (const auto& entry : entries_) {
    if (entry.source->name() == name) return entry.attempts;
  }
  return 0;
}

void DeviceManager::checkDevices() {
  const int64_t now = clock_.nowMs();
  std::vector<LiveSource*> toReconnect;
  {
    std::lock_guard lock(mutex_);
    for (auto& entry : entries_) {
      const DeviceState state = entry.source->state();
      if (state == DeviceState::Lost) {
        if (entry.retryAt_ms < 0) {
          entry.retryDelay_ms = entry.retryDelay_ms == 0 ? config_.firstRetryDelay_ms
                                                         : std::min(entry.retryDelay_ms * 2, config_.maxRetryDelay_ms);
          entry.retryAt_ms = now + entry.retryDelay_ms;
        } else if (now >= entry.retryAt_ms) {
          entry.retryAt_ms = -1;
          ++entry.attempts;
          toReconnect.push_back(entry.source.get());
        }
      } else if (state == DeviceState::Live) {
        entry.retryAt_ms = -1;
        entry.retryDelay_ms = 0;
      }
    }
  }
  for (LiveSource* source : toReconnect) {
    qCInfo(lc_devices) << "reconnecting" << source->name().c_str();
    source->reconnect();
  }
}

}  // namespace eiha::devices
