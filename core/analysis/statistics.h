#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace eiha::core {

/// p-values of Fisher's exact test on a 2x2 table
///
///            success  failure
///   group A     a        b
///   group B     c        d
///
/// conditioned on the margins (hypergeometric distribution of a).
struct FisherResult {
  double twoSided = 1.0;  ///< sum of P(table) over tables no more likely than the observed one
  double less = 1.0;      ///< one-sided, alternative: A succeeds less often than B (P(X <= a))
  double greater = 1.0;   ///< one-sided, alternative: A succeeds more often than B (P(X >= a))
  /// P(observed table) alone. NOT a p-value: it leaves out the more extreme
  /// tables (e.g. 4/5 against 3/5: 0.4167, while the one-sided p is 0.5).
  double observedTableProbability = 1.0;
};

/// Fisher's exact test. Counts must be >= 0 (std::invalid_argument otherwise).
/// Two-sided p follows R's fisher.test: tables with P <= P(observed) * (1 + 1e-7).
FisherResult fisherExact(int a, int b, int c, int d);

/// Result of a permutation test for a difference of means.
struct PermutationResult {
  double meanDifference = 0.0;  ///< mean(y) - mean(x)
  double pTwoSided = 1.0;       ///< (1 + #{|perm diff| >= |observed|}) / (1 + samples)
  int samples = 0;              ///< random relabellings drawn (0 for the exact test)
};

/// Randomised permutation test of mean(y) - mean(x): pools the values, draws
/// `samples` random relabellings (Fisher-Yates with core::Random seeded by
/// `seed`) and counts those whose |difference| is at least the observed one
/// (with a relative tolerance of 1e-9). p = (1 + count) / (1 + samples)
/// (Phipson & Smyth 2010). nullopt when a sample is empty. Deterministic from the seed.
std::optional<PermutationResult> permutationTest(const std::vector<double>& x, const std::vector<double>& y,
                                                 int samples = 1000, uint64_t seed = 1);

/// The exact permutation test over every relabelling (for small samples;
/// throws std::invalid_argument when there would be more than 10^7).
/// p = #{|diff| >= |observed|} / #relabellings. nullopt when a sample is empty.
std::optional<PermutationResult> exactPermutationTest(const std::vector<double>& x, const std::vector<double>& y);

/// Arithmetic mean; nullopt when empty.
std::optional<double> mean(const std::vector<double>& values);

/// Sample standard deviation (divisor n - 1); nullopt for fewer than two values.
std::optional<double> sampleStandardDeviation(const std::vector<double>& values);

}  // namespace eiha::core
