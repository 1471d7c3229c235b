#include "devices/intensity_grid.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace eiha::devices {

namespace {

double luminanceAt(const cv::Mat& image, int row, int column) {
  if (image.channels() == 1) {
    return image.depth() == CV_8U ? image.at<uint8_t>(row, column) : 0.0;
  }
  const uint8_t* pixel = image.ptr<uint8_t>(row) + column * image.channels();
  // BGR order: 0.11 B + 0.59 G + 0.3 R
  return 0.11 * pixel[0] + 0.59 * pixel[1] + 0.3 * pixel[2];
}

}  // namespace

std::array<double, 64> intensityGrid8x8(const cv::Mat& bgr, IntensityMode mode) {
  if (bgr.empty() || bgr.rows < 8 || bgr.cols < 8) {
    throw std::invalid_argument("intensity grid: image must be at least 8x8 pixels, got " + std::to_string(bgr.cols) +
                                "x" + std::to_string(bgr.rows));
  }
  if (bgr.depth() != CV_8U || (bgr.channels() != 1 && bgr.channels() != 3 && bgr.channels() != 4)) {
    throw std::invalid_argument("intensity grid: image must be 8-bit gray, BGR or BGRA");
  }
  std::array<double, 64> sums{};
  std::array<int, 64> counts{};
  // Cell index of every column, computed once.
  std::vector<int> cellColumn(bgr.cols);
  for (int c = 0; c < 8; ++c) {
    const int begin = c * bgr.cols / 8;
    const int end = (c + 1) * bgr.cols / 8;
    for (int x = begin; x < end; ++x) cellColumn[x] = c;
  }
  double total = 0.0;
  for (int r = 0; r < 8; ++r) {
    const int rowBegin = r * bgr.rows / 8;
    const int rowEnd = (r + 1) * bgr.rows / 8;
    for (int y = rowBegin; y < rowEnd; ++y) {
      for (int x = 0; x < bgr.cols; ++x) {
        const int cell = r * 8 + cellColumn[x];
        const double luminance = luminanceAt(bgr, y, x);
        sums[cell] += luminance;
        counts[cell] += 1;
        total += luminance;
      }
    }
  }
  std::array<double, 64> grid{};
  for (int i = 0; i < 64; ++i) grid[i] = sums[i] / counts[i];
  if (mode == IntensityMode::Relative) {
    const double imageMean = total / (static_cast<double>(bgr.rows) * bgr.cols);
    for (double& cell : grid) {
      cell = imageMean > 0.0 ? std::clamp(128.0 * cell / imageMean, 0.0, 255.0) : 128.0;
    }
  }
  return grid;
}

}  // namespace eiha::devices
