#include "tests/support/reference_distance.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace eiha::core {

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
