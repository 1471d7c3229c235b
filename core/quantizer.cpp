#include "core/quantizer.h"

#include <cmath>
#include <stdexcept>

namespace eiha::core {

Quantizer::Quantizer(const SensorLayout& layout) {
  ranges_.reserve(layout.size());
  for (const SensorVariable& v : layout.variables()) {
    if (!(v.hi > v.lo)) throw std::invalid_argument("variable '" + v.name + "' has an empty range");
    if (v.bins < 1 || v.bins > kMaxBins)
      throw std::invalid_argument("variable '" + v.name + "' must have 1.." + std::to_string(kMaxBins) + " bins");
    ranges_.push_back({v.lo, v.hi - v.lo, v.bins});
    if (v.bins > maxBins_) maxBins_ = v.bins;
  }
}

uint8_t Quantizer::bin(size_t index, double value) const {
  const Range& r = ranges_[index];
  if (std::isnan(value)) return 0;
  double n = (value - r.lo) / r.span;
  if (n <= 0.0) return 0;
  if (n >= 1.0) return static_cast<uint8_t>(r.bins - 1);
  return static_cast<uint8_t>(std::ceil(n * r.bins) - 1.0);
}

std::vector<uint8_t> Quantizer::quantize(const std::vector<double>& values) const {
  std::vector<uint8_t> out;
  quantize(values, out);
  return out;
}

void Quantizer::quantize(const std::vector<double>& values, std::vector<uint8_t>& out) const {
  if (values.size() != ranges_.size())
    throw std::invalid_argument("frame has " + std::to_string(values.size()) + " values, layout has " +
                                std::to_string(ranges_.size()));
  out.resize(values.size());
  for (size_t i = 0; i < values.size(); ++i) out[i] = bin(i, values[i]);
}

}  // namespace eiha::core
