// Landmark MDS and Procrustes alignment against configurations worked out by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/analysis/landmark_mds.h"
#include "core/information_distance.h"

namespace {

using eiha::core::alignProcrustes;
using eiha::core::LandmarkMds;

Eigen::MatrixXd pairwiseDistances(const Eigen::MatrixXd& points) {
  Eigen::MatrixXd d(points.rows(), points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    for (Eigen::Index j = 0; j < points.rows(); ++j) d(i, j) = (points.row(i) - points.row(j)).norm();
  return d;
}

// The unit square (0,0), (1,0), (1,1), (0,1): sides 1, diagonals sqrt(2).
Eigen::MatrixXd unitSquareDistances() {
  const double s = std::sqrt(2.0);
  Eigen::MatrixXd d(4, 4);
  d << 0, 1, s, 1,  //
      1, 0, 1, s,   //
      s, 1, 0, 1,   //
      1, s, 1, 0;
  return d;
}

TEST(LandmarkMds, UnitSquareIsRecoveredUpToRigidMotion) {
  const auto mds = LandmarkMds::fit(unitSquareDistances());
  ASSERT_TRUE(mds.has_value());
  const Eigen::MatrixXd coordinates = mds->landmarkCoordinates();
  ASSERT_EQ(coordinates.rows(), 4);
  ASSERT_EQ(coordinates.cols(), 2);
  const Eigen::MatrixXd recovered = pairwiseDistances(coordinates);
  EXPECT_LT((recovered - unitSquareDistances()).cwiseAbs().maxCoeff(), 1e-9);
  // Centred corners are (+-1/2, +-1/2); the non-zero eigenvalues of B = X X^T
  // are those of X^T X = [[sum x^2, sum xy], [sum xy, sum y^2]] = [[1, 0], [0, 1]].
  EXPECT_NEAR(mds->eigenvalues()(0), 1.0, 1e-9);
  EXPECT_NEAR(mds->eigenvalues()(1), 1.0, 1e-9);
  // Centred: the landmarks' mean is the origin.
  EXPECT_LT(coordinates.colwise().mean().norm(), 1e-9);
}

TEST(LandmarkMds, TriangulatedPointKeepsItsDistancesToTheLandmarks) {
  const auto mds = LandmarkMds::fit(unitSquareDistances());
  ASSERT_TRUE(mds.has_value());
  // The point (2, 0): distances 2, 1, sqrt(2), sqrt(5) to the four corners.
  Eigen::VectorXd toLandmarks(4);
  toLandmarks << 2.0, 1.0, std::sqrt(2.0), std::sqrt(5.0);
  const Eigen::VectorXd placed = mds->project(toLandmarks);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR((placed.transpose() - mds->landmarkCoordinates().row(i)).norm(), toLandmarks(i), 1e-9) << i;
  // The centre (1/2, 1/2) is sqrt(1/2) from every corner: it lands on the landmarks' mean (the origin).
  const Eigen::VectorXd centre = mds->project(Eigen::VectorXd::Constant(4, std::sqrt(0.5)));
  EXPECT_LT(centre.norm(), 1e-9);
  // A landmark triangulates onto itself.
  const Eigen::VectorXd corner = mds->project(unitSquareDistances().row(2).transpose());
  EXPECT_LT((corner.transpose() - mds->landmarkCoordinates().row(2)).norm(), 1e-9);
}

TEST(LandmarkMds, ProjectAllMatchesProjectRowByRow) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  Eigen::MatrixXd landmarks(6, 2), others(20, 2);
  for (Eigen::Index i = 0; i < landmarks.size(); ++i) landmarks.data()[i] = uniform(generator);
  for (Eigen::Index i = 0; i < others.size(); ++i) others.data()[i] = uniform(generator);
  const auto mds = LandmarkMds::fit(pairwiseDistances(landmarks));
  ASSERT_TRUE(mds.has_value());
  Eigen::MatrixXd toLandmarks(20, 6);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 6; ++j) toLandmarks(i, j) = (others.row(i) - landmarks.row(j)).norm();
  const Eigen::MatrixXd placed = mds->projectAll(toLandmarks);
  for (int i = 0; i < 20; ++i) {
    EXPECT_LT((placed.row(i).transpose() - mds->project(toLandmarks.row(i).transpose())).norm(), 1e-9);
    // Planar input: every triangulated point is exact, so its pairwise distances
    // to the other triangulated points equal the originals.
    for (int j = 0; j < 20; ++j)
      EXPECT_NEAR((placed.row(i) - placed.row(j)).norm(), (others.row(i) - others.row(j)).norm(), 1e-7);
  }
}

