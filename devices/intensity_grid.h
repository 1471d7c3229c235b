#pragma once

#include <array>

#include <opencv2/core/mat.hpp>

namespace eiha::devices {

/// How the 64 image variables are computed from the cell means.
enum class IntensityMode {
  /// The paper's "intensity image": each cell's mean luminance, 0..255.
  Absolute,
  /// The original implementation's relative brightness:
  /// clip(128 * cell_mean / image_mean, 0, 255) (128 everywhere for a black image).
  Relative,
};

/// The 8x8 intensity image: the mean luminance 0.3R + 0.59G + 0.11B of each
/// cell of an 8x8 grid over `bgr` (BGR 8-bit, or 1-channel gray taken as the
/// luminance), 0..255, row-major (index = row * 8 + column). Cell borders are
/// at floor(k * size / 8). Throws std::invalid_argument for an empty image or
/// one smaller than 8x8 pixels. Thread safe (pure function).
std::array<double, 64> intensityGrid8x8(const cv::Mat& bgr, IntensityMode mode = IntensityMode::Absolute);

}  // namespace eiha::devices
