#include <gtest/gtest.h>

#include <cmath>

#include "core/quantizer.h"

using namespace eiha::core;

namespace {
SensorLayout oneVariable(double lo, double hi, int bins = 8) { return SensorLayout({{"v", "test", lo, hi, bins}}); }
}  // namespace

// Bin edges worked out by hand for [0, 8] with 8 bins: (0,1] -> 0, (1,2] -> 1, ..., (7,8] -> 7.
TEST(Quantizer, EqualWidthBinsClosedOnTheRight) {
  Quantizer q(oneVariable(0.0, 8.0));
  EXPECT_EQ(q.bin(0, 0.0), 0);
  EXPECT_EQ(q.bin(0, 0.5), 0);
  EXPECT_EQ(q.bin(0, 1.0), 0);
  EXPECT_EQ(q.bin(0, 1.01), 1);
  EXPECT_EQ(q.bin(0, 4.0), 3);
  EXPECT_EQ(q.bin(0, 4.5), 4);
  EXPECT_EQ(q.bin(0, 7.99), 7);
  EXPECT_EQ(q.bin(0, 8.0), 7);
}

TEST(Quantizer, ClipsOutOfRangeAndMissing) {
  Quantizer q(oneVariable(-1.0, 1.0));
  EXPECT_EQ(q.bin(0, -5.0), 0);
  EXPECT_EQ(q.bin(0, 5.0), 7);
  EXPECT_EQ(q.bin(0, std::nan("")), 0);
  // -0.5 -> n = 0.25 -> ceil(2) - 1 = 1; 0.1 -> n = 0.55 -> ceil(4.4) - 1 = 4.
  EXPECT_EQ(q.bin(0, -0.5), 1);
  EXPECT_EQ(q.bin(0, 0.1), 4);
}

TEST(Quantizer, BinaryFlagsUseFirstAndLastBin) {
  Quantizer q(oneVariable(0.0, 1.0));
  EXPECT_EQ(q.bin(0, 0.0), 0);
  EXPECT_EQ(q.bin(0, 1.0), 7);
}

TEST(Quantizer, PaperLayoutImageIntensity) {
  Quantizer q(SensorLayout::paperDefault());
  // 255/8 = 31.875 per bin: 31 -> 0, 32 -> 1, 128 -> ceil(4.0157) - 1 = 4, 255 -> 7.
  EXPECT_EQ(q.bin(0, 31.0), 0);
  EXPECT_EQ(q.bin(0, 32.0), 1);
  EXPECT_EQ(q.bin(0, 128.0), 4);
  EXPECT_EQ(q.bin(0, 255.0), 7);
}

TEST(Quantizer, RejectsFrameOfWrongSize) {
  Quantizer q(oneVariable(0.0, 1.0));
  EXPECT_THROW(q.quantize(std::vector<double>{0.1, 0.2}), std::invalid_argument);
}
