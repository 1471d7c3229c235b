// Fisher's exact test and the permutation test against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/statistics.h"

using namespace eiha::core;

// Fisher's tea-tasting table [[3,1],[1,3]]: N = 8, row A = 4, successes = 4,
// P(x) = C(4,x) C(4,4-x) / C(8,4) = {1, 16, 36, 16, 1} / 70 for x = 0..4.
// Observed x = 3: greater = (16+1)/70, less = 69/70, two-sided = (1+16+16+1)/70.
TEST(FisherExact, TeaTastingTable) {
  const FisherResult r = fisherExact(3, 1, 1, 3);
  EXPECT_NEAR(r.greater, 17.0 / 70.0, 1e-12);
  EXPECT_NEAR(r.less, 69.0 / 70.0, 1e-12);
  EXPECT_NEAR(r.twoSided, 34.0 / 70.0, 1e-12);  // R: 0.4857
}

// The paper's drumming result: STM 4 of 5 learned, no STM 0 of 5.
// N = 10, row A = 5, successes = 4: P(x) = C(5,x) C(5,4-x) / 210 = {5, 50, 100, 50, 5} / 210.
// Observed x = 4: one-sided greater = 5/210 = 0.0238 (the paper's 0.02); two-sided = 10/210.
TEST(FisherExact, PaperDrummingStmAgainstNoStm) {
  const FisherResult r = fisherExact(4, 1, 0, 5);
  EXPECT_NEAR(r.greater, 5.0 / 210.0, 1e-12);
  EXPECT_NEAR(r.twoSided, 10.0 / 210.0, 1e-12);
  EXPECT_NEAR(r.less, 1.0, 1e-12);
}

// The paper's peek-a-boo result: STM 5 of 5, truncated 4 of 5. Successes = 9:
// x ranges 4..5 with P(4) = C(5,4) C(5,5) / C(10,9) = 5/10, P(5) = 5/10.
// greater = 0.5 (the paper's 0.5), two-sided = 1.
TEST(FisherExact, PaperPeekabooStmAgainstTruncated) {
  const FisherResult r = fisherExact(5, 0, 4, 1);
  EXPECT_NEAR(r.greater, 0.5, 1e-12);
  EXPECT_NEAR(r.twoSided, 1.0, 1e-12);
}

TEST(FisherExact, DegenerateTablesGiveOne) {
  const FisherResult all = fisherExact(5, 0, 5, 0);  // every trial succeeded in both groups
  EXPECT_NEAR(all.twoSided, 1.0, 1e-12);
  EXPECT_NEAR(all.greater, 1.0, 1e-12);
  const FisherResult empty = fisherExact(0, 0, 0, 0);
  EXPECT_NEAR(empty.twoSided, 1.0, 1e-12);
  EXPECT_THROW(fisherExact(-1, 0, 0, 0), std::invalid_argument);
}

// x = {1,2,3}, y = {4,5,6}: observed mean(y) - mean(x) = 3. For a relabelling
// with x-sum S, diff = (21 - 2S)/3, |diff| >= 3 iff S <= 6 or S >= 15, which
// only {1,2,3} and {4,5,6} satisfy: exact p = 2 / C(6,3) = 2/20 = 0.1.
TEST(PermutationTest, ExactSmallCaseByHand) {
  const auto r = exactPermutationTest({1, 2, 3}, {4, 5, 6});
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->meanDifference, 3.0);
  EXPECT_NEAR(r->pTwoSided, 0.1, 1e-12);
}

// x = {10,20}, y = {30}: the three relabellings give diffs 15, 0, -15; observed 15,
// so exact p = 2/3.
TEST(PermutationTest, ExactUnevenSizes) {
  const auto r = exactPermutationTest({10, 20}, {30});
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->meanDifference, 15.0);
  EXPECT_NEAR(r->pTwoSided, 2.0 / 3.0, 1e-12);
}

// The randomised test estimates the exact p: with 20000 samples the standard
// error at p = 0.1 is sqrt(0.1 * 0.9 / 20000) = 0.0021, so 0.01 is ~5 SE.
TEST(PermutationTest, RandomisedApproximatesExact) {
  const auto r = permutationTest({1, 2, 3}, {4, 5, 6}, 20000, 42);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->samples, 20000);
  EXPECT_DOUBLE_EQ(r->meanDifference, 3.0);
  EXPECT_NEAR(r->pTwoSided, 0.1, 0.01);
  const auto uneven = permutationTest({10, 20}, {30}, 20000, 7);
  EXPECT_NEAR(uneven->pTwoSided, 2.0 / 3.0, 0.015);
}

