#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/experience_window.h"

namespace eiha::core {

/// Crutchfield's information metric between two experiences.
///
/// For each variable k the h time-aligned pairs (x_j, y_j) of the two windows
/// give the joint distribution; d_k = H(X|Y) + H(Y|X) = 2H(X,Y) - H(X) - H(Y)
/// in bits. The experience distance is the MEAN of d_k over the N variables.
///
/// With integer counts, H = log2(h) - (1/h) sum c log2 c, so
///   d_k = (S_X + S_Y - 2 S_XY) / h
/// with the marginal terms S_X, S_Y cached per window and S_XY accumulated
/// from a c*log2(c) difference table. Thread safe (no mutable state).
class InformationDistance {
 public:
  /// Mean distance over variables (bits). Windows must have the same shape.
  static double distance(const ExperienceWindow& a, const ExperienceWindow& b);
  /// d_k for one variable (bits).
  static double variableDistance(const ExperienceWindow& a, const ExperienceWindow& b, size_t k);
};

}  // namespace eiha::core
