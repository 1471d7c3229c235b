// The 8x8 intensity image: mean luminance 0.3R + 0.59G + 0.11B per cell.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "devices/intensity_grid.h"

using eiha::devices::intensityGrid8x8;
using eiha::devices::IntensityMode;

TEST(IntensityGrid, UniformCellsGiveTheirLuminance) {
  // 16x16 image, each 2x2 cell a single colour: B = 10*row, G = 10*column, R = 50.
  cv::Mat image(16, 16, CV_8UC3);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) image.at<cv::Vec3b>(y, x) = cv::Vec3b(10 * (y / 2), 10 * (x / 2), 50);
  const auto grid = intensityGrid8x8(image);
  // Cell (row 3, column 5): 0.11*30 + 0.59*50 + 0.3*50 = 3.3 + 29.5 + 15 = 47.8
  EXPECT_NEAR(grid[3 * 8 + 5], 47.8, 1e-9);
  // Cell (0, 0): 0.3 * 50 = 15
  EXPECT_NEAR(grid[0], 15.0, 1e-9);
  // Cell (7, 7): 0.11*70 + 0.59*70 + 15 = 7.7 + 41.3 + 15 = 64
  EXPECT_NEAR(grid[63], 64.0, 1e-9);
}

TEST(IntensityGrid, WhiteIs255AndBlackIsZero) {
  const auto white = intensityGrid8x8(cv::Mat(240, 320, CV_8UC3, cv::Scalar(255, 255, 255)));
  const auto black = intensityGrid8x8(cv::Mat(240, 320, CV_8UC3, cv::Scalar(0, 0, 0)));
  for (int i = 0; i < 64; ++i) {
    EXPECT_NEAR(white[i], 255.0, 1e-9);  // (0.3 + 0.59 + 0.11) * 255
    EXPECT_NEAR(black[i], 0.0, 1e-9);
  }
}

TEST(IntensityGrid, UnevenSizesSplitAtFloorBorders) {
  // 10 columns: borders floor(k*10/8) = 0,1,2,3,5,6,7,8,10 -> column cell 3 spans x = 3..4.
  // Gray image with value x*20 in column x: cell column 3 mean = (60 + 80) / 2 = 70.
  cv::Mat gray(8, 10, CV_8UC1);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 10; ++x) gray.at<uint8_t>(y, x) = static_cast<uint8_t>(x * 20);
  const auto grid = intensityGrid8x8(gray);
  EXPECT_NEAR(grid[3], 70.0, 1e-9);
  EXPECT_NEAR(grid[7], (160.0 + 180.0) / 2.0, 1e-9);  // x = 8..9
  EXPECT_NEAR(grid[8 * 7 + 2], 40.0, 1e-9);           // x = 2 alone
}

TEST(IntensityGrid, RelativeModeScalesByImageMean) {
  // Left half black, right half gray 100: image mean 50, so the right cells are
  // 128 * 100 / 50 = 256 -> clipped to 255, the left cells 0.
  cv::Mat gray(8, 16, CV_8UC1, cv::Scalar(0));
  gray(cv::Rect(8, 0, 8, 8)).setTo(100);
  const auto grid = intensityGrid8x8(gray, IntensityMode::Relative);
  EXPECT_NEAR(grid[0], 0.0, 1e-9);
  EXPECT_NEAR(grid[7], 255.0, 1e-9);
  // Uniform image: every cell equals the mean -> 128.
  const auto uniform = intensityGrid8x8(cv::Mat(8, 8, CV_8UC1, cv::Scalar(40)), IntensityMode::Relative);
  EXPECT_NEAR(uniform[20], 128.0, 1e-9);
  // Black image: defined as 128 everywhere (no division by zero).
  const auto black = intensityGrid8x8(cv::Mat(8, 8, CV_8UC1, cv::Scalar(0)), IntensityMode::Relative);
  EXPECT_NEAR(black[5], 128.0, 1e-9);
}

TEST(IntensityGrid, RejectsTooSmallOrEmptyImages) {
  EXPECT_THROW(intensityGrid8x8(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(intensityGrid8x8(cv::Mat(4, 4, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(intensityGrid8x8(cv::Mat(8, 8, CV_32FC1)), std::invalid_argument);
}
