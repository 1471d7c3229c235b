#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <set>

#include "core/distance_kernel.h"
#include "core/information_distance.h"
#include "tests/core/support_windows.h"
#include "tests/support/reference_distance.h"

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
                         ::testing::Values(kernel::Path::Portable, kernel::Path::Popcnt, kernel::Path::Avx2,
                                           kernel::Path::Avx512),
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
// window's 4-byte offset into the overflow lists; a variable with more than four bins adds
// to the window's list: its length word, the variable's count and one word per bin.
TEST(WindowBlocks, NineBytesPerVariablePlusRareOverflow) {
  Series s(107, std::vector<uint8_t>(20, 3));
  kernel::WindowBlocks blocks(107, 20);
  blocks.append(windowOf(s));
  EXPECT_DOUBLE_EQ(blocks.bytesPerWindow(), 967.0);
  for (size_t j = 0; j < 20; ++j) s[0][j] = static_cast<uint8_t>(j % 4);  // 4 bins: still in the word
  blocks.append(windowOf(s));
  EXPECT_DOUBLE_EQ(blocks.bytesPerWindow(), 967.0);
  for (size_t j = 0; j < 20; ++j) s[1][j] = static_cast<uint8_t>(j % 5);  // 5 bins: overflow
  blocks.append(windowOf(s));
  EXPECT_DOUBLE_EQ(blocks.bytesPerWindow(), 967.0 + (1 + 1 + 5) * 4 / 3.0);
  blocks.moveLastTo(0);  // the first window leaves, the overflowing one takes its place
  EXPECT_DOUBLE_EQ(blocks.bytesPerWindow(), 967.0 + (1 + 1 + 5) * 4 / 2.0);
  blocks.moveLastTo(0);  // now the overflowing window leaves: its list no longer counts
  EXPECT_DOUBLE_EQ(blocks.bytesPerWindow(), 967.0);
  EXPECT_THROW(kernel::WindowBlocks(107, 22), std::invalid_argument);
}

// The packed record is the whole window: unpacking gives back every bin, the marginal terms
// bit for bit and the masks, for windows in the word (up to four bins below 16), with more
// bins or with bins from 16 up (overflow lists), after removals move records; a query read
// from the packed record is the query of the original window.
TEST(WindowBlocks, UnpackGivesTheOriginalWindowBack) {
  std::mt19937 rng(47);
  kernel::WindowBlocks blocks(30, 20);
  std::vector<Series> originals;
  for (int i = 0; i < 21; ++i) {
    Series s = randomSeries(rng, 30, 20, i % 3 == 0 ? 16 : 8);
    if (i % 5 == 0) s[7] = std::vector<uint8_t>(20, 200);  // constant, bin 200
    if (i % 7 == 0)
      for (size_t j = 0; j < 20; ++j) s[9][j] = j % 2 ? 17 : 3;  // bins 3 and 17
    originals.push_back(s);
    blocks.append(windowOf(s));
  }
  auto check = [&] {
    ASSERT_EQ(blocks.size(), originals.size());
    for (size_t i = 0; i < originals.size(); ++i) {
      const ExperienceWindow original = windowOf(originals[i]);
      const ExperienceWindow unpacked = blocks.window(i);
      ASSERT_EQ(unpacked.bins(), original.bins()) << "window " << i;
      for (size_t k = 0; k < 30; ++k) {
        ASSERT_EQ(unpacked.marginalTerm(k), original.marginalTerm(k));
        ASSERT_EQ(unpacked.isConstant(k), original.isConstant(k));
        ASSERT_EQ(unpacked.maskCount(k), original.maskCount(k));
        for (size_t t = 0; t < original.maskCount(k); ++t)
          ASSERT_EQ(unpacked.masksBegin(k)[t], original.masksBegin(k)[t]);
        ASSERT_EQ(blocks.bin(i, k, 13), originals[i][k][13]);
      }
      const kernel::ExpandedQuery fromRecord(blocks, i), fromWindow(original);
      const ExperienceWindow other = windowOf(originals[(i + 1) % originals.size()]);
      ASSERT_EQ(kernel::distance(kernel::Path::Portable, other, original),
                InformationDistance::distance(other, original));
      kernel::WindowBlocks single(30, 20);
      single.append(other);
      std::vector<double> scratch(2 * kernel::kLanes * 30);
      double a[kernel::kLanes], b[kernel::kLanes];
      kernel::blockDistances(kernel::Path::Portable, fromRecord, single.view(), 0, a, scratch.data());
      kernel::blockDistances(kernel::Path::Portable, fromWindow, single.view(), 0, b, scratch.data());
      ASSERT_EQ(a[0], b[0]);
      ASSERT_EQ(a[0], InformationDistance::distance(original, other));
    }
  };
  check();
  for (size_t index : {0u, 5u, 18u, 3u}) {
    blocks.moveLastTo(index);
    originals[index] = originals.back();
    originals.pop_back();
    check();
  }
  kernel::WindowBlocks copy(30, 20);
  copy.appendFrom(blocks, 2);
  EXPECT_EQ(copy.window(0).bins(), windowOf(originals[2]).bins());
}

