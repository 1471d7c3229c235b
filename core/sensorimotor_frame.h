#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace eiha::core {

/// One 10 Hz sample of every sensorimotor variable, in SensorLayout order.
/// A value that no source could supply (a lost device) is NaN ("missing").
struct SensorimotorFrame {
  int64_t t_ms = 0;            ///< session clock, milliseconds since trial start
  std::vector<double> values;  ///< one per layout variable, in the variable's unit

  static constexpr double missing() { return std::numeric_limits<double>::quiet_NaN(); }
  static bool isMissing(double v) { return std::isnan(v); }
};

}  // namespace eiha::core
