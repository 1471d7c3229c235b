#pragma once

#include <chrono>
#include <cstdint>

namespace eiha::devices {

/// The one clock every device timestamps with: milliseconds since an origin
/// (the trial start) on std::chrono::steady_clock. A plain value, copied into
/// every worker at start. Thread safe (immutable).
class SessionClock {
 public:
  using Clock = std::chrono::steady_clock;

  /// A clock whose origin is now.
  SessionClock() : origin_(Clock::now()) {}
  explicit SessionClock(Clock::time_point origin) : origin_(origin) {}

  /// Milliseconds since the origin (may be negative before it).
  int64_t nowMs() const;
  /// Seconds since the origin, with sub-millisecond resolution.
  double nowS() const;
  /// Session milliseconds of a steady_clock time point.
  int64_t toMs(Clock::time_point when) const;
  Clock::time_point origin() const { return origin_; }

 private:
  Clock::time_point origin_;  // immutable
};

}  // namespace eiha::devices
