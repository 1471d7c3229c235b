#include "app/workbench/experience_projector.h"

#include <algorithm>
#include <limits>

#include "core/information_distance.h"

namespace eiha::app {

ExperienceProjector::ExperienceProjector(int maxLandmarks, double landmarkSpacing_bits)
    : maxLandmarks_(std::max(3, maxLandmarks)), spacing_(landmarkSpacing_bits) {}

void ExperienceProjector::add(int64_t id, const eiha::core::ExperienceWindow& window) {
  Point point;
  point.toLandmarks.reserve(static_cast<size_t>(maxLandmarks_));
  double nearest = std::numeric_limits<double>::infinity();
  if (landmarks_.size() > 0) {
    const Eigen::VectorXd d = landmarks_.distancesFrom(window);
    point.toLandmarks.assign(d.data(), d.data() + d.size());
    nearest = d.minCoeff();
  }
  const bool full = static_cast<int>(landmarks_.size()) >= maxLandmarks_;
  if (!full) point.window = window;
  const bool becomesLandmark = !full && nearest > spacing_;
  points_[id] = std::move(point);
  if (becomesLandmark) {
    landmarks_.add(window);
    for (auto& [otherId, other] : points_)
      other.toLandmarks.push_back(otherId == id || !other.window
                                      ? (otherId == id ? 0.0 : std::numeric_limits<double>::quiet_NaN())
                                      : eiha::core::InformationDistance::distance(*other.window, window));
    if (static_cast<int>(landmarks_.size()) >= maxLandmarks_)
      for (auto& entry : points_) entry.second.window.reset();
    refit();
  } else {
    positions_[id] = place(points_[id].toLandmarks);
  }
}

void ExperienceProjector::remove(int64_t id) {
  points_.erase(id);
  positions_.erase(id);
}

std::optional<Eigen::Vector2d> ExperienceProjector::position(int64_t id) const {
  auto it = positions_.find(id);
  if (it == positions_.end()) return std::nullopt;
  return it->second;
}

Eigen::Vector2d ExperienceProjector::place(const std::vector<double>& toLandmarks) const {
  if (!mds_) return Eigen::Vector2d::Zero();
  Eigen::VectorXd d(static_cast<Eigen::Index>(mds_->landmarkCount()));
  for (Eigen::Index i = 0; i < d.size(); ++i) d(i) = toLandmarks[static_cast<size_t>(i)];
  const Eigen::VectorXd raw = mds_->project(d);
  return alignment_.apply(Eigen::Vector2d(raw(0), raw.size() > 1 ? raw(1) : 0.0));
}

void ExperienceProjector::refit() {
  auto fitted = eiha::core::LandmarkMds::fit(landmarks_.distanceMatrix(), 2);
  if (!fitted) return;
  ++refits_;
  mds_ = std::move(fitted);
  alignment_ = {};
  // New raw positions, then the alignment that maps them onto the previous layout.
  std::vector<int64_t> common;
  std::unordered_map<int64_t, Eigen::Vector2d> raw;
  for (const auto& [id, point] : points_) {
    if (std::any_of(point.toLandmarks.begin(), point.toLandmarks.end(), [](double d) { return d != d; })) continue;
    raw[id] = place(point.toLandmarks);
    if (positions_.count(id)) common.push_back(id);
  }
  std::sort(common.begin(), common.end());
  if (!common.empty()) {
    Eigen::MatrixXd from(static_cast<Eigen::Index>(common.size()), 2), to(from.rows(), 2);
    for (size_t i = 0; i < common.size(); ++i) {
      from.row(static_cast<Eigen::Index>(i)) = raw[common[i]].transpose();
      to.row(static_cast<Eigen::Index>(i)) = positions_[common[i]].transpose();
    }
    alignment_ = eiha::core::alignProcrustes(from, to);
  }
  positions_.clear();
  for (const auto& [id, p] : raw) positions_[id] = alignment_.apply(p);
}

}  // namespace eiha::app