TEST(PermutationTest, DeterministicFromSeedAndDefaultsToThousandSamples) {
  const std::vector<double> stm = {120, 200, 95, 310}, truncated = {400, 380, 290};
  const auto a = permutationTest(stm, truncated);
  const auto b = permutationTest(stm, truncated);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->samples, 1000);
  EXPECT_EQ(a->pTwoSided, b->pTwoSided);
  // p is (1 + count) / 1001 for some integer count.
  const double count = a->pTwoSided * 1001.0 - 1.0;
  EXPECT_NEAR(count, std::round(count), 1e-6);
}

TEST(PermutationTest, IdenticalGroupsGiveOneAndEmptyGivesNothing) {
  const auto r = permutationTest({5, 5}, {5, 5, 5}, 200, 3);
  EXPECT_DOUBLE_EQ(r->pTwoSided, 1.0);  // every relabelling ties the observed 0
  EXPECT_FALSE(permutationTest({}, {1.0}));
  EXPECT_FALSE(exactPermutationTest({1.0}, {}));
}

TEST(Statistics, Mean) {
  EXPECT_DOUBLE_EQ(*mean({1, 2, 3, 4}), 2.5);
  EXPECT_FALSE(mean({}));
}

// The paper's drumming result against truncated STM: 4 of 5 against 3 of 5.
// N = 10, row A = 5, successes = 7, x = 2..5: P(x) = C(5,x) C(5,7-x) / C(10,7)
// = {10, 50, 50, 10} / 120. Observed x = 4: one-sided greater = (50 + 10)/120 = 0.5,
// two-sided = 1 (every table is as likely or less). The paper's 0.42 is
// P(observed table) = 50/120 = 0.4167, which is not a p-value.
TEST(FisherExact, PaperDrummingStmAgainstTruncatedPointProbabilityIsNotP) {
  const FisherResult r = fisherExact(4, 1, 3, 2);
  EXPECT_NEAR(r.greater, 0.5, 1e-12);
  EXPECT_NEAR(r.less, 110.0 / 120.0, 1e-12);
  EXPECT_NEAR(r.twoSided, 1.0, 1e-12);
  EXPECT_NEAR(r.observedTableProbability, 50.0 / 120.0, 1e-12);
  EXPECT_GT(std::fabs(r.greater - 0.4167), 0.05);
  EXPECT_GT(std::fabs(r.twoSided - 0.4167), 0.05);
  // 4/5 against 0/5: P(observed) = 5/210 equals the one-sided p there.
  EXPECT_NEAR(fisherExact(4, 1, 0, 5).observedTableProbability, 5.0 / 210.0, 1e-12);
}

// Brute force in the test itself: every way of choosing which 3 of the 7
// pooled values form x, by bit mask. x = {2, 4, 9}, y = {11, 13, 8, 15}.
// The randomised test with a fixed seed and 40000 samples must land within
// 4 standard errors of the enumerated p (and reproduce itself exactly).
TEST(PermutationTest, FixedSeedAgainstBruteForceEnumeration) {
  const std::vector<double> x = {2, 4, 9}, y = {11, 13, 8, 15};
  std::vector<double> pooled(x);
  pooled.insert(pooled.end(), y.begin(), y.end());
  const double observed = (11 + 13 + 8 + 15) / 4.0 - (2 + 4 + 9) / 3.0;  // 11.75 - 5 = 6.75
  int extreme = 0, all = 0;
  for (int mask = 0; mask < (1 << 7); ++mask) {
    if (__builtin_popcount(static_cast<unsigned>(mask)) != 3) continue;
    double sx = 0, sy = 0;
    for (int i = 0; i < 7; ++i) ((mask >> i) & 1 ? sx : sy) += pooled[static_cast<size_t>(i)];
    const double diff = sy / 4.0 - sx / 3.0;
    if (std::fabs(diff) >= std::fabs(observed) - 1e-9) ++extreme;
    ++all;
  }
  ASSERT_EQ(all, 35);  // C(7,3)
  const double exactP = static_cast<double>(extreme) / all;
  const auto r = permutationTest(x, y, 40000, 20261216);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->samples, 40000);
  EXPECT_DOUBLE_EQ(r->meanDifference, observed);
  const double se = std::sqrt(exactP * (1 - exactP) / 40000);
  EXPECT_NEAR(r->pTwoSided, exactP, 4 * se + 1.0 / 40001);
  EXPECT_EQ(permutationTest(x, y, 40000, 20261216)->pTwoSided, r->pTwoSided);
  EXPECT_NEAR(exactPermutationTest(x, y)->pTwoSided, exactP, 1e-12);
}

// {2, 4, 4, 4, 5, 5, 7, 9}: mean 5, squared deviations sum 32, / 7.
TEST(Statistics, SampleStandardDeviation) {
  EXPECT_NEAR(*sampleStandardDeviation({2, 4, 4, 4, 5, 5, 7, 9}), std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_FALSE(sampleStandardDeviation({3.0}));
}
