#include "core/analysis/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/random.h"

namespace eiha::core {

namespace {

double logChoose(int n, int k) { return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0); }

bool atLeastAsExtreme(double diff, double observed) {
  return std::fabs(diff) >= std::fabs(observed) * (1.0 - 1e-9) - 1e-12;
}

}  // namespace

FisherResult fisherExact(int a, int b, int c, int d) {
  if (a < 0 || b < 0 || c < 0 || d < 0) throw std::invalid_argument("Fisher's exact test: counts must be >= 0");
  const int rowA = a + b, rowB = c + d, colSuccess = a + c, n = rowA + rowB;
  const int lo = std::max(0, colSuccess - rowB), hi = std::min(rowA, colSuccess);
  const double logTotal = logChoose(n, colSuccess);
  auto p = [&](int x) { return std::exp(logChoose(rowA, x) + logChoose(rowB, colSuccess - x) - logTotal); };
  const double observed = p(a);
  FisherResult r{0.0, 0.0, 0.0, std::min(1.0, observed)};
  for (int x = lo; x <= hi; ++x) {
    const double px = p(x);
    if (x <= a) r.less += px;
    if (x >= a) r.greater += px;
    if (px <= observed * (1.0 + 1e-7)) r.twoSided += px;
  }
  r.less = std::min(1.0, r.less);
  r.greater = std::min(1.0, r.greater);
  r.twoSided = std::min(1.0, r.twoSided);
  return r;
}

std::optional<double> mean(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

std::optional<double> sampleStandardDeviation(const std::vector<double>& values) {
  if (values.size() < 2) return std::nullopt;
  const double m = *mean(values);
  double squares = 0.0;
  for (double v : values) squares += (v - m) * (v - m);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

std::optional<PermutationResult> permutationTest(const std::vector<double>& x, const std::vector<double>& y,
                                                 int samples, uint64_t seed) {
  if (x.empty() || y.empty()) return std::nullopt;
  if (samples < 1) throw std::invalid_argument("permutation test: samples must be >= 1");
  PermutationResult result;
  result.samples = samples;
  result.meanDifference = *mean(y) - *mean(x);
  std::vector<double> pooled(x);
  pooled.insert(pooled.end(), y.begin(), y.end());
  const double total = std::accumulate(pooled.begin(), pooled.end(), 0.0);
  const size_t nx = x.size(), ny = y.size();
  Random random(seed);
  int count = 0;
  for (int s = 0; s < samples; ++s) {
    // Fisher-Yates: only the first nx positions are needed for the x group.
    for (size_t i = 0; i < nx; ++i) {
      const size_t j = i + static_cast<size_t>(random.below(pooled.size() - i));
      std::swap(pooled[i], pooled[j]);
    }
    double sumX = 0.0;
    for (size_t i = 0; i < nx; ++i) sumX += pooled[i];
    const double diff = (total - sumX) / static_cast<double>(ny) - sumX / static_cast<double>(nx);
    if (atLeastAsExtreme(diff, result.meanDifference)) ++count;
  }
  result.pTwoSided = (1.0 + count) / (1.0 + samples);
  return result;
}

std::optional<PermutationResult> exactPermutationTest(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || y.empty()) return std::nullopt;
  const int n = static_cast<int>(x.size() + y.size()), k = static_cast<int>(x.size());
  if (logChoose(n, k) > std::log(1e7)) throw std::invalid_argument("exact permutation test: too many relabellings");
  PermutationResult result;
  result.meanDifference = *mean(y) - *mean(x);
  std::vector<double> pooled(x);
  pooled.insert(pooled.end(), y.begin(), y.end());
  const double total = std::accumulate(pooled.begin(), pooled.end(), 0.0);
  std::vector<bool> inX(static_cast<size_t>(n), false);
  std::fill(inX.begin(), inX.begin() + k, true);
  long count = 0, all = 0;
  do {  // prev_permutation over a sorted-descending mask visits every k-subset once
    double sumX = 0.0;
    for (int i = 0; i < n; ++i)
      if (inX[static_cast<size_t>(i)]) sumX += pooled[static_cast<size_t>(i)];
    const double diff = (total - sumX) / static_cast<double>(n - k) - sumX / static_cast<double>(k);
    if (atLeastAsExtreme(diff, result.meanDifference)) ++count;
    ++all;
  } while (std::prev_permutation(inX.begin(), inX.end()));
  result.pTwoSided = static_cast<double>(count) / static_cast<double>(all);
  return result;
}

}  // namespace eiha::core