namespace {

/// Words of a window's overflow list worked out from its series: a length word when some
/// variable has more than four bins or a bin from 16 up, then per such variable a count
/// word and one word per bin.
size_t overflowWords(const Series& s) {
  size_t words = 0;
  for (const auto& v : s) {
    const std::set<uint8_t> bins(v.begin(), v.end());
    if (bins.size() > 4 || *bins.rbegin() >= 16) words += 1 + bins.size();
  }
  return words ? words + 1 : 0;
}

}  // namespace

// Chunks of two blocks (16 windows): windows on both sides of several chunk boundaries give
// the distances they have alone (InformationDistance bit for bit, the reference within
// 1e-12) and unpack to the original, their overflow lists included, through moves from the
// last chunk into earlier ones, removals that empty chunks and appends that refill them.
TEST_P(EveryPath, WindowsKeepTheirDistancesAcrossChunks) {
  std::mt19937 rng(53);
  const size_t vars = 24;
  const Series querySeries = randomSeries(rng, vars, 20, 8);
  const ExperienceWindow query = windowOf(querySeries);
  const kernel::ExpandedQuery expanded(query);
  kernel::WindowBlocks blocks(vars, 20, 2);
  EXPECT_EQ(blocks.chunkWindows(), 16u);
  std::vector<Series> stored;
  auto add = [&] {
    Series s = randomSeries(rng, vars, 20, stored.size() % 3 == 0 ? 16 : 8);
    if (stored.size() % 5 == 0) s[7] = std::vector<uint8_t>(20, 200);  // a bin from 16 up: overflow
    if (stored.size() % 7 == 0)
      for (size_t j = 0; j < 20; ++j) s[9][j] = static_cast<uint8_t>(j % 6);  // six bins: overflow
    stored.push_back(s);
    blocks.append(windowOf(s));
  };
  std::vector<double> scratch(2 * kernel::kLanes * vars);
  auto check = [&] {
    ASSERT_EQ(blocks.size(), stored.size());
    ASSERT_EQ(blocks.chunks(), (stored.size() + 15) / 16);
    size_t overflow = 0;
    for (size_t c = 0; c < blocks.chunks(); ++c) {
      const kernel::WindowBlocks::View view = blocks.view(c);
      ASSERT_EQ(blocks.blocksIn(c), std::min<size_t>(2, (stored.size() - 16 * c + 7) / 8));
      for (size_t b = 0; b < blocks.blocksIn(c); ++b) {
        double out[kernel::kLanes];
        kernel::blockDistances(GetParam(), expanded, view, b, out, scratch.data());
        for (size_t l = 0; l < kernel::kLanes && 16 * c + 8 * b + l < stored.size(); ++l) {
          const Series& s = stored[16 * c + 8 * b + l];
          ASSERT_EQ(out[l], InformationDistance::distance(query, windowOf(s))) << "window " << 16 * c + 8 * b + l;
          ASSERT_NEAR(out[l], reference::distance(querySeries, s), 1e-12);
        }
      }
    }
    for (size_t i = 0; i < stored.size(); ++i) {
      ASSERT_EQ(blocks.window(i).bins(), windowOf(stored[i]).bins()) << "window " << i;
      overflow += overflowWords(stored[i]);
    }
    EXPECT_DOUBLE_EQ(blocks.bytesPerWindow(), vars * 9.0 + 4.0 + 4.0 * overflow / stored.size());
  };
  auto removeAt = [&](size_t index) {
    blocks.moveLastTo(index);
    stored[index] = stored.back();
    stored.pop_back();
  };
  for (int i = 0; i < 75; ++i) add();  // five chunks, the last one partly filled
  check();
  // The last window (chunk 4) moves into chunks 0, 1 and 3, and into its own chunk.
  for (size_t index : {0u, 21u, 63u, 70u, 3u}) {
    removeAt(index);
    check();
  }
  // The last window itself leaves; then down to 9 windows (chunks emptied and dropped).
  removeAt(stored.size() - 1);
  check();
  while (stored.size() > 9) removeAt(rng() % stored.size());
  check();
  // Refilled: a chunk kept empty and new ones take windows again.
  for (int i = 0; i < 40; ++i) add();
  check();
  kernel::WindowBlocks copy(vars, 20, 1);
  for (size_t i = 0; i < stored.size(); ++i) copy.appendFrom(blocks, i);
  for (size_t i = 0; i < stored.size(); ++i) ASSERT_EQ(copy.window(i).bins(), windowOf(stored[i]).bins());
  EXPECT_EQ(copy.chunks(), (stored.size() + 7) / 8);
  EXPECT_DOUBLE_EQ(copy.bytesPerWindow(), blocks.bytesPerWindow());
  EXPECT_THROW(kernel::WindowBlocks(vars, 20, 0), std::invalid_argument);
  EXPECT_THROW(blocks.view(blocks.chunks() + 5), std::out_of_range);
}
