// The device manager's reconnection: a device that is lost is asked to reconnect with a
// doubling delay until it is live again; the trial sees NaN while it is lost and the
// device_lost / device_back events.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <mutex>

#include "core/sensor_layout.h"
#include "devices/device_manager.h"
#include "tests/devices/support_wait.h"

using namespace eiha::devices;
using eiha::devices::testing::waitForState;
using eiha::devices::testing::waitUntil;

namespace {

/// A device whose worker comes up live, and which fails its first `failures`
/// reconnect attempts after a loss before it connects again. Records the session
/// time of every reconnect attempt.
class FlakyDevice : public LiveSource {
 public:
  explicit FlakyDevice(int failures) : LiveSource("drum", {"beat_detected"}), failuresLeft_(failures) {}
  ~FlakyDevice() override { stop(); }

  std::vector<int64_t> attemptTimes() const {
    std::lock_guard lock(mutex_);
    return attempts_;
  }
  void loseConnection() { setState(DeviceState::Lost, "cable pulled"); }

 protected:
  QObject* createWorker() override { return new QObject; }
  void startWorker(QObject* worker) override {
    QMetaObject::invokeMethod(
        worker,
        [this] {
          publishValue("beat_detected", 0.0);
          setState(DeviceState::Live, "connected");
        },
        Qt::QueuedConnection);
  }
  void reconnectWorker(QObject* worker) override {
    QMetaObject::invokeMethod(
        worker,
        [this] {
          {
            std::lock_guard lock(mutex_);
            attempts_.push_back(clock().nowMs());
          }
          if (failuresLeft_.fetch_sub(1) > 0) {
            setState(DeviceState::Lost, "still no device");
          } else {
            publishValue("beat_detected", 0.0);
            setState(DeviceState::Live, "connected again");
          }
        },
        Qt::QueuedConnection);
  }
  void stopWorker(QObject*) override {}

 private:
  std::atomic<int> failuresLeft_;
  mutable std::mutex mutex_;
  std::vector<int64_t> attempts_;
};

}  // namespace

TEST(DeviceManager, ReconnectsALostDeviceWithADoublingDelay) {
  DeviceManagerConfig config;
  config.checkInterval_ms = 10;
  config.firstRetryDelay_ms = 100;
  config.maxRetryDelay_ms = 400;
  DeviceManager manager(config);
  auto owned = std::make_unique<FlakyDevice>(2);  // fails twice, the third attempt connects
  FlakyDevice* device = owned.get();
  manager.add(std::move(owned));
  manager.start(SessionClock());
  ASSERT_TRUE(waitForState(*device, DeviceState::Live));

  const auto layout = eiha::core::SensorLayout::paperDefault();
  eiha::core::SensorimotorFrame frame;
  frame.values.assign(layout.size(), 0.0);
  std::vector<eiha::core::TrialEvent> events;
  device->sample(0, layout, frame, events);
  EXPECT_EQ(frame.values[layout.require("beat_detected")], 0.0);

  device->loseConnection();
  device->sample(100, layout, frame, events);
  EXPECT_TRUE(std::isnan(frame.values[layout.require("beat_detected")]));  // missing while lost

  ASSERT_TRUE(waitUntil([&] { return device->attemptTimes().size() >= 3 && device->state() == DeviceState::Live; },
                        10000));
  const auto times = device->attemptTimes();
  ASSERT_EQ(times.size(), 3u);
  EXPECT_EQ(manager.reconnectAttempts("drum"), 3);
  // Delays 100, 200, 400 ms (doubling, capped at 400): gaps between attempts of at least
  // about 200 and 400 ms (the watchdog checks every 10 ms).
  EXPECT_GE(times[1] - times[0], 190);
  EXPECT_GE(times[2] - times[1], 390);

  device->sample(5000, layout, frame, events);
  EXPECT_EQ(frame.values[layout.require("beat_detected")], 0.0);  // values again
  int lost = 0, back = 0;
  for (const auto& e : events) {
    lost += e.kind == "device_lost";
    back += e.kind == "device_back";
  }
  EXPECT_EQ(lost, 1);  // one loss announced, however many failed attempts
  EXPECT_EQ(back, 1);
  manager.stop();
  EXPECT_EQ(device->state(), DeviceState::Stopped);
}
