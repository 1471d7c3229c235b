#include "tests/support/onset_scoring.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace eiha::devices {

double OnsetScore::precision() const {
  const int detected = truePositives + falsePositives;
  return detected ? double(truePositives) / detected : 1.0;
}
double OnsetScore::recall() const {
  const int reference = truePositives + falseNegatives;
  return reference ? double(truePositives) / reference : 1.0;
}
double OnsetScore::fMeasure() const {
  const double p = precision(), r = recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}

OnsetScore scoreOnsets(const std::vector<double>& reference_s, const std::vector<double>& detected_s,
                       double tolerance_s) {
  std::vector<double> reference = reference_s, detected = detected_s;
  std::sort(reference.begin(), reference.end());
  std::sort(detected.begin(), detected.end());
  std::vector<bool> used(reference.size(), false);
  OnsetScore score;
  double absSum = 0.0, sum = 0.0;
  size_t first = 0;
  for (double onset : detected) {
    while (first < reference.size() && reference[first] < onset - tolerance_s) ++first;
    bool matched = false;
    for (size_t i = first; i < reference.size() && reference[i] <= onset + tolerance_s; ++i) {
      if (!used[i]) {
        used[i] = true;
        matched = true;
        absSum += std::abs(onset - reference[i]);
        sum += onset - reference[i];
        break;
      }
    }
    matched ? ++score.truePositives : ++score.falsePositives;
  }
  score.falseNegatives = static_cast<int>(reference.size()) - score.truePositives;
  if (score.truePositives) {
    score.meanAbsError_ms = 1000.0 * absSum / score.truePositives;
    score.meanError_ms = 1000.0 * sum / score.truePositives;
  }
  return score;
}

}  // namespace eiha::devices
