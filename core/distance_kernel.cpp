#include "core/distance_kernel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/distance_kernel_terms.h"

namespace eiha::core::kernel {

namespace {

bool cpuHas(Path path) {
  switch (path) {
    case Path::Portable:
      return true;
    case Path::Popcnt:
      return __builtin_cpu_supports("popcnt");
    case Path::Avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
    case Path::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vpopcntdq") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("popcnt");
  }
  return false;
}

Path chooseFastest() {
  if (cpuHas(Path::Avx512)) return Path::Avx512;
  if (cpuHas(Path::Avx2)) return Path::Avx2;
  if (cpuHas(Path::Popcnt)) return Path::Popcnt;
  return Path::Portable;
}

void checkPackable(const ExperienceWindow& window) {
  if (window.horizon() > kMaxPackedHorizon || !window.hasMasks())
    throw std::invalid_argument("windows above " + std::to_string(kMaxPackedHorizon) + " samples are not bit-sliced");
}

uint8_t quantise(double marginalTerm, double scale) { return static_cast<uint8_t>(std::lround(marginalTerm * scale)); }

}  // namespace

const char* pathName(Path path) {
  switch (path) {
    case Path::Portable:
      return "portable";
    case Path::Avx2:
      return "avx2";
    case Path::Avx512:
      return "avx512-vpopcntdq";
    case Path::Popcnt:
      return "popcnt";
  }
  return "?";
}

std::string unsupportedReason(Path path) {
  if (cpuHas(path)) return {};
  if (path == Path::Popcnt) return "CPU lacks popcnt";
  if (path == Path::Avx2) return "CPU lacks avx2 or popcnt";
  return "CPU lacks avx512f, avx512bw, avx512vl or avx512vpopcntdq";
}

std::vector<Path> availablePaths() {
  std::vector<Path> paths;
  for (Path p : {Path::Portable, Path::Popcnt, Path::Avx2, Path::Avx512})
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

void WindowBlocks::appendOverflow(const std::vector<uint32_t>& list) {
  const size_t slot = count_;
  if (list.empty()) {
    overflowStart_[slot] = detail::kNoOverflow;
    return;
  }
  if (overflowData_.size() + list.size() + 1 >= detail::kNoOverflow)
    throw std::length_error("packed overflow lists exceed 4 G entries");
  overflowData_.push_back(static_cast<uint32_t>(list.size()));
  overflowStart_[slot] = static_cast<uint32_t>(overflowData_.size());
  overflowData_.insert(overflowData_.end(), list.begin(), list.end());
  overflowLive_ += list.size() + 1;
}

void WindowBlocks::append(const ExperienceWindow& window) {
  checkPackable(window);
  if (window.variables() != variables_ || window.horizon() != horizon_)
    throw std::invalid_argument("experience windows differ in shape");
  if (count_ % kLanes == 0) {
    words_.resize(words_.size() + variables_ * kLanes, 0);
    quantised_.resize(quantised_.size() + variables_ * kLanes, 0);
    overflowStart_.resize(overflowStart_.size() + kLanes, detail::kNoOverflow);
  }
  const size_t block = count_ / kLanes, lane = count_ % kLanes;
  const double scale = quantisationScale(horizon_);
  std::vector<uint32_t> overflow;
  for (size_t k = 0; k < variables_; ++k) {
    const size_t nb = window.maskCount(k);
    const uint64_t* m = window.masksBegin(k);
    // Masks are in bin order, so the last one has the highest bin.
    const size_t topBin = window.at(k, static_cast<size_t>(__builtin_ctzll(m[nb - 1])));
    uint64_t word = 0;
    if (nb > kSlots || topBin >= kPresenceBins) {
      word = detail::kOverflowBit;
      overflow.push_back(static_cast<uint32_t>(nb));
      for (size_t t = 0; t < nb; ++t)
        overflow.push_back(static_cast<uint32_t>(m[t]) |
                           static_cast<uint32_t>(window.at(k, static_cast<size_t>(__builtin_ctzll(m[t])))) << 24);
    } else {
      for (size_t t = 0; t < nb; ++t) {
        if (t & 1u) word |= m[t];
        if (t & 2u) word |= m[t] << kHighPlaneShift;
        word |= uint64_t{1} << (kPresenceShift + window.at(k, static_cast<size_t>(__builtin_ctzll(m[t]))));
      }
    }
    const size_t at = (block * variables_ + k) * kLanes + lane;
    words_[at] = word;
    quantised_[at] = quantise(window.marginalTerm(k), scale);
  }
  appendOverflow(overflow);
  ++count_;
}

void WindowBlocks::appendFrom(const WindowBlocks& other, size_t index) {
  if (other.variables_ != variables_ || other.horizon_ != horizon_)
    throw std::invalid_argument("experience windows differ in shape");
  if (index >= other.count_) throw std::out_of_range("no stored window at that index");
  if (count_ % kLanes == 0) {
    words_.resize(words_.size() + variables_ * kLanes, 0);
    quantised_.resize(quantised_.size() + variables_ * kLanes, 0);
    overflowStart_.resize(overflowStart_.size() + kLanes, detail::kNoOverflow);
  }
  const size_t block = count_ / kLanes, lane = count_ % kLanes, ob = index / kLanes, ol = index % kLanes;
  for (size_t k = 0; k < variables_; ++k) {
    words_[(block * variables_ + k) * kLanes + lane] = other.words_[(ob * variables_ + k) * kLanes + ol];
    quantised_[(block * variables_ + k) * kLanes + lane] = other.quantised_[(ob * variables_ + k) * kLanes + ol];
  }
  std::vector<uint32_t> overflow;
  if (const uint32_t start = other.overflowStart_[index]; start != detail::kNoOverflow)
    overflow.assign(other.overflowData_.begin() + start,
                    other.overflowData_.begin() + start + other.overflowData_[start - 1]);
  appendOverflow(overflow);
  ++count_;
}

void WindowBlocks::compactOverflow() {
  std::vector<uint32_t> data;
  data.reserve(overflowLive_);
  for (size_t i = 0; i < count_; ++i) {
    const uint32_t start = overflowStart_[i];
    if (start == detail::kNoOverflow) continue;
    const uint32_t length = overflowData_[start - 1];
    data.push_back(length);
    overflowStart_[i] = static_cast<uint32_t>(data.size());
    data.insert(data.end(), overflowData_.begin() + start, overflowData_.begin() + start + length);
  }
  overflowData_ = std::move(data);
}

void WindowBlocks::moveLastTo(size_t index) {
  if (index >= count_) throw std::out_of_range("no stored window at that index");
  const size_t last = count_ - 1;
  if (const uint32_t start = overflowStart_[index]; start != detail::kNoOverflow)
    overflowLive_ -= overflowData_[start - 1] + 1u;
  if (index != last) {
    const size_t lb = last / kLanes, ll = last % kLanes, ib = index / kLanes, il = index % kLanes;
    for (size_t k = 0; k < variables_; ++k) {
      words_[(ib * variables_ + k) * kLanes + il] = words_[(lb * variables_ + k) * kLanes + ll];
      quantised_[(ib * variables_ + k) * kLanes + il] = quantised_[(lb * variables_ + k) * kLanes + ll];
    }
    overflowStart_[index] = overflowStart_[last];
  }
  // The vacated lane reads as constant variables without overflow (lanes past size() are computed too).
  const size_t lb = last / kLanes, ll = last % kLanes;
  for (size_t k = 0; k < variables_; ++k) words_[(lb * variables_ + k) * kLanes + ll] = 0;
  overflowStart_[last] = detail::kNoOverflow;
  --count_;
  if (count_ % kLanes == 0) {
    words_.resize(blocks() * variables_ * kLanes);
    quantised_.resize(blocks() * variables_ * kLanes);
    overflowStart_.resize(blocks() * kLanes);
  }
  if (overflowData_.size() > 2 * overflowLive_ + 4096) compactOverflow();
}

double WindowBlocks::bytesPerWindow() const {
  if (count_ == 0) return 0.0;
  const double bytes =
      static_cast<double>(count_ * (variables_ * (sizeof(uint64_t) + sizeof(uint8_t)) + sizeof(uint32_t)) +
                          overflowLive_ * sizeof(uint32_t));
  return bytes / static_cast<double>(count_);
}

WindowBlocks::View WindowBlocks::view() const {
  View v;
  v.variables = static_cast<uint32_t>(variables_);
  v.horizon = static_cast<uint32_t>(horizon_);
  v.words = words_.data();
  v.quantised = quantised_.data();
  v.overflowStart = overflowStart_.data();
  v.overflowData = overflowData_.data();
  return v;
}

size_t WindowBlocks::masksOf(size_t index, size_t k, uint64_t* masks, uint8_t* bins) const {
  if (index >= count_ || k >= variables_) throw std::out_of_range("no stored window or variable at that index");
  const uint64_t full = (uint64_t{1} << horizon_) - 1u;
  const uint64_t word = words_[((index / kLanes) * variables_ + k) * kLanes + index % kLanes];
  if (word & detail::kOverflowBit) {
    // The overflowing variables before k come first in the window's list.
    const uint32_t* list = overflowData_.data() + overflowStart_[index];
    for (size_t v = 0; v < k; ++v)
      if (words_[((index / kLanes) * variables_ + v) * kLanes + index % kLanes] & detail::kOverflowBit)
        list += 1 + list[0];
    const size_t count = list[0];
    for (size_t t = 0; t < count; ++t) {
      masks[t] = list[1 + t] & full;
      bins[t] = static_cast<uint8_t>(list[1 + t] >> 24);
    }
    return count;
  }
  const uint64_t low = word & full, high = (word >> kHighPlaneShift) & full;
  const uint64_t slots[kSlots] = {full & ~(low | high), low & ~high, high & ~low, low & high};
  uint32_t presence = static_cast<uint32_t>(word >> kPresenceShift) & ((1u << kPresenceBins) - 1u);
  size_t count = 0;
  for (size_t t = 0; t < kSlots && presence; ++t, presence &= presence - 1) {
    masks[count] = slots[t];
    bins[count++] = static_cast<uint8_t>(__builtin_ctz(presence));
  }
  return count;
}

uint8_t WindowBlocks::bin(size_t index, size_t k, size_t j) const {
  if (j >= horizon_) throw std::out_of_range("no sample at that index");
  uint64_t masks[kMaxPackedHorizon];
  uint8_t bins[kMaxPackedHorizon];
  const size_t count = masksOf(index, k, masks, bins);
  for (size_t t = 0; t < count; ++t)
    if (masks[t] >> j & 1u) return bins[t];
  return 0;
}

ExperienceWindow WindowBlocks::window(size_t index) const {
  std::vector<uint8_t> series(variables_ * horizon_);
  uint64_t masks[kMaxPackedHorizon];
  uint8_t bins[kMaxPackedHorizon];
  for (size_t k = 0; k < variables_; ++k) {
    const size_t count = masksOf(index, k, masks, bins);
    for (size_t t = 0; t < count; ++t)
      for (uint64_t m = masks[t]; m; m &= m - 1)
        series[k * horizon_ + static_cast<size_t>(__builtin_ctzll(m))] = bins[t];
  }
  return ExperienceWindow(variables_, horizon_, std::move(series));
}

// ---- ExpandedQuery ----

ExpandedQuery::ExpandedQuery(const ExperienceWindow& window)
    : variables_(window.variables()), horizon_(window.horizon()) {
  checkPackable(window);
  expand([&](size_t k, uint64_t* masks) {
    const size_t nb = window.maskCount(k);
    std::copy(window.masksBegin(k), window.masksBegin(k) + nb, masks);
    return nb;
  });
}

ExpandedQuery::ExpandedQuery(const WindowBlocks& stored, size_t index)
    : variables_(stored.variables()), horizon_(stored.horizon()) {
  uint8_t bins[kMaxPackedHorizon];
  expand([&](size_t k, uint64_t* masks) { return stored.masksOf(index, k, masks, bins); });
}

template <class MasksOf>
void ExpandedQuery::expand(MasksOf masksOf) {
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
  uint64_t m[kMaxPackedHorizon];
  for (size_t k = 0; k < variables_; ++k) {
    const size_t nb = masksOf(k, m);
    binCount_[k] = static_cast<uint8_t>(nb);
    wide = wide || nb * kSlots > 2 * horizon_;
    maskStart_[k] = static_cast<uint32_t>(masks_.size());
    // S_X in bin order, as ExperienceWindow computes it (absent bins add nothing).
    double s = 0.0;
    for (size_t t = 0; t < nb; ++t) {
      const unsigned count = static_cast<unsigned>(__builtin_popcountll(m[t]));
      masks_.push_back(m[t]);
      maskCount_.push_back(static_cast<uint8_t>(count));
      s += clogc[count];
      for (uint64_t bits = m[t]; bits; bits &= bits - 1)
        sampleBin_[k * kMaxPackedHorizon + static_cast<size_t>(__builtin_ctzll(bits))] = static_cast<uint8_t>(t);
    }
    marginal_[k] = s;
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
  view_.maskCount = maskCount_.data();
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
    case Path::Popcnt:
      detail::blockDistancesPopcnt(query.view(), stored, block, distances, scratch);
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
/// Bit counts of 11-bit values, for popcounts of masks below 2^22 (h <= 21) in two lookups:
/// baseline x86-64 has no POPCNT instruction, and GCC's generic __builtin_popcountll is a
/// library call.
struct ElevenBitCounts {
  uint8_t bits[2048] = {};
  constexpr ElevenBitCounts() {
    for (unsigned v = 1; v < 2048; ++v) bits[v] = static_cast<uint8_t>(bits[v >> 1] + (v & 1u));
  }
};
constexpr ElevenBitCounts kElevenBitCounts;

struct TablePopcount {
  unsigned operator()(uint64_t x) const {
    return kElevenBitCounts.bits[x & 2047u] + kElevenBitCounts.bits[(x >> 11) & 2047u];
  }
};
}  // namespace

void blockDistancesPortable(const QueryView& q, const StoreView& s, size_t block, double* out, double* scratch) {
  blockDistancesInterleaved(q, s, block, out, scratch, TablePopcount{});
}

}  // namespace detail
}  // namespace eiha::core::kernel