TEST(LandmarkMds, DegenerateInputIsRefused) {
  EXPECT_FALSE(LandmarkMds::fit(Eigen::MatrixXd::Zero(1, 1)).has_value());
  EXPECT_FALSE(LandmarkMds::fit(Eigen::MatrixXd::Zero(3, 3)).has_value());  // all landmarks coincide
  EXPECT_FALSE(LandmarkMds::fit(Eigen::MatrixXd::Zero(3, 2)).has_value());  // not square
  // Collinear landmarks 0, 1, 2 on a line: one positive eigenvalue, second dimension 0.
  Eigen::MatrixXd line(3, 3);
  line << 0, 1, 2, 1, 0, 1, 2, 1, 0;
  const auto mds = LandmarkMds::fit(line);
  ASSERT_TRUE(mds.has_value());
  EXPECT_NEAR(mds->eigenvalues()(0), 2.0, 1e-9);  // centred -1, 0, 1: scatter 2
  EXPECT_NEAR(mds->eigenvalues()(1), 0.0, 1e-9);
  EXPECT_LT(mds->landmarkCoordinates().col(1).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Procrustes, RecoversAQuarterTurnAndTranslation) {
  Eigen::MatrixXd square(4, 2), moved(4, 2);
  square << 0, 0, 1, 0, 1, 1, 0, 1;
  // Rotated by +90 degrees, (x, y) -> (-y, x), then shifted by (3, -1), by hand:
  moved << 3, -1, 3, 0, 2, 0, 2, -1;
  const auto alignment = alignProcrustes(square, moved);
  EXPECT_NEAR(alignment.rotation(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(alignment.rotation(0, 1), -1.0, 1e-12);
  EXPECT_NEAR(alignment.rotation(1, 0), 1.0, 1e-12);
  EXPECT_NEAR(alignment.rotation(1, 1), 0.0, 1e-12);
  EXPECT_NEAR(alignment.translation(0), 3.0, 1e-12);
  EXPECT_NEAR(alignment.translation(1), -1.0, 1e-12);
  EXPECT_NEAR(alignment.rmsError, 0.0, 1e-12);
  EXPECT_LT((alignment.apply(square) - moved).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Procrustes, UndoesAMirrorImage) {
  // A classical-MDS layout is only defined up to reflection: the alignment must undo one.
  Eigen::MatrixXd shape(3, 2), mirrored(3, 2);
  shape << 0, 0, 2, 0, 0, 1;
  mirrored << 0, 0, -2, 0, 0, 1;  // x -> -x
  const auto alignment = alignProcrustes(shape, mirrored);
  EXPECT_NEAR(alignment.rotation.determinant(), -1.0, 1e-12);
  EXPECT_NEAR(alignment.rmsError, 0.0, 1e-12);
}

TEST(Procrustes, ScaleOnlyWhenAllowed) {
  Eigen::MatrixXd shape(3, 2), doubled(3, 2);
  shape << 0, 0, 1, 0, 0, 1;
  doubled << 0, 0, 2, 0, 0, 2;
  const auto rigid = alignProcrustes(shape, doubled);
  EXPECT_DOUBLE_EQ(rigid.scale, 1.0);
  EXPECT_GT(rigid.rmsError, 0.1);
  const auto similar = alignProcrustes(shape, doubled, true);
  EXPECT_NEAR(similar.scale, 2.0, 1e-12);
  EXPECT_NEAR(similar.rmsError, 0.0, 1e-12);
  // One point: a pure translation onto it.
  const auto single = alignProcrustes(shape.topRows(1), Eigen::MatrixXd::Constant(1, 2, 5.0));
  EXPECT_NEAR(single.apply(Eigen::Vector2d(0, 0))(0), 5.0, 1e-12);
}

}  // namespace

// Packed landmarks give each window's distances to them exactly as InformationDistance does
// (bit for bit), for 19 landmarks (three blocks, the last partly filled), and the landmark
// matrix is those distances mirrored with a zero diagonal.
TEST(LandmarkWindows, DistancesAreTheEnginesBitForBit) {
  std::mt19937 rng(53);
  auto randomWindow = [&] {
    std::vector<uint8_t> bins(30 * 20);
    for (size_t k = 0; k < 30; ++k) {
      const unsigned spread = 1 + rng() % 6;
      for (size_t j = 0; j < 20; ++j) bins[k * 20 + j] = static_cast<uint8_t>(rng() % spread);
    }
    return eiha::core::ExperienceWindow(30, 20, bins);
  };
  eiha::core::LandmarkWindows landmarks;
  std::vector<eiha::core::ExperienceWindow> windows;
  for (int i = 0; i < 19; ++i) {
    windows.push_back(randomWindow());
    landmarks.add(windows.back());
  }
  const eiha::core::ExperienceWindow point = randomWindow();
  const Eigen::VectorXd d = landmarks.distancesFrom(point);
  ASSERT_EQ(d.size(), 19);
  for (int i = 0; i < 19; ++i) EXPECT_EQ(d(i), eiha::core::InformationDistance::distance(point, windows[i]));
  const Eigen::MatrixXd m = landmarks.distanceMatrix();
  for (int i = 0; i < 19; ++i) {
    EXPECT_EQ(m(i, i), 0.0);
    for (int j = i + 1; j < 19; ++j) {
      EXPECT_EQ(m(i, j), eiha::core::InformationDistance::distance(windows[i], windows[j]));
      EXPECT_EQ(m(j, i), m(i, j));
    }
  }
}
