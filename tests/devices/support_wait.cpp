#include "tests/devices/support_wait.h"

#include <QTest>

namespace eiha::devices::testing {

bool waitUntil(const std::function<bool()>& condition, int timeout_ms) {
  return QTest::qWaitFor(condition, timeout_ms);
}

bool waitForState(const LiveSource& source, DeviceState state, int timeout_ms) {
  return waitUntil([&] { return source.state() == state; }, timeout_ms);
}

}  // namespace eiha::devices::testing
