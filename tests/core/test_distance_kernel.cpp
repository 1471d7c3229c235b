#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "core/distance_kernel.h"
#include "core/information_distance.h"
#include "tests/support/reference_distance.h"
#include "tests/core/support_windows.h"

using namespace eiha::core;

namespace {

using test_support::Series;
using test_support::windowOf;

/// Per variable: constant, a few bins, or all `bins` values (which exceeds 2h bin pairs
/// for h = 20 and 16 bins, so the pair-counting branch is exercised too).
Series randomSeries(std::mt19937& rng, size_t variables, size_t h, int bins) {
  Series s(variables, std::vector<uint8_t>(h));
  for (auto& v : s) {
    const unsigned kind = rng() % 4;
    const int spread = kind == 0 ? 1 : kind == 1 ? 2 : kind == 2 ? 4 : bins;
    const int base = static_cast<int>(rng() % static_cast<unsigned>(bins));
    for (auto& x : v) x = static_cast<uint8_t>((base + static_cast<int>(rng() % static_cast<unsigned>(spread))) % bins);
  }
  return s;
}

class EveryPath : public ::testing::TestWithParam<kernel::Path> {
 protected:
  void SetUp() override {
    const std::string reason = kernel::unsupportedReason(GetParam());
    if (!reason.empty()) {
      std::cout << "skipping the " << kernel::pathName(GetParam()) << " path: " << reason << "\n";
      GTEST_SKIP() << reason;
    }
  }
};

}  // namespace

// Hand-worked: x = 0,0,1,1 and y = 0,0,0,1 give d = 3 - 1 - 0.8112781245 = 1.1887218755 bits
// (see test_information_distance); a second, constant variable halves the mean.
TEST_P(EveryPath, HandWorkedFourSampleCase) {
  const Series a{{0, 0, 1, 1}, {5, 5, 5, 5}}, b{{0, 0, 0, 1}, {2, 2, 2, 2}};
  EXPECT_NEAR(kernel::distance(GetParam(), windowOf(a), windowOf(b)), 1.1887218755408671 / 2.0, 1e-12);
  // Constant against 0,1,2,3: H = 2 bits.
  EXPECT_NEAR(kernel::distance(GetParam(), windowOf({{3, 3, 3, 3}}), windowOf({{0, 1, 2, 3}})), 2.0, 1e-12);
  EXPECT_NEAR(kernel::distance(GetParam(), windowOf({{0, 1, 2, 3}}), windowOf({{3, 3, 3, 3}})), 2.0, 1e-12);
}

