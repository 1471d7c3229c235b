#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "core/distance_kernel.h"
#include "core/experience_window.h"

namespace eiha::core {

/// Landmark multidimensional scaling (de Silva & Tenenbaum, "Sparse multidimensional
/// scaling using landmark points", 2004).
///
/// Classical MDS is run on k landmarks only (k x k distances); every other point
/// is placed by distance-based triangulation from its k distances to the
/// landmarks, so adding a point costs k distance computations and never moves
/// the others. Distances are in any unit (the experience map uses mean bits
/// per variable); coordinates come out in the same unit.
///
/// Immutable after fit(); thread safe for concurrent project() calls.
class LandmarkMds {
 public:
  /// Fits the embedding of the landmarks from their symmetric k x k distance
  /// matrix (zero diagonal). Returns nullopt when k < 2, the matrix is not
  /// square, or no eigenvalue of the centred Gram matrix is positive (all
  /// landmarks coincide). Dimensions whose eigenvalue is not positive get
  /// coordinate 0.
  static std::optional<LandmarkMds> fit(const Eigen::MatrixXd& landmarkDistances, int dimensions = 2);

  int dimensions() const { return static_cast<int>(eigenvalues_.size()); }
  int landmarkCount() const { return static_cast<int>(meanSquaredDistance_.size()); }
  /// The landmarks' own coordinates, k x dimensions.
  const Eigen::MatrixXd& landmarkCoordinates() const { return landmarkCoordinates_; }
  /// Eigenvalues of the centred Gram matrix used, largest first (0 for unused dimensions).
  const Eigen::VectorXd& eigenvalues() const { return eigenvalues_; }

  /// Places one point from its k distances to the landmarks (same order as in fit()).
  Eigen::VectorXd project(const Eigen::VectorXd& distancesToLandmarks) const;
  /// Places n points at once: `distances` is n x k, the result n x dimensions.
  Eigen::MatrixXd projectAll(const Eigen::MatrixXd& distances) const;

 private:
  LandmarkMds() = default;
  Eigen::MatrixXd pseudoInverseTransposed_;  // dimensions x k: v_i^T / sqrt(lambda_i)
  Eigen::VectorXd meanSquaredDistance_;      // k: column means of the squared distances
  Eigen::MatrixXd landmarkCoordinates_;      // k x dimensions
  Eigen::VectorXd eigenvalues_;              // dimensions
};

/// The landmarks' windows packed for the bit-sliced distance kernel, so that a new
/// point's k distances to them cost one pass over ceil(k / 8) blocks (a few
/// microseconds at k = 24, 107 variables, h = 20) instead of k separate distances.
/// Distances are InformationDistance's, bit for bit. Windows above
/// kernel::kMaxPackedHorizon samples are compared with InformationDistance directly.
class LandmarkWindows {
 public:
  /// Adds a landmark (all of one shape).
  void add(const ExperienceWindow& window);
  size_t size() const { return windows_.size(); }
  /// Distances (mean bits per variable) from `window` to every landmark, in the order added.
  Eigen::VectorXd distancesFrom(const ExperienceWindow& window) const;
  /// The symmetric k x k matrix of landmark distances (d(i, j) for i < j, mirrored; zero diagonal).
  Eigen::MatrixXd distanceMatrix() const;

 private:
  std::vector<ExperienceWindow> windows_;
  std::unique_ptr<kernel::WindowBlocks> blocks_;
  mutable std::vector<double> scratch_;
};

/// A similarity transform y = scale * R x + t that maps one 2-D layout onto another.
struct ProcrustesAlignment {
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();  ///< orthogonal (a reflection when det = -1)
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  double scale = 1.0;
  double rmsError = 0.0;  ///< root mean squared distance between the mapped `from` and `to`

  /// Applies the transform to each row of an n x 2 matrix.
  Eigen::MatrixXd apply(const Eigen::MatrixXd& points) const;
  Eigen::Vector2d apply(const Eigen::Vector2d& point) const { return scale * rotation * point + translation; }
};

/// Orthogonal Procrustes analysis: the rotation (or reflection), translation
/// and, when `allowScale`, uniform scale that map the rows of `from` (n x 2)
/// onto the matching rows of `to` (n x 2) with the least squared error.
/// With n = 0 the identity; with n = 1 a pure translation.
ProcrustesAlignment alignProcrustes(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to, bool allowScale = false);

}  // namespace eiha::core
