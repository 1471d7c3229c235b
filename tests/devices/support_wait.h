#pragma once

#include <chrono>
#include <functional>

#include "devices/live_source.h"

namespace eiha::devices::testing {

/// Processes events until `condition` holds or `timeout_ms` passes; true when it held.
/// Waits on the Qt event loop (QTest::qWaitFor), never on a fixed sleep.
bool waitUntil(const std::function<bool()>& condition, int timeout_ms = 10000);

/// Waits for `source` to reach `state` (see waitUntil).
bool waitForState(const LiveSource& source, DeviceState state, int timeout_ms = 10000);

}  // namespace eiha::devices::testing
