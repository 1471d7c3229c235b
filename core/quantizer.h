#pragma once

#include <cstdint>
#include <vector>

#include "core/sensor_layout.h"

namespace eiha::core {

/// Maps raw values to equal-width bins over each variable's range [lo, hi]
/// (8 bins by default). Values outside the range are clipped to the first or
/// last bin: n = clip((v - lo) / (hi - lo), 0, 1); bin = 0 if n <= 0, else
/// ceil(n * bins) - 1. A missing value (NaN) goes to bin 0.
class Quantizer {
 public:
  explicit Quantizer(const SensorLayout& layout);

  /// Bin of `value` for variable `index`.
  uint8_t bin(size_t index, double value) const;
  /// Bins of a whole frame (values.size() must equal the layout size).
  std::vector<uint8_t> quantize(const std::vector<double>& values) const;
  void quantize(const std::vector<double>& values, std::vector<uint8_t>& out) const;

  /// Largest number of bins of any variable (at most kMaxBins).
  int maxBins() const { return maxBins_; }
  static constexpr int kMaxBins = 16;

 private:
  struct Range {
    double lo;
    double span;
    int bins;
  };
  std::vector<Range> ranges_;
  int maxBins_ = 0;
};

}  // namespace eiha::core
