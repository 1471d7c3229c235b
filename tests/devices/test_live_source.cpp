// LiveSource's state store: a state change and its reason are one update, so a
// reader on another thread never sees a state with the reason of another change.

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "devices/live_source.h"

using namespace eiha::devices;

namespace {

/// A device without a worker: only its store is exercised.
class StoreOnlyDevice : public LiveSource {
 public:
  StoreOnlyDevice() : LiveSource("camera", {"face_detected"}) {}

 protected:
  QObject* createWorker() override { return new QObject; }
  void startWorker(QObject*) override {}
  void reconnectWorker(QObject*) override {}
  void stopWorker(QObject*) override {}
};

}  // namespace

TEST(LiveSourceState, StateAndReasonChangeTogether) {
  StoreOnlyDevice device;
  std::atomic<bool> done{false};
  // The writer flips between two states, each always given with its own reason.
  std::thread writer([&] {
    for (int i = 0; i < 200000; ++i) {
      if (i % 2 == 0)
        device.setState(DeviceState::Live, "live reason");
      else
        device.setState(DeviceState::Lost, "lost reason");
    }
    done = true;
  });
  int64_t reads = 0, mismatches = 0;
  while (!done) {
    const LiveSource::Status status = device.status();
    ++reads;
    if (status.state == DeviceState::Live && status.reason != "live reason") ++mismatches;
    if (status.state == DeviceState::Lost && status.reason != "lost reason") ++mismatches;
  }
  writer.join();
  EXPECT_GT(reads, 1000);
  EXPECT_EQ(mismatches, 0) << "of " << reads << " reads";
  const LiveSource::Status last = device.status();
  EXPECT_EQ(last.state, DeviceState::Lost);  // the 200000th change (odd index) is Lost
  EXPECT_EQ(last.reason, "lost reason");
}

TEST(LiveSourceState, StoppingRecordsItsReason) {
  StoreOnlyDevice device;
  device.start(SessionClock());
  EXPECT_EQ(device.status().state, DeviceState::Connecting);
  EXPECT_EQ(device.status().reason, "starting");
  device.stop();
  EXPECT_EQ(device.status().state, DeviceState::Stopped);
  EXPECT_EQ(device.status().reason, "stopped");
}
