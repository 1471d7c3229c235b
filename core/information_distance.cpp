#include "core/information_distance.h"

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace eiha::core {

namespace {

/// delta[c] = (c+1) log2(c+1) - c log2(c): the change of sum c log c when a count grows by one.
const std::vector<double>& incrementTable(size_t horizon) {
  thread_local size_t cachedHorizon = 0;
  thread_local std::vector<double> delta;
  if (cachedHorizon != horizon) {
    const std::vector<double>& clogc = countLogTable(horizon);
    delta.assign(horizon + 1, 0.0);
    for (size_t c = 0; c < horizon; ++c) delta[c] = clogc[c + 1] - clogc[c];
    cachedHorizon = horizon;
  }
  return delta;
}

inline double jointTerm(const uint8_t* x, const uint8_t* y, size_t h, const double* delta, uint8_t* counts) {
  double s = 0.0;
  for (size_t j = 0; j < h; ++j) s += delta[counts[(x[j] << 4) | y[j]]++];
  for (size_t j = 0; j < h; ++j) counts[(x[j] << 4) | y[j]] = 0;
  return s;
}

inline double kernel(const ExperienceWindow& a, const ExperienceWindow& b, size_t k, double logH, const double* delta,
                     uint8_t* counts) {
  const size_t h = a.horizon();
  const bool ca = a.isConstant(k);
  const bool cb = b.isConstant(k);
  if (ca && cb) return 0.0;
  // One side constant: H(X|Y) = 0 and H(Y|X) = H(Y).
  if (ca) return logH - b.marginalTerm(k) / static_cast<double>(h);
  if (cb) return logH - a.marginalTerm(k) / static_cast<double>(h);
  const double sxy = jointTerm(a.series(k), b.series(k), h, delta, counts);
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
  const double* delta = incrementTable(a.horizon()).data();
  const double logH = std::log2(static_cast<double>(a.horizon()));
  alignas(64) std::array<uint8_t, 256> counts{};
  double sum = 0.0;
  for (size_t k = 0; k < n; ++k) sum += kernel(a, b, k, logH, delta, counts.data());
  return sum / static_cast<double>(n);
}

double InformationDistance::variableDistance(const ExperienceWindow& a, const ExperienceWindow& b, size_t k) {
  checkShapes(a, b);
  const double* delta = incrementTable(a.horizon()).data();
  std::array<uint8_t, 256> counts{};
  return kernel(a, b, k, std::log2(static_cast<double>(a.horizon())), delta, counts.data());
}

namespace reference {

double variableDistance(const std::vector<uint8_t>& x, const std::vector<uint8_t>& y) {
  if (x.size() != y.size() || x.empty()) throw std::invalid_argument("sequences must be equally long and non-empty");
  const double h = static_cast<double>(x.size());
  std::map<std::pair<int, int>, double> pxy;
  std::map<int, double> px, py;
  for (size_t j = 0; j < x.size(); ++j) {
    pxy[{x[j], y[j]}] += 1.0 / h;
    px[x[j]] += 1.0 / h;
    py[y[j]] += 1.0 / h;
  }
  // H(X|Y) = -sum p(x,y) log2 p(x|y);  H(Y|X) = -sum p(x,y) log2 p(y|x).
  double hxGivenY = 0.0, hyGivenX = 0.0;
  for (const auto& [xy, p] : pxy) {
    hxGivenY -= p * std::log2(p / py[xy.second]);
    hyGivenX -= p * std::log2(p / px[xy.first]);
  }
  return hxGivenY + hyGivenX;
}

double distance(const std::vector<std::vector<uint8_t>>& a, const std::vector<std::vector<uint8_t>>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("windows differ in variable count");
  if (a.empty()) return 0.0;
  double sum = 0.0;
  for (size_t k = 0; k < a.size(); ++k) sum += variableDistance(a[k], b[k]);
  return sum / static_cast<double>(a.size());
}

}  // namespace reference
}  // namespace eiha::core
