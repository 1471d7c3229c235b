#pragma once

#include <memory>
#include <string>
#include <vector>

#include <QObject>
#include <QString>

#include "devices/live_source.h"
#include "devices/session_clock.h"

class QThread;
class QTimer;

namespace eiha::devices {

/// Reconnection policy of the device manager.
struct DeviceManagerConfig {
  int checkInterval_ms = 250;    ///< how often device states are checked
  int firstRetryDelay_ms = 500;  ///< wait after a loss before the first reconnect
  int maxRetryDelay_ms = 5000;   ///< the retry delay doubles up to this
};

/// Starts, watches and stops the live devices of a trial. While a device is
/// lost it asks it to reconnect, with a doubling delay, for as long as the
/// trial runs; its variables are NaN meanwhile (LiveSource::sample) and the
/// trial goes on.
///
/// Thread affinity: construct, add, start and stop on one thread (the trial's
/// or the GUI's). The watchdog runs in its own QThread "device-manager", so it
/// works whether or not the owning thread runs an event loop. states() and
/// sources() are thread safe.
class DeviceManager : public QObject {
  Q_OBJECT

 public:
  explicit DeviceManager(DeviceManagerConfig config = {}, QObject* parent = nullptr);
  ~DeviceManager() override;

  /// Takes ownership of a device (before start()).
  void add(std::unique_ptr<LiveSource> source);
  /// Starts every device on `clock` and the watchdog.
  void start(SessionClock clock);
  /// Stops the watchdog and every device (joins their threads). Idempotent.
  void stop();

  /// The devices, for the frame assembler (owned by the manager).
  std::vector<LiveSource*> sources() const;
  /// Name and state of every device.
  std::vector<std::pair<std::string, DeviceState>> states() const;
  /// Number of reconnect attempts made so far for `name`.
  int reconnectAttempts(const std::string& name) const;

 signals:
  /// A device changed state (forwarded from LiveSource::stateChanged).
  void deviceStateChanged(QString source, eiha::devices::DeviceState state, QString reason);

 private:
  void checkDevices();  // watchdog thread

  struct Entry {
    std::unique_ptr<LiveSource> source;
    int64_t retryAt_ms = -1;  // session ms of the next reconnect attempt, -1 = none scheduled
    int retryDelay_ms = 0;
    int attempts = 0;
  };
  const DeviceManagerConfig config_;  // immutable
  mutable std::mutex mutex_;          // guards entries_' scheduling fields
  std::vector<Entry> entries_;        // the vector itself is fixed after start()
  SessionClock clock_;
  QThread* watchdogThread_ = nullptr;
  QTimer* watchdogTimer_ = nullptr;  // lives in watchdogThread_
};

}  // namespace eiha::devices
