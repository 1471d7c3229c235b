#pragma once

#include <vector>

/// Scoring of detected drum onsets against known hit times, for the onset
/// detector's tests and benchmarks. Test support only.
namespace eiha::devices {

/// F-measure of `detected` against `reference` onset times (s) with a +-tolerance
/// window, each reference matched at most once (greedy in time order).
struct OnsetScore {
  int truePositives = 0;
  int falsePositives = 0;
  int falseNegatives = 0;
  double precision() const;
  double recall() const;
  double fMeasure() const;
  double meanAbsError_ms = 0.0;  ///< mean |detected - reference| over the matches
  double meanError_ms = 0.0;     ///< mean detected - reference (positive = late)
};
OnsetScore scoreOnsets(const std::vector<double>& reference_s, const std::vector<double>& detected_s,
                       double tolerance_s = 0.030);

}  // namespace eiha::devices
