// ExperienceProjector: the experience map's landmark choice, stable placement, and
// that a point is placed from its true information distances to the landmarks.

#include <gtest/gtest.h>

#include <random>

#include "app/workbench/experience_projector.h"
#include "core/analysis/landmark_mds.h"
#include "core/information_distance.h"

using eiha::app::ExperienceProjector;
using eiha::core::ExperienceWindow;
using eiha::core::InformationDistance;

namespace {

ExperienceWindow randomWindow(std::mt19937& rng) {
  std::vector<uint8_t> bins(12 * 20);
  for (size_t k = 0; k < 12; ++k) {
    const unsigned spread = 1 + rng() % 5;
    for (size_t j = 0; j < 20; ++j) bins[k * 20 + j] = static_cast<uint8_t>(rng() % spread);
  }
  return ExperienceWindow(12, 20, bins);
}

/// Adds `count` random windows with ids 0.. and returns them.
std::vector<ExperienceWindow> addRandom(ExperienceProjector& projector, int count, std::mt19937& rng) {
  std::vector<ExperienceWindow> windows;
  for (int id = 0; id < count; ++id) {
    windows.push_back(randomWindow(rng));
    projector.add(id, windows.back());
  }
  return windows;
}

TEST(ExperienceProjector, DuplicatesNeverBecomeLandmarksAndTheSetStopsAtItsSize) {
  std::mt19937 rng(5);
  ExperienceProjector projector(4, 0.05);
  const ExperienceWindow first = randomWindow(rng);
  projector.add(1, first);
  projector.add(2, first);  // distance 0 to the first landmark: not a landmark
  EXPECT_EQ(projector.landmarkCount(), 1);
  for (int id = 3; id < 30; ++id) projector.add(id, randomWindow(rng));
  EXPECT_EQ(projector.landmarkCount(), 4);
  EXPECT_EQ(projector.positions().size(), 29u);
  projector.remove(7);
  EXPECT_FALSE(projector.position(7).has_value());
}

// Once the landmark set is full, a new point moves nobody, and a copy of an experience
// lands exactly where that experience is (same distances to the landmarks).
TEST(ExperienceProjector, FullSetPlacesNewPointsWithoutMovingOthers) {
  std::mt19937 rng(11);
  ExperienceProjector projector(3, 0.05);
  const std::vector<ExperienceWindow> windows = addRandom(projector, 10, rng);
  ASSERT_EQ(projector.landmarkCount(), 3);
  const auto before = projector.positions();
  projector.add(100, windows[6]);
  for (const auto& [id, p] : before) EXPECT_EQ(projector.position(id).value(), p) << "experience " << id;
  EXPECT_NEAR((projector.position(100).value() - before.at(6)).norm(), 0.0, 1e-12);
}

// The map distance between two points placed from three landmarks in the plane reproduces
// their information distances to the landmarks: with 3 landmarks the 2-D MDS is exact for
// the landmarks themselves, so landmark-to-landmark map distances equal the information
// distances (up to the eigenvalues' rounding).
TEST(ExperienceProjector, LandmarksSitAtTheirInformationDistances) {
  std::mt19937 rng(23);
  ExperienceProjector projector(3, 0.05);
  const std::vector<ExperienceWindow> windows = addRandom(projector, 3, rng);
  ASSERT_EQ(projector.landmarkCount(), 3);
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const double onMap = (projector.position(i).value() - projector.position(j).value()).norm();
      EXPECT_NEAR(onMap, InformationDistance::distance(windows[i], windows[j]), 1e-9) << i << "-" << j;
    }
}

}  // namespace
