#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace eiha::core {

/// The quantised content of one experience: h time-aligned samples of N
/// variables, stored variable-major (all h bins of variable 0, then variable 1...),
/// with each variable's marginal entropy term cached:
///   S_k = sum over bins b of c_b * log2(c_b), c_b = count of bin b in the h samples,
/// so that H(X_k) = log2(h) - S_k / h (bits). Immutable after construction.
class ExperienceWindow {
 public:
  ExperienceWindow() = default;
  /// `frames` are the h quantised frames of the window, oldest first, each with N bins.
  explicit ExperienceWindow(const std::vector<const std::vector<uint8_t>*>& frames);
  /// Directly from variable-major bins (size variables * horizon).
  ExperienceWindow(size_t variables, size_t horizon, std::vector<uint8_t> variableMajorBins);

  size_t variables() const { return variables_; }
  size_t horizon() const { return horizon_; }
  /// The h bins of variable `k`, oldest first.
  const uint8_t* series(size_t k) const { return bins_.data() + k * horizon_; }
  uint8_t at(size_t k, size_t j) const { return bins_[k * horizon_ + j]; }
  /// Cached S_k (see class comment).
  double marginalTerm(size_t k) const { return marginal_[k]; }
  /// True when variable k has one bin value throughout the window.
  bool isConstant(size_t k) const { return constant_[k] != 0; }
  const std::vector<uint8_t>& bins() const { return bins_; }

  /// Position masks (horizon <= 64 only): for each bin value present in variable k,
  /// a bit mask of the samples j holding it. The joint count of bins (a, b) of two
  /// windows is popcount(maskA & maskB), which makes the joint entropy cheap when a
  /// variable takes few values in a window (the usual case).
  bool hasMasks() const { return !maskStart_.empty(); }
  const uint64_t* masksBegin(size_t k) const { return masks_.data() + maskStart_[k]; }
  size_t maskCount(size_t k) const { return maskStart_[k + 1] - maskStart_[k]; }

 private:
  void computeMarginals();

  size_t variables_ = 0;
  size_t horizon_ = 0;
  std::vector<uint8_t> bins_;
  std::vector<double> marginal_;
  std::vector<uint8_t> constant_;
  std::vector<uint64_t> masks_;
  std::vector<uint32_t> maskStart_;  // variables + 1 offsets into masks_
};

/// c * log2(c) for c = 0..n (0 log 0 = 0); shared by the fast kernel and the window.
const std::vector<double>& countLogTable(size_t n);

}  // namespace eiha::core
