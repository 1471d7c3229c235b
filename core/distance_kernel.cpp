#include "core/distance_kernel.h"

#include <cmath>
#include <stdexcept>

#include "core/distance_kernel_terms.h"

namespace eiha::core::kernel {

namespace {

bool cpuHas(Path path) {
  switch (path) {
    case Path::Portable:
      return true;
    case Path::Avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
    case Path::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vpopcntdq") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("popcnt");
  }
  return false;
}

Path chooseFastest() {
  if (cpuHas(Path::Avx512)) return Path::Avx512;
  if (cpuHas(Path::Avx2)) return Path::Avx2;
  return Path::Portable;
}

void checkPackable(const ExperienceWindow& window) {
  if (window.horizon() > kMaxPackedHorizon || !window.hasMasks())
    throw std::invalid_argument("windows above " + std::to_string(kMaxPackedHorizon) + " samples are not bit-sliced");
}

uint8_t quantise(double marginalTerm, double scale) {
  return static_cast<uint8_t>(std::lround(marginalTerm * scale));
}

}  // namespace

const char* pathName(Path path) {
  switch (path) {
    case Path::Portable:
      return "portable";
    case Path::Avx2:
      return "avx2";
    case Path::Avx512:
      return "avx512-vpopcntdq";
  }
  return "?";
}

std::string unsupportedReason(Path path) {
  if (cpuHas(path)) return {};
  if (path == Path::Avx2) return "CPU lacks avx2 or popcnt";
  return "CPU lacks avx512f, avx512bw, avx512vl or avx512vpopcntdq";
}

std::vector<Path> availablePaths() {
  std::vector<Path> paths;
  for (Path p : {Path::Portable, Path::Avx2, Path::Avx512})
    if (cpuHas(p)) paths.push_back(p);
  return paths;
}

Path selectedPath() {
  static const Path path = chooseFastest();
  return path;
}

double quantisationScale(size_t horizon) {
  const double h = static_cast<double>(horizon);
  const double largest = h * std::log2(h);  // S_k <= h log2 h (all samples in one bin)
  double scale = 64.0;
  while (largest * scale > 255.0) scale /= 2.0;
  return scale;
}

// ---- WindowBlocks ----

WindowBlocks::WindowBlocks(size_t variables, size_t horizon) : variables_(variables), horizon_(horizon) {
  if (horizon_ == 0 || horizon_ > kMaxPackedHorizon)
    throw std::invalid_argument("windows of " + std::to_string(horizon_) + " samples are not bit-sliced");
}

void WindowBlocks::append(const ExperienceWindow& window) {
  checkPackable(window);
  if (window.variables() != variables_ || window.horizon() != horizon_)
    throw std::invalid_argument("experience windows differ in shape");
  if (count_ % kLanes == 0) {
    words_.resize(words_.size() + variables_ * kLanes, 0);
    quantised_.resize(quantised_.size() + variables_ * kLanes, 0);
  }
  const size_t block = count_ / kLanes, lane = count_ % kLanes;
  const double scale = quantisationScale(horizon_);
  std::vector<uint32_t> overflow;
  for (size_t k = 0; k < variables_; ++k) {
    const size_t nb = window.maskCount(k);
    const uint64_t* m = window.masksBegin(k);
    uint64_t word = 0;
    if (nb > kSlots) {
      word = detail::kOverflowBit;
      overflow.push_back(static_cast<uint32_t>(nb));
      for (size_t t = 0; t < nb; ++t) overflow.push_back(static_cast<uint32_t>(m[t]));
    } else {
      for (size_t t = 0; t + 1 < nb; ++t) word |= m[t] << (t * horizon_);
    }
    const size_t at = (block * variables_ + k) * kLanes + lane;
    words_[at] = word;
    quantised_[at] = quantise(window.marginalTerm(k), scale);
  }
  overflow_.push_back(std::move(overflow));
  overflowDirty_ = true;
  ++count_;
}

void WindowBlocks::moveLastTo(size_t index) {
  if (index >= count_) throw std::out_of_range("no stored window at that index");
  const size_t last = count_ - 1;
  if (index != last) {
    const size_t lb = last / kLanes, ll = last % kLanes, ib = index / kLanes, il = index % kLanes;
    for (size_t k = 0; k < variables_; ++k) {
      words_[(ib * variables_ + k) * kLanes + il] = words_[(lb * variables_ + k) * kLanes + ll];
      quantised_[(ib * variables_ + k) * kLanes + il] = quantised_[(lb * variables_ + k) * kLanes + ll];
    }
    overflow_[index] = std::move(overflow_[last]);
  }
  // The vacated lane reads as constant variables without overflow (lanes past size() are computed too).
  const size_t lb = last / kLanes, ll = last % kLanes;
  for (size_t k = 0; k < variables_; ++k) words_[(lb * variables_ + k) * kLanes + ll] = 0;
  overflow_.pop_back();
  --count_;
  if (count_ % kLanes == 0) {
    words_.resize(blocks() * variables_ * kLanes);
    quantised_.resize(blocks() * variables_ * kLanes);
  }
  overflowDirty_ = true;
}

double WindowBlocks::bytesPerWindow() const {
  if (count_ == 0) return 0.0;
  double bytes = static_cast<double>(count_ * variables_ * (sizeof(uint64_t) + sizeof(uint8_t)));
  for (const auto& o : overflow_) bytes += static_cast<double>(sizeof(o) + o.size() * sizeof(uint32_t));
  return bytes / static_cast<double>(count_);
}

WindowBlocks::View WindowBlocks::view() const {
  if (overflowDirty_) {
    overflowStart_.assign(blocks() * kLanes, detail::kNoOverflow);
    overflowData_.clear();
    for (size_t i = 0; i < count_; ++i) {
      if (overflow_[i].empty()) continue;
      overflowStart_[i] = static_cast<uint32_t>(overflowData_.size());
      overflowData_.insert(overflowData_.end(), overflow_[i].begin(), overflow_[i].end());
    }
    overflowDirty_ = false;
  }
  View v;
  v.variables = static_cast<uint32_t>(variables_);
  v.horizon = static_cast<uint32_t>(horizon_);
  v.words = words_.data();
  v.quantised = quantised_.data();
  v.overflowStart = overflowStart_.data();
  v.overflowData = overflowData_.data();
  return v;
}

// ---- ExpandedQuery ----

ExpandedQuery::ExpandedQuery(const ExperienceWindow& window)
    : variables_(window.variables()), horizon_(window.horizon()) {
  checkPackable(window);
  const std::vector<double>& clogc = countLogTable(horizon_);
  delta_.assign(horizon_ + 1, 0.0);
  for (size_t c = 0; c < horizon_; ++c) delta_[c] = clogc[c + 1] - clogc[c];
  binCount_.resize(variables_);
  maskStart_.assign(variables_ + 1, 0);
  marginal_.resize(variables_);
  sampleBin_.assign(variables_ * kMaxPackedHorizon, 0);
  quantised_.resize(variables_);
  const double scale = quantisationScale(horizon_);
  bool wide = false;
  for (size_t k = 0; k < variables_; ++k) {
    const size_t nb = window.maskCount(k);
    binCount_[k] = static_cast<uint8_t>(nb);
    wide = wide || nb * kSlots > 2 * horizon_;
    maskStart_[k] = static_cast<uint32_t>(masks_.size());
    const uint64_t* m = window.masksBegin(k);
    for (size_t t = 0; t < nb; ++t) {
      masks_.push_back(m[t]);
      for (uint64_t bits = m[t]; bits; bits &= bits - 1)
        sampleBin_[k * kMaxPackedHorizon + static_cast<size_t>(__builtin_ctzll(bits))] = static_cast<uint8_t>(t);
    }
    marginal_[k] = window.marginalTerm(k);
    quantised_[k] = quantise(marginal_[k], scale);
  }
  maskStart_[variables_] = static_cast<uint32_t>(masks_.size());
  view_.variables = static_cast<uint32_t>(variables_);
  view_.horizon = static_cast<uint32_t>(horizon_);
  view_.fullMask = (uint64_t{1} << horizon_) - 1u;
  view_.wide = wide;
  view_.horizonAsDouble = static_cast<double>(horizon_);
  view_.variablesAsDouble = static_cast<double>(variables_);
  view_.logHorizon = std::log2(static_cast<double>(horizon_));
  view_.clogc = clogc.data();
  view_.delta = delta_.data();
  view_.binCount = binCount_.data();
  view_.maskStart = maskStart_.data();
  view_.masks = masks_.data();
  view_.marginal = marginal_.data();
  view_.sampleBin = sampleBin_.data();
  view_.quantised = quantised_.data();
}

// ---- kernels ----

void blockDistances(Path path, const ExpandedQuery& query, const WindowBlocks::View& stored, size_t block,
                    double distances[kLanes], double* scratch) {
  if (stored.variables != query.variables() || stored.horizon != query.horizon())
    throw std::invalid_argument("experience windows differ in shape");
  switch (path) {
    case Path::Avx512:
      detail::blockDistancesAvx512(query.view(), stored, block, distances, scratch);
      return;
    case Path::Avx2:
      detail::blockDistancesAvx2(query.view(), stored, block, distances, scratch);
      return;
    case Path::Portable:
      break;
  }
  detail::blockDistancesPortable(query.view(), stored, block, distances, scratch);
}

void blockMarginalGaps(const ExpandedQuery& query, const WindowBlocks::View& stored, size_t block,
                       uint32_t gaps[kLanes]) {
  const uint8_t* q = query.view().quantised;
  const uint8_t* s = stored.quantised + block * stored.variables * kLanes;
  uint32_t sums[kLanes] = {};
  for (uint32_t k = 0; k < stored.variables; ++k)
    for (size_t l = 0; l < kLanes; ++l) {
      const int d = static_cast<int>(q[k]) - static_cast<int>(s[k * kLanes + l]);
      sums[l] += static_cast<uint32_t>(d < 0 ? -d : d);
    }
  for (size_t l = 0; l < kLanes; ++l) gaps[l] = sums[l];
}

double distance(Path path, const ExperienceWindow& a, const ExperienceWindow& b) {
  if (a.variables() != b.variables() || a.horizon() != b.horizon())
    throw std::invalid_argument("experience windows differ in shape");
  const ExpandedQuery query(a);
  WindowBlocks stored(b.variables(), b.horizon());
  stored.append(b);
  std::vector<double> scratch(2 * kLanes * a.variables() + 1);
  double d[kLanes];
  blockDistances(path, query, stored.view(), 0, d, scratch.data());
  return d[0];
}

namespace detail {

namespace {
/// Bit-arithmetic popcount (no POPCNT instruction assumed on baseline x86-64).
struct PortablePopcount {
  unsigned operator()(uint64_t x) const {
    x = x - ((x >> 1) & 0x5555555555555555ull);
    x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
    x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0Full;
    return static_cast<unsigned>((x * 0x0101010101010101ull) >> 56);
  }
};
}  // namespace

void blockDistancesPortable(const QueryView& q, const StoreView& s, size_t block, double* out, double* scratch) {
  for (size_t l = 0; l < kLanes; ++l)
    out[l] = windowDistance(q, s, block, l, scratch, scratch + q.variables, PortablePopcount{});
}

}  // namespace detail
}  // namespace eiha::core::kernel