// Bit for bit the engine's kernel (whose results the recorded trials hold), and within
// rounding of the plain probability/log2 reference, over shapes from 1 to 21 samples; with
// 16 bins variables exceed the four mask slots (overflow lists) and queries exceed 2h bin
// pairs (pair counting).
TEST_P(EveryPath, IdenticalToTheEngineKernelAndTheReferenceOnRandomWindows) {
  std::mt19937 rng(29);
  size_t compared = 0;
  for (size_t h : {1u, 2u, 3u, 7u, 20u, 21u}) {
    for (int bins : {2, 8, 16}) {
      for (int t = 0; t < 40; ++t) {
        const Series a = randomSeries(rng, 107, h, bins), b = randomSeries(rng, 107, h, bins);
        const ExperienceWindow wa = windowOf(a), wb = windowOf(b);
        const double engine = InformationDistance::distance(wa, wb);
        const double packed = kernel::distance(GetParam(), wa, wb);
        ASSERT_EQ(packed, engine) << "h " << h << " bins " << bins << " trial " << t;
        ASSERT_NEAR(packed, reference::distance(a, b), 1e-12);
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 6u * 3u * 40u);
}

// Blocks of eight windows (the last one partly filled) give each window the distance it has
// alone, also after windows are moved by removal.
TEST_P(EveryPath, BlocksGiveEachWindowItsOwnDistance) {
  std::mt19937 rng(31);
  const ExperienceWindow query = windowOf(randomSeries(rng, 60, 20, 8));
  std::vector<ExperienceWindow> stored;
  kernel::WindowBlocks blocks(60, 20);
  for (int i = 0; i < 19; ++i) {
    stored.push_back(windowOf(randomSeries(rng, 60, 20, i % 3 == 0 ? 16 : 8)));
    blocks.append(stored.back());
  }
  const kernel::ExpandedQuery expanded(query);
  std::vector<double> scratch(2 * kernel::kLanes * 60);
  auto check = [&] {
    ASSERT_EQ(blocks.size(), stored.size());
    for (size_t b = 0; b < blocks.blocks(); ++b) {
      double out[kernel::kLanes];
      kernel::blockDistances(GetParam(), expanded, blocks.view(), b, out, scratch.data());
      for (size_t l = 0; l < kernel::kLanes && b * kernel::kLanes + l < stored.size(); ++l)
        EXPECT_EQ(out[l], InformationDistance::distance(query, stored[b * kernel::kLanes + l]));
    }
  };
  check();
  for (size_t index : {3u, 0u, 16u}) {  // the last window moves into the hole
    blocks.moveLastTo(index);
    stored[index] = stored.back();
    stored.pop_back();
    check();
  }
}

// The stored quantised marginals bound the distance from below (see neighbour_search.h):
// mean_k |S_X - S_Y| / h <= d, and the quantised gap loses at most 1/scale per variable.
TEST_P(EveryPath, QuantisedMarginalGapIsALowerBound) {
  std::mt19937 rng(37);
  const double scale = kernel::quantisationScale(20);
  EXPECT_EQ(scale, 2.0);  // 20 log2 20 = 86.44; 86.44 * 2 = 172.9 <= 255 < 86.44 * 4
  for (int t = 0; t < 300; ++t) {
    const ExperienceWindow a = windowOf(randomSeries(rng, 107, 20, 8)), b = windowOf(randomSeries(rng, 107, 20, 8));
    const kernel::ExpandedQuery q(a);
    kernel::WindowBlocks blocks(107, 20);
    blocks.append(b);
    uint32_t gaps[kernel::kLanes];
    kernel::blockMarginalGaps(q, blocks.view(), 0, gaps);
    double exactGap = 0.0;
    for (size_t k = 0; k < 107; ++k) exactGap += std::fabs(a.marginalTerm(k) - b.marginalTerm(k));
    EXPECT_NEAR(gaps[0] / scale, exactGap, 107.0 / scale);
    EXPECT_LE((gaps[0] - 107.0) / scale / (107.0 * 20.0), kernel::distance(GetParam(), a, b));
  }
}

INSTANTIATE_TEST_SUITE_P(Kernel, EveryPath,
                         ::testing::Values(kernel::Path::Portable, kernel::Path::Avx2, kernel::Path::Avx512),
                         [](const ::testing::TestParamInfo<kernel::Path>& info) {
                           std::string name = kernel::pathName(info.param);
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(KernelDispatch, SelectsTheFastestAvailablePath) {
  const auto paths = kernel::availablePaths();
  ASSERT_FALSE(paths.empty());
  EXPECT_EQ(paths.front(), kernel::Path::Portable);
  EXPECT_EQ(kernel::selectedPath(), paths.back());
  EXPECT_TRUE(kernel::unsupportedReason(kernel::Path::Portable).empty());
}

// 107 variables, h = 20: one 64-bit word and one byte per variable (963 bytes) and the
// (empty) overflow list of the window; a variable with more than four bins adds its count
// and its masks to that list.
TEST(WindowBlocks, NineBytesPerVariablePlusRareOverflow) {
  Series s(107, std::vector<uint8_t>(20, 3));
  kernel::WindowBlocks blocks(107, 20);
  blocks.append(windowOf(s));
  const double list = sizeof(std::vector<uint32_t>);
  EXPECT_DOUBLE_EQ(blocks.bytesPerWindow(), 963.0 + list);
  for (size_t j = 0; j < 20; ++j) s[0][j] = static_cast<uint8_t>(j % 4);  // 4 bins: still in the word
  blocks.append(windowOf(s));
  EXPECT_DOUBLE_EQ(blocks.bytesPerWindow(), 963.0 + list);
  for (size_t j = 0; j < 20; ++j) s[1][j] = static_cast<uint8_t>(j % 5);  // 5 bins: overflow
  blocks.append(windowOf(s));
  EXPECT_DOUBLE_EQ(blocks.bytesPerWindow(), 963.0 + list + (1 + 5) * 4 / 3.0);
  EXPECT_THROW(kernel::WindowBlocks(107, 22), std::invalid_argument);
}
