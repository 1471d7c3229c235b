#include "core/experience_window.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace eiha::core {

const std::vector<double>& countLogTable(size_t n) {
  static std::mutex mutex;
  static std::map<size_t, std::unique_ptr<std::vector<double>>> tables;
  std::lock_guard<std::mutex> lock(mutex);
  auto& table = tables[n];
  if (!table) {
    table = std::make_unique<std::vector<double>>(n + 1, 0.0);
    for (size_t c = 1; c <= n; ++c) (*table)[c] = static_cast<double>(c) * std::log2(static_cast<double>(c));
  }
  return *table;
}

ExperienceWindow::ExperienceWindow(const std::vector<const std::vector<uint8_t>*>& frames) {
  horizon_ = frames.size();
  if (horizon_ == 0) throw std::invalid_argument("an experience window needs at least one frame");
  variables_ = frames.front()->size();
  bins_.resize(variables_ * horizon_);
  for (size_t j = 0; j < horizon_; ++j) {
    const std::vector<uint8_t>& frame = *frames[j];
    if (frame.size() != variables_) throw std::invalid_argument("frames of one window differ in size");
    for (size_t k = 0; k < variables_; ++k) bins_[k * horizon_ + j] = frame[k];
  }
  computeMarginals();
}

ExperienceWindow::ExperienceWindow(size_t variables, size_t horizon, std::vector<uint8_t> variableMajorBins)
    : variables_(variables), horizon_(horizon), bins_(std::move(variableMajorBins)) {
  if (bins_.size() != variables_ * horizon_) throw std::invalid_argument("window size mismatch");
  if (horizon_ == 0) throw std::invalid_argument("an experience window needs at least one frame");
  computeMarginals();
}

void ExperienceWindow::computeMarginals() {
  const std::vector<double>& clogc = countLogTable(horizon_);
  marginal_.assign(variables_, 0.0);
  constant_.assign(variables_, 0);
  const bool withMasks = horizon_ <= 64;
  if (withMasks) {
    maskStart_.assign(variables_ + 1, 0);
    masks_.clear();
  }
  std::array<uint16_t, 256> counts;
  std::array<uint64_t, 256> byBin;
  for (size_t k = 0; k < variables_; ++k) {
    const uint8_t* x = series(k);
    size_t top = 0;  // the highest bin present: bins above it count 0 and add nothing
    for (size_t j = 0; j < horizon_; ++j) top = std::max<size_t>(top, x[j]);
    std::fill(counts.begin(), counts.begin() + static_cast<std::ptrdiff_t>(top + 1), uint16_t{0});
    for (size_t j = 0; j < horizon_; ++j) ++counts[x[j]];
    double s = 0.0;
    bool constant = false;
    for (size_t b = 0; b <= top; ++b) {
      s += clogc[counts[b]];
      if (counts[b] == horizon_) constant = true;
    }
    marginal_[k] = s;
    constant_[k] = constant ? 1 : 0;
    if (withMasks) {
      maskStart_[k] = static_cast<uint32_t>(masks_.size());
      std::fill(byBin.begin(), byBin.begin() + static_cast<std::ptrdiff_t>(top + 1), uint64_t{0});
      for (size_t j = 0; j < horizon_; ++j) byBin[x[j]] |= uint64_t{1} << j;
      for (size_t b = 0; b <= top; ++b)
        if (byBin[b]) masks_.push_back(byBin[b]);
    }
  }
  if (withMasks) maskStart_[variables_] = static_cast<uint32_t>(masks_.size());
}

}  // namespace eiha::core
