#include "core/analysis/landmark_mds.h"

#include <cmath>
#include <stdexcept>

#include "core/information_distance.h"

namespace eiha::core {

void LandmarkWindows::add(const ExperienceWindow& window) {
  if (!windows_.empty() &&
      (window.variables() != windows_.front().variables() || window.horizon() != windows_.front().horizon()))
    throw std::invalid_argument("landmark windows differ in shape");
  if (windows_.empty() && window.horizon() >= 1 && window.horizon() <= kernel::kMaxPackedHorizon && window.hasMasks())
    blocks_ = std::make_unique<kernel::WindowBlocks>(window.variables(), window.horizon());
  if (blocks_) blocks_->append(window);
  windows_.push_back(window);
}

Eigen::VectorXd LandmarkWindows::distancesFrom(const ExperienceWindow& window) const {
  const Eigen::Index k = static_cast<Eigen::Index>(windows_.size());
  Eigen::VectorXd d(k);
  if (!blocks_) {
    for (Eigen::Index i = 0; i < k; ++i) d(i) = InformationDistance::distance(window, windows_[static_cast<size_t>(i)]);
    return d;
  }
  const kernel::ExpandedQuery query(window);
  scratch_.resize(2 * kernel::kLanes * window.variables() + 1);
  double lanes[kernel::kLanes];
  for (size_t c = 0; c < blocks_->chunks(); ++c) {
    const kernel::WindowBlocks::View view = blocks_->view(c);
    for (size_t cb = 0; cb < blocks_->blocksIn(c); ++cb) {
      kernel::blockDistances(kernel::selectedPath(), query, view, cb, lanes, scratch_.data());
      const size_t first = (c * blocks_->chunkBlocks() + cb) * kernel::kLanes;
      for (size_t l = 0; l < kernel::kLanes && first + l < windows_.size(); ++l)
        d(static_cast<Eigen::Index>(first + l)) = lanes[l];
    }
  }
  return d;
}

Eigen::MatrixXd LandmarkWindows::distanceMatrix() const {
  const Eigen::Index k = static_cast<Eigen::Index>(windows_.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(k, k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const Eigen::VectorXd row = distancesFrom(windows_[static_cast<size_t>(i)]);
    for (Eigen::Index j = i + 1; j < k; ++j) d(i, j) = d(j, i) = row(j);
  }
  return d;
}

std::optional<LandmarkMds> LandmarkMds::fit(const Eigen::MatrixXd& landmarkDistances, int dimensions) {
  const Eigen::Index k = landmarkDistances.rows();
  if (k < 2 || landmarkDistances.cols() != k || dimensions < 1) return std::nullopt;

  // Squared distances, symmetrised against rounding in the caller's matrix.
  const Eigen::MatrixXd squared = (0.5 * (landmarkDistances + landmarkDistances.transpose())).array().square().matrix();
  // Double centring: B = -1/2 J D^2 J with J = I - 1/k 11^T.
  const Eigen::VectorXd columnMean = squared.colwise().mean().transpose();
  const double grandMean = columnMean.mean();
  Eigen::MatrixXd gram(k, k);
  for (Eigen::Index i = 0; i < k; ++i)
    for (Eigen::Index j = 0; j < k; ++j)
      gram(i, j) = -0.5 * (squared(i, j) - columnMean(i) - columnMean(j) + grandMean);

  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
  if (solver.info() != Eigen::Success) return std::nullopt;
  // Eigen sorts ascending; take the largest `dimensions`.
  const Eigen::VectorXd& values = solver.eigenvalues();
  const Eigen::MatrixXd& vectors = solver.eigenvectors();
  const double tolerance = 1e-12 * std::max(1.0, std::abs(values(k - 1)));
  if (!(values(k - 1) > tolerance)) return std::nullopt;

  LandmarkMds mds;
  mds.eigenvalues_ = Eigen::VectorXd::Zero(dimensions);
  mds.pseudoInverseTransposed_ = Eigen::MatrixXd::Zero(dimensions, k);
  mds.landmarkCoordinates_ = Eigen::MatrixXd::Zero(k, dimensions);
  for (int d = 0; d < dimensions && d < k; ++d) {
    const double lambda = values(k - 1 - d);
    if (!(lambda > tolerance)) break;
    Eigen::VectorXd v = vectors.col(k - 1 - d);
    // Fix the sign so that the same input always gives the same layout: the
    // component of largest magnitude is positive.
    Eigen::Index largest = 0;
    v.cwiseAbs().maxCoeff(&largest);
    if (v(largest) < 0) v = -v;
    const double root = std::sqrt(lambda);
    mds.eigenvalues_(d) = lambda;
    mds.landmarkCoordinates_.col(d) = root * v;
    mds.pseudoInverseTransposed_.row(d) = v.transpose() / root;
  }
  mds.meanSquaredDistance_ = columnMean;
  return mds;
}

Eigen::VectorXd LandmarkMds::project(const Eigen::VectorXd& distancesToLandmarks) const {
  const Eigen::VectorXd squared = distancesToLandmarks.array().square().matrix();
  return -0.5 * pseudoInverseTransposed_ * (squared - meanSquaredDistance_);
}

Eigen::MatrixXd LandmarkMds::projectAll(const Eigen::MatrixXd& distances) const {
  Eigen::MatrixXd squared = distances.array().square().matrix();
  squared.rowwise() -= meanSquaredDistance_.transpose();
  return -0.5 * squared * pseudoInverseTransposed_.transpose();
}

Eigen::MatrixXd ProcrustesAlignment::apply(const Eigen::MatrixXd& points) const {
  Eigen::MatrixXd mapped = scale * points * rotation.transpose();
  mapped.rowwise() += translation.transpose();
  return mapped;
}

ProcrustesAlignment alignProcrustes(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to, bool allowScale) {
  ProcrustesAlignment alignment;
  const Eigen::Index n = std::min(from.rows(), to.rows());
  if (n == 0 || from.cols() != 2 || to.cols() != 2) return alignment;
  const Eigen::MatrixXd a = from.topRows(n);
  const Eigen::MatrixXd b = to.topRows(n);
  const Eigen::RowVector2d meanA = a.colwise().mean();
  const Eigen::RowVector2d meanB = b.colwise().mean();
  const Eigen::MatrixXd ca = a.rowwise() - meanA;
  const Eigen::MatrixXd cb = b.rowwise() - meanB;

  if (n >= 2) {
    // Maximise trace(R^T * cb^T ca): R = U V^T from the SVD of cb^T ca.
    const Eigen::Matrix2d cross = cb.transpose() * ca;
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
    alignment.rotation = svd.matrixU() * svd.matrixV().transpose();
    if (allowScale) {
      const double spread = ca.squaredNorm();
      if (spread > 0) alignment.scale = svd.singularValues().sum() / spread;
    }
  }
  alignment.translation = meanB.transpose() - alignment.scale * alignment.rotation * meanA.transpose();
  const Eigen::MatrixXd residual = alignment.apply(a) - b;
  alignment.rmsError = std::sqrt(residual.squaredNorm() / static_cast<double>(n));
  return alignment;
}

}  // namespace eiha::core
