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

WindowBlocks::WindowBlocks(size_t variables, size_t horizon, size_t chunkBlocks)
    : variables_(variables), horizon_(horizon), chunkBlocks_(chunkBlocks) {
  if (horizon_ == 0 || horizon_ > kMaxPackedHorizon)
    throw std::invalid_argument("windows of " + std::to_string(horizon_) + " samples are not bit-sliced");
  if (chunkBlocks_ == 0) throw std::invalid_argument("a chunk of packed windows needs at least one block");
}

WindowBlocks::Place WindowBlocks::placeOf(size_t index) const {
  const size_t window = index % chunkWindows();
  return {index / chunkWindows(), (window / kLanes) * variables_ * kLanes + window % kLanes, window};
}

WindowBlocks::Place WindowBlocks::appendPlace() {
  const Place at = placeOf(count_);
  if (at.chunk == chunks_.size()) {
    // Allocated once, uninitialised: each block is zeroed when it is first used, so the
    // pages are touched a block at a time, not all at once.
    Chunk chunk;
    chunk.words.reset(new uint64_t[chunkBlocks_ * variables_ * kLanes]);
    chunk.quantised.reset(new uint8_t[chunkBlocks_ * variables_ * kLanes]);
    chunk.overflowStart.reset(new uint32_t[chunkBlocks_ * kLanes]);
    chunks_.push_back(std::move(chunk));
  }
  if (count_ % kLanes == 0) {
    // A new block: lanes past size() read as constant variables without overflow.
    Chunk& chunk = chunks_[at.chunk];
    std::fill_n(chunk.words.get() + at.word, variables_ * kLanes, uint64_t{0});
    std::fill_n(chunk.quantised.get() + at.word, variables_ * kLanes, uint8_t{0});
    std::fill_n(chunk.overflowStart.get() + at.window, kLanes, detail::kNoOverflow);
  }
  return at;
}

void WindowBlocks::appendOverflow(Chunk& chunk, size_t window, const uint32_t* list, size_t length) {
  if (length == 0) {
    chunk.overflowStart[window] = detail::kNoOverflow;
    return;
  }
  if (chunk.overflowData.size() + length + 1 >= detail::kNoOverflow)
    throw std::length_error("packed overflow lists of a chunk exceed 4 G entries");
  chunk.overflowData.push_back(static_cast<uint32_t>(length));
  chunk.overflowStart[window] = static_cast<uint32_t>(chunk.overflowData.size());
  chunk.overflowData.insert(chunk.overflowData.end(), list, list + length);
  chunk.overflowLive += length + 1;
  overflowLive_ += length + 1;
}

void WindowBlocks::dropOverflow(Chunk& chunk, size_t window) {
  const uint32_t start = chunk.overflowStart[window];
  if (start == detail::kNoOverflow) return;
  const size_t words = chunk.overflowData[start - 1] + size_t{1};
  chunk.overflowLive -= words;
  overflowLive_ -= words;
  chunk.overflowStart[window] = detail::kNoOverflow;
}

void WindowBlocks::append(const ExperienceWindow& window) {
  checkPackable(window);
  if (window.variables() != variables_ || window.horizon() != horizon_)
    throw std::invalid_argument("experience windows differ in shape");
  const Place at = appendPlace();
  Chunk& chunk = chunks_[at.chunk];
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
    chunk.words[at.word + k * kLanes] = word;
    chunk.quantised[at.word + k * kLanes] = quantise(window.marginalTerm(k), scale);
  }
  appendOverflow(chunk, at.window, overflow.data(), overflow.size());
  ++count_;
}

void WindowBlocks::appendFrom(const WindowBlocks& other, size_t index) {
  if (other.variables_ != variables_ || other.horizon_ != horizon_)
    throw std::invalid_argument("experience windows differ in shape");
  if (index >= other.count_) throw std::out_of_range("no stored window at that index");
  const Place at = appendPlace();  // first: `other` may be this storage
  const Place from = other.placeOf(index);
  const Chunk& source = other.chunks_[from.chunk];
  Chunk& chunk = chunks_[at.chunk];
  for (size_t k = 0; k < variables_; ++k) {
    chunk.words[at.word + k * kLanes] = source.words[from.word + k * kLanes];
    chunk.quantised[at.word + k * kLanes] = source.quantised[from.word + k * kLanes];
  }
  std::vector<uint32_t> overflow;  // a copy: the source list may be in the chunk appended to
  if (const uint32_t start = source.overflowStart[from.window]; start != detail::kNoOverflow)
    overflow.assign(source.overflowData.begin() + start, source.overflowData.begin() + start + source.overflowData[start - 1]);
  appendOverflow(chunk, at.window, overflow.data(), overflow.size());
  ++count_;
}

