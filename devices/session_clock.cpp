#include "devices/session_clock.h"

namespace eiha::devices {

int64_t SessionClock::nowMs() const { return toMs(Clock::now()); }

double SessionClock::nowS() const { return std::chrono::duration<double>(Clock::now() - origin_).count(); }

int64_t SessionClock::toMs(Clock::time_point when) const {
  return std::chrono::duration_cast<std::chrono::milliseconds>(when - origin_).count();
}

}  // namespace eiha::devices
