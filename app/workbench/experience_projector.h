#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Dense>

#include "core/analysis/landmark_mds.h"
#include "core/experience_window.h"

namespace eiha::app {

/// Places experiences on a stable 2-D map as they are created: landmark MDS
/// (core::LandmarkMds; distances to the landmarks through the packed kernel,
/// core::LandmarkWindows) with landmarks chosen max-min from the first
/// experiences (a new one becomes a landmark while fewer than maxLandmarks
/// exist and it is farther than landmarkSpacing from all of them). While the
/// landmark set grows, the layout is refitted and aligned to the previous one
/// by Procrustes (rotation, reflection, translation), so points keep their
/// places; once the set is full, each new experience costs maxLandmarks
/// distance computations and nothing else moves. Forgotten or merged
/// experiences are dropped from the map but landmarks keep their windows.
/// Deterministic for the same sequence of calls. Not thread safe: use from
/// the trial thread (live) or a loader thread (explore).
class ExperienceProjector {
 public:
  explicit ExperienceProjector(int maxLandmarks = 24, double landmarkSpacing_bits = 0.35);

  /// Adds an experience (ids unique); its window is copied while the landmark set is not full.
  void add(int64_t id, const eiha::core::ExperienceWindow& window);
  /// Drops an experience from the map (merged or forgotten).
  void remove(int64_t id);
  /// Current position in bits, or nullopt for unknown ids.
  std::optional<Eigen::Vector2d> position(int64_t id) const;
  const std::unordered_map<int64_t, Eigen::Vector2d>& positions() const { return positions_; }
  int landmarkCount() const { return static_cast<int>(landmarks_.size()); }
  /// How many times the layout was refitted (landmark set changes).
  int refits() const { return refits_; }

 private:
  struct Point {
    std::vector<double> toLandmarks;                     // distances, bits
    std::optional<eiha::core::ExperienceWindow> window;  // kept while landmarks may still be added
  };
  void refit();
  Eigen::Vector2d place(const std::vector<double>& toLandmarks) const;

  int maxLandmarks_;
  double spacing_;
  eiha::core::LandmarkWindows landmarks_;
  std::unordered_map<int64_t, Point> points_;
  std::unordered_map<int64_t, Eigen::Vector2d> positions_;
  std::optional<eiha::core::LandmarkMds> mds_;
  eiha::core::ProcrustesAlignment alignment_;
  int refits_ = 0;
};

}  // namespace eiha::app
