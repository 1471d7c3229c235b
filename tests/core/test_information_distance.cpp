#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/information_distance.h"
#include "tests/support/reference_distance.h"
#include "tests/core/support_windows.h"

using namespace eiha::core;

namespace {

using test_support::Series;
using test_support::windowOf;

Series randomSeries(std::mt19937& rng, size_t variables, size_t h, int bins, double constantFraction) {
  std::uniform_int_distribution<int> bin(0, bins - 1);
  std::bernoulli_distribution constant(constantFraction);
  Series s(variables, std::vector<uint8_t>(h));
  for (auto& v : s) {
    if (constant(rng)) {
      std::fill(v.begin(), v.end(), static_cast<uint8_t>(bin(rng)));
    } else {
      // Few distinct values, as in real sensor windows, plus fully random ones.
      const int spread = 1 + static_cast<int>(rng() % static_cast<unsigned>(bins));
      for (auto& x : v) x = static_cast<uint8_t>(bin(rng) % spread);
    }
  }
  return s;
}

}  // namespace

// x = 0,0,1,1 and y = 0,1,0,1 are independent: H(X) = H(Y) = 1 bit, H(X,Y) = 2 bits,
// so d = H(X|Y) + H(Y|X) = 1 + 1 = 2 bits.
TEST(InformationDistance, HandWorkedIndependentCase) {
  const Series a{{0, 0, 1, 1}}, b{{0, 1, 0, 1}};
  EXPECT_NEAR(InformationDistance::distance(windowOf(a), windowOf(b)), 2.0, 1e-12);
  EXPECT_NEAR(reference::distance(a, b), 2.0, 1e-12);
}

// x = 0,0,1,1 and y = 0,0,0,1: pairs (0,0),(0,0),(1,0),(1,1) with p = 1/2, 1/4, 1/4.
// H(X,Y) = 1.5, H(X) = 1, H(Y) = -(3/4 log2 3/4 + 1/4 log2 1/4) = 0.8112781245,
// d = 2 H(X,Y) - H(X) - H(Y) = 3 - 1 - 0.8112781245 = 1.1887218755 bits.
// With a second variable constant in both windows (contributes 0) the mean halves.
TEST(InformationDistance, HandWorkedFourSampleCase) {
  const Series a{{0, 0, 1, 1}, {5, 5, 5, 5}}, b{{0, 0, 0, 1}, {2, 2, 2, 2}};
  const double d1 = 1.1887218755408671;
  EXPECT_NEAR(InformationDistance::variableDistance(windowOf(a), windowOf(b), 0), d1, 1e-12);
  EXPECT_NEAR(InformationDistance::variableDistance(windowOf(a), windowOf(b), 1), 0.0, 1e-12);
  EXPECT_NEAR(InformationDistance::distance(windowOf(a), windowOf(b)), d1 / 2.0, 1e-12);
  EXPECT_NEAR(reference::distance(a, b), d1 / 2.0, 1e-12);
}

// One side constant: H(X|Y) = 0 and H(Y|X) = H(Y). y = 0,1,2,3 -> H(Y) = 2 bits.
TEST(InformationDistance, ConstantAgainstVaryingIsTheEntropyOfTheOther) {
  const Series a{{3, 3, 3, 3}}, b{{0, 1, 2, 3}};
  EXPECT_NEAR(InformationDistance::distance(windowOf(a), windowOf(b)), 2.0, 1e-12);
  EXPECT_NEAR(InformationDistance::distance(windowOf(b), windowOf(a)), 2.0, 1e-12);
}

TEST(InformationDistance, IdenticalWindowsAreAtZero) {
  std::mt19937 rng(7);
  for (int t = 0; t < 50; ++t) {
    const Series s = randomSeries(rng, 107, 20, 8, 0.3);
    EXPECT_NEAR(InformationDistance::distance(windowOf(s), windowOf(s)), 0.0, 1e-12);
  }
}

