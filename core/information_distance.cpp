#include "core/information_distance.h"

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace eiha::core {

namespace {

/// Per-thread tables for one horizon h: clogc[c] = c log2 c and
/// delta[c] = (c+1) log2(c+1) - c log2(c), the change of sum c log c when a count grows by one.
struct Tables {
  size_t horizon = 0;
  const double* clogc = nullptr;
  std::vector<double> delta;
};

const Tables& tablesFor(size_t horizon) {
  thread_local Tables t;
  if (t.horizon != horizon) {
    const std::vector<double>& clogc = countLogTable(horizon);
    t.clogc = clogc.data();
    t.delta.assign(horizon + 1, 0.0);
    for (size_t c = 0; c < horizon; ++c) t.delta[c] = clogc[c + 1] - clogc[c];
    t.horizon = horizon;
  }
  return t;
}

inline double jointTerm(const uint8_t* x, const uint8_t* y, size_t h, const double* delta, uint8_t* counts) {
  double s = 0.0;
  for (size_t j = 0; j < h; ++j) s += delta[counts[(x[j] << 4) | y[j]]++];
  for (size_t j = 0; j < h; ++j) counts[(x[j] << 4) | y[j]] = 0;
  return s;
}

/// Bit counts of 16-bit values (no POPCNT instruction is assumed on baseline x86-64).
struct PopcountTable {
  std::array<uint8_t, 65536> bits{};
  PopcountTable() {
    for (uint32_t v = 1; v < 65536; ++v) bits[v] = static_cast<uint8_t>(bits[v >> 1] + (v & 1u));
  }
};
const PopcountTable kPopcount;

inline unsigned popcount(uint64_t m) {
  return kPopcount.bits[m & 0xFFFFu] + kPopcount.bits[(m >> 16) & 0xFFFFu] + kPopcount.bits[(m >> 32) & 0xFFFFu] +
         kPopcount.bits[m >> 48];
}

/// S_XY from position masks: sum over present bin pairs of c log2 c, c = popcount(mask_a & mask_b).
inline double jointTermFromMasks(const ExperienceWindow& a, const ExperienceWindow& b, size_t k, const double* clogc) {
  const uint64_t* ma = a.masksBegin(k);
  const uint64_t* mb = b.masksBegin(k);
  const size_t na = a.maskCount(k), nb = b.maskCount(k);
  double s = 0.0;
  for (size_t i = 0; i < na; ++i)
    for (size_t j = 0; j < nb; ++j) s += clogc[popcount(ma[i] & mb[j])];
  return s;
}

inline double kernel(const ExperienceWindow& a, const ExperienceWindow& b, size_t k, double logH, const double* delta,
                     const double* clogc, uint8_t* counts) {
  const size_t h = a.horizon();
  const bool ca = a.isConstant(k);
  const bool cb = b.isConstant(k);
  if (ca && cb) return 0.0;
  // One side constant: H(X|Y) = 0 and H(Y|X) = H(Y).
  if (ca) return logH - b.marginalTerm(k) / static_cast<double>(h);
  if (cb) return logH - a.marginalTerm(k) / static_cast<double>(h);
  // Few values on both sides: popcounts over the present bin pairs; otherwise count pairs.
  const double sxy = (a.hasMasks() && b.hasMasks() && a.maskCount(k) * b.maskCount(k) <= 2 * h)
                         ? jointTermFromMasks(a, b, k, clogc)
                         : jointTerm(a.series(k), b.series(k), h, delta, counts);
  return (a.marginalTerm(k) + b.marginalTerm(k) - 2.0 * sxy) / static_cast<double>(h);
}

void checkShapes(const ExperienceWindow& a, const ExperienceWindow& b) {
  if (a.variables() != b.variables() || a.horizon() != b.horizon())
    throw std::invalid_argument("experience windows differ in shape");
  if (a.horizon() > 255) throw std::invalid_argument("horizon above 255 samples is not supported");
}

}  // namespace

double InformationDistance::distance(const ExperienceWindow& a, const ExperienceWindow& b) {
  checkShapes(a, b);
  const size_t n = a.variables();
  if (n == 0) return 0.0;
  const Tables& tables = tablesFor(a.horizon());
  const double* delta = tables.delta.data();
  const double* clogc = tables.clogc;
  const double logH = std::log2(static_cast<double>(a.horizon()));
  alignas(64) std::array<uint8_t, 256> counts{};
  double sum = 0.0;
  for (size_t k = 0; k < n; ++k) sum += kernel(a, b, k, logH, delta, clogc, counts.data());
  return sum / static_cast<double>(n);
}

double InformationDistance::variableDistance(const ExperienceWindow& a, const ExperienceWindow& b, size_t k) {
  checkShapes(a, b);
  const Tables& tables = tablesFor(a.horizon());
  std::array<uint8_t, 256> counts{};
  return kernel(a, b, k, std::log2(static_cast<double>(a.horizon())), tables.delta.data(), tables.clogc, counts.data());
}

}  // namespace eiha::core
