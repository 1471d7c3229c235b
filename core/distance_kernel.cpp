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
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("popcnt");
  }
  return false;
}

Path chooseFastest() {
  if (cpuHas(Path::Avx512)) return Path::Avx512;
  if (cpuHas(Path::Avx2)) return Path::Avx2;
  return Path::Portable;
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
  return "CPU lacks avx512f, avx512bw or avx512vpopcntdq";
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
  double scale = 32768.0;
  while (scale > 1.0 && largest * scale >= 65535.0) scale /= 2.0;
  return scale;
}

namespace record {

size_t countWords(size_t variables) { return (variables + 3) / 4; }
size_t quantisedWordsOffset(size_t variables) { return countWords(variables); }
size_t maskWordsOffset(size_t variables) { return countWords(variables) + (variables + 1) / 2; }

size_t words(const ExperienceWindow& window) {
  size_t masks = 0;
  for (size_t k = 0; k < window.variables(); ++k) masks += window.maskCount(k) - 1;
  return maskWordsOffset(window.variables()) + masks;
}

void append(const ExperienceWindow& window, std::vector<uint32_t>& out) {
  if (window.horizon() > kMaxPackedHorizon || !window.hasMasks())
    throw std::invalid_argument("windows above 32 samples are not bit-sliced");
  const size_t n = window.variables();
  const size_t start = out.size();
  out.resize(start + words(window), 0u);
  uint8_t* counts = reinterpret_cast<uint8_t*>(out.data() + start);
  uint16_t* quantised = reinterpret_cast<uint16_t*>(out.data() + start + quantisedWordsOffset(n));
  uint32_t* masks = out.data() + start + maskWordsOffset(n);
  const double scale = quantisationScale(window.horizon());
  for (size_t k = 0; k < n; ++k) {
    const size_t nb = window.maskCount(k);
    counts[k] = static_cast<uint8_t>(nb);
    quantised[k] = static_cast<uint16_t>(std::lround(window.marginalTerm(k) * scale));
    const uint64_t* m = window.masksBegin(k);
    for (size_t t = 0; t + 1 < nb; ++t) *masks++ = static_cast<uint32_t>(m[t]);
  }
}

}  // namespace record

ExpandedQuery::ExpandedQuery(const ExperienceWindow& window)
    : variables_(window.variables()), horizon_(window.horizon()) {
  if (horizon_ > kMaxPackedHorizon || !window.hasMasks())
    throw std::invalid_argument("windows above 32 samples are not bit-sliced");
  const std::vector<double>& clogc = countLogTable(horizon_);
  delta_.assign(horizon_ + 1, 0.0);
  for (size_t c = 0; c < horizon_; ++c) delta_[c] = clogc[c + 1] - clogc[c];
  binCount_.resize(variables_);
  maskStart_.assign(variables_ + 1, 0);
  marginal_.resize(variables_);
  sampleBin_.assign(variables_ * kMaxPackedHorizon, 0);
  quantised_.resize(variables_);
  const double scale = quantisationScale(horizon_);
  for (size_t k = 0; k < variables_; ++k) {
    const size_t nb = window.maskCount(k);
    binCount_[k] = static_cast<uint8_t>(nb);
    maskStart_[k] = static_cast<uint32_t>(masks_.size());
    const uint64_t* m = window.masksBegin(k);
    for (size_t t = 0; t < nb; ++t) {
      masks_.push_back(static_cast<uint32_t>(m[t]));
      for (uint64_t bits = m[t]; bits; bits &= bits - 1)
        sampleBin_[k * kMaxPackedHorizon + static_cast<size_t>(__builtin_ctzll(bits))] = static_cast<uint8_t>(t);
    }
    marginal_[k] = window.marginalTerm(k);
    quantised_[k] = static_cast<uint16_t>(std::lround(marginal_[k] * scale));
  }
  maskStart_[variables_] = static_cast<uint32_t>(masks_.size());
  view_.variables = static_cast<uint32_t>(variables_);
  view_.horizon = static_cast<uint32_t>(horizon_);
  view_.fullMask = horizon_ == 32 ? 0xFFFFFFFFu : ((uint32_t{1} << horizon_) - 1u);
  view_.maskWordsOffset = static_cast<uint32_t>(record::maskWordsOffset(variables_));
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
}

void distances(Path path, const ExpandedQuery& query, const uint32_t* const* records, size_t count, double* out,
               double* scratch) {
  switch (path) {
    case Path::Avx512:
      detail::distancesAvx512(query.view(), records, count, out, scratch);
      return;
    case Path::Avx2:
      detail::distancesAvx2(query.view(), records, count, out, scratch);
      return;
    case Path::Portable:
      break;
  }
  detail::distancesPortable(query.view(), records, count, out, scratch);
}

uint32_t quantisedMarginalGap(Path path, const ExpandedQuery& query, const uint32_t* rec) {
  const uint16_t* stored = record::quantised(rec, query.variables());
  switch (path) {
    case Path::Avx512:
      return detail::gapAvx512(query.quantisedMarginals(), stored, query.variables());
    case Path::Avx2:
      return detail::gapAvx2(query.quantisedMarginals(), stored, query.variables());
    case Path::Portable:
      break;
  }
  return detail::gapPortable(query.quantisedMarginals(), stored, query.variables());
}

double distance(Path path, const ExperienceWindow& a, const ExperienceWindow& b) {
  if (a.variables() != b.variables() || a.horizon() != b.horizon())
    throw std::invalid_argument("experience windows differ in shape");
  const ExpandedQuery query(a);
  std::vector<uint32_t> packed;
  record::append(b, packed);
  std::vector<double> scratch(16 * a.variables() + 16);
  const uint32_t* rec = packed.data();
  double d = 0.0;
  distances(path, query, &rec, 1, &d, scratch.data());
  return d;
}

namespace detail {

namespace {
/// Bit-arithmetic popcount (no POPCNT instruction assumed on baseline x86-64).
struct PortablePopcount {
  unsigned operator()(uint32_t x) const {
    x = x - ((x >> 1) & 0x55555555u);
    x = (x & 0x33333333u) + ((x >> 2) & 0x33333333u);
    x = (x + (x >> 4)) & 0x0F0F0F0Fu;
    return (x * 0x01010101u) >> 24;
  }
};

/// One candidate at a time, in plain doubles.
struct ScalarLane {
  static constexpr size_t kCount = 1;
  static double set1(double x) { return x; }
  static double zero() { return 0.0; }
  static double load(const double* p) { return *p; }
  static double add(double a, double b) { return a + b; }
  static double sub(double a, double b) { return a - b; }
  static double div(double a, double b) { return a / b; }
  static void store(double* p, double a) { *p = a; }
};
}  // namespace

void distancesPortable(const ExpandedQuery::View& q, const uint32_t* const* records, size_t count, double* out,
                       double* scratch) {
  batchedDistances<ScalarLane>(q, records, count, out, scratch, PortablePopcount{});
}

uint32_t gapPortable(const uint16_t* a, const uint16_t* b, size_t n) { return absoluteGap(a, b, n); }

}  // namespace detail
}  // namespace eiha::core::kernel