// A bijective relabelling of every variable's bins carries the same information: d = 0.
TEST(InformationDistance, BijectiveRelabellingIsAtZero) {
  std::mt19937 rng(11);
  for (int t = 0; t < 50; ++t) {
    const Series s = randomSeries(rng, 30, 20, 8, 0.2);
    Series relabelled = s;
    for (auto& v : relabelled) {
      std::array<uint8_t, 8> perm{0, 1, 2, 3, 4, 5, 6, 7};
      std::shuffle(perm.begin(), perm.end(), rng);
      for (auto& x : v) x = perm[x];
    }
    EXPECT_NEAR(InformationDistance::distance(windowOf(s), windowOf(relabelled)), 0.0, 1e-12);
  }
}

TEST(InformationDistance, IsSymmetric) {
  std::mt19937 rng(13);
  for (int t = 0; t < 200; ++t) {
    const auto a = windowOf(randomSeries(rng, 20, 20, 8, 0.3));
    const auto b = windowOf(randomSeries(rng, 20, 20, 8, 0.3));
    EXPECT_NEAR(InformationDistance::distance(a, b), InformationDistance::distance(b, a), 1e-12);
  }
}

TEST(InformationDistance, SatisfiesTheTriangleInequality) {
  std::mt19937 rng(17);
  for (int t = 0; t < 2000; ++t) {
    const auto a = windowOf(randomSeries(rng, 5, 20, 8, 0.2));
    const auto b = windowOf(randomSeries(rng, 5, 20, 8, 0.2));
    const auto c = windowOf(randomSeries(rng, 5, 20, 8, 0.2));
    const double ab = InformationDistance::distance(a, b);
    const double bc = InformationDistance::distance(b, c);
    const double ac = InformationDistance::distance(a, c);
    EXPECT_LE(ac, ab + bc + 1e-12);
    EXPECT_GE(ab, -1e-12);
  }
}

// The fast integer-count kernel agrees with the plain probability implementation.
TEST(InformationDistance, FastKernelMatchesReferenceOnRandomWindows) {
  std::mt19937 rng(19);
  double worst = 0.0;
  for (int t = 0; t < 500; ++t) {
    const int bins = (t % 3 == 0) ? 16 : 8;
    const Series a = randomSeries(rng, 107, 20, bins, 0.3);
    const Series b = randomSeries(rng, 107, 20, bins, 0.3);
    const double fast = InformationDistance::distance(windowOf(a), windowOf(b));
    const double slow = reference::distance(a, b);
    worst = std::max(worst, std::fabs(fast - slow));
  }
  EXPECT_LE(worst, 1e-9);
}

// Long windows (above 64 samples) use the pair-counting path only.
TEST(InformationDistance, LongWindowsMatchReference) {
  std::mt19937 rng(23);
  for (int t = 0; t < 50; ++t) {
    const Series a = randomSeries(rng, 20, 80, 8, 0.2);
    const Series b = randomSeries(rng, 20, 80, 8, 0.2);
    EXPECT_NEAR(InformationDistance::distance(windowOf(a), windowOf(b)), reference::distance(a, b), 1e-9);
  }
}

TEST(InformationDistance, WindowFromFramesIsTransposed) {
  const std::vector<uint8_t> f0{1, 2}, f1{3, 4}, f2{5, 6};
  const ExperienceWindow w({&f0, &f1, &f2});
  EXPECT_EQ(w.variables(), 2u);
  EXPECT_EQ(w.horizon(), 3u);
  EXPECT_EQ(w.at(0, 0), 1);
  EXPECT_EQ(w.at(0, 2), 5);
  EXPECT_EQ(w.at(1, 1), 4);
  // S = sum c log2 c: all counts 1 -> 0.
  EXPECT_DOUBLE_EQ(w.marginalTerm(0), 0.0);
}

TEST(InformationDistance, RejectsWindowsOfDifferentShape) {
  const Series a{{0, 1, 0, 1}}, b{{0, 1, 0}};
  EXPECT_THROW(InformationDistance::distance(windowOf(a), windowOf(b)), std::invalid_argument);
}