void WindowBlocks::compactOverflow(Chunk& chunk, size_t windows) {
  std::vector<uint32_t> data;
  data.reserve(chunk.overflowLive);
  for (size_t i = 0; i < windows; ++i) {
    const uint32_t start = chunk.overflowStart[i];
    if (start == detail::kNoOverflow) continue;
    const uint32_t length = chunk.overflowData[start - 1];
    data.push_back(length);
    chunk.overflowStart[i] = static_cast<uint32_t>(data.size());
    data.insert(data.end(), chunk.overflowData.begin() + start, chunk.overflowData.begin() + start + length);
  }
  chunk.overflowData = std::move(data);
}

void WindowBlocks::moveLastTo(size_t index) {
  if (index >= count_) throw std::out_of_range("no stored window at that index");
  const Place last = placeOf(count_ - 1), to = placeOf(index);
  Chunk& lastChunk = chunks_[last.chunk];
  Chunk& toChunk = chunks_[to.chunk];
  dropOverflow(toChunk, to.window);
  if (index != count_ - 1) {
    for (size_t k = 0; k < variables_; ++k) {
      toChunk.words[to.word + k * kLanes] = lastChunk.words[last.word + k * kLanes];
      toChunk.quantised[to.word + k * kLanes] = lastChunk.quantised[last.word + k * kLanes];
    }
    const uint32_t start = lastChunk.overflowStart[last.window];
    if (to.chunk == last.chunk) {
      toChunk.overflowStart[to.window] = start;
    } else if (start != detail::kNoOverflow) {
      // The list moves to the chunk of its new place.
      appendOverflow(toChunk, to.window, lastChunk.overflowData.data() + start, lastChunk.overflowData[start - 1]);
      dropOverflow(lastChunk, last.window);
    }
  } else {
    dropOverflow(lastChunk, last.window);
  }
  // The vacated lane reads as constant variables without overflow (lanes past size() are computed too).
  for (size_t k = 0; k < variables_; ++k) lastChunk.words[last.word + k * kLanes] = 0;
  lastChunk.overflowStart[last.window] = detail::kNoOverflow;
  --count_;
  if (last.window == 0) {
    // The last chunk is empty now: its lists are gone; keep it as the one spare.
    std::vector<uint32_t>().swap(lastChunk.overflowData);
    lastChunk.overflowLive = 0;
  }
  while (chunks_.size() > chunks() + 1) chunks_.pop_back();
  auto compactIfSparse = [&](size_t chunkIndex) {
    if (chunkIndex >= chunks_.size()) return;
    Chunk& chunk = chunks_[chunkIndex];
    if (chunk.overflowData.size() > 2 * chunk.overflowLive + 1024)
      compactOverflow(chunk, std::min(chunkWindows(), count_ - std::min(count_, chunkIndex * chunkWindows())));
  };
  compactIfSparse(to.chunk);
  if (last.chunk != to.chunk) compactIfSparse(last.chunk);
}

double WindowBlocks::bytesPerWindow() const {
  if (count_ == 0) return 0.0;
  const double bytes =
      static_cast<double>(count_ * (variables_ * (sizeof(uint64_t) + sizeof(uint8_t)) + sizeof(uint32_t)) +
                          overflowLive_ * sizeof(uint32_t));
  return bytes / static_cast<double>(count_);
}

WindowBlocks::View WindowBlocks::view(size_t chunk) const {
  View v;
  v.variables = static_cast<uint32_t>(variables_);
  v.horizon = static_cast<uint32_t>(horizon_);
  if (chunk >= chunks() && chunk != 0) throw std::out_of_range("no chunk of packed windows at that index");
  if (chunk >= chunks_.size()) return v;  // empty, nothing allocated yet
  const Chunk& c = chunks_[chunk];
  v.words = c.words.get();
  v.quantised = c.quantised.get();
  v.overflowStart = c.overflowStart.get();
  v.overflowData = c.overflowData.data();
  return v;
}

size_t WindowBlocks::masksOf(size_t index, size_t k, uint64_t* masks, uint8_t* bins) const {
  if (index >= count_ || k >= variables_) throw std::out_of_range("no stored window or variable at that index");
  const uint64_t full = (uint64_t{1} << horizon_) - 1u;
  const Place at = placeOf(index);
  const Chunk& chunk = chunks_[at.chunk];
  const uint64_t word = chunk.words[at.word + k * kLanes];
  if (word & detail::kOverflowBit) {
    // The overflowing variables before k come first in the window's list.
    const uint32_t* list = chunk.overflowData.data() + chunk.overflowStart[at.window];
    for (size_t v = 0; v < k; ++v)
      if (chunk.words[at.word + v * kLanes] & detail::kOverflowBit) list += 1 + list[0];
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
  WindowBlocks stored(b.variables(), b.horizon(), 1);  // one block: no chunk to allocate beyond it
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
