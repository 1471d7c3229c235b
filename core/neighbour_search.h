#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "core/experience.h"

namespace eiha::core {

/// One search result: an experience and its distance to the query.
struct SearchHit {
  const Experience* experience = nullptr;
  double distance = 0.0;
};

/// Finds the experiences nearest to a query. Implementations must return the
/// same hits as LinearScanSearch: the k nearest with distance < maxDistance
/// among those accepted by the filter, ordered by (distance, id).
class NeighbourSearch {
 public:
  virtual ~NeighbourSearch() = default;
  virtual void insert(const Experience* experience) = 0;
  virtual void remove(ExperienceId id) = 0;
  virtual size_t size() const = 0;
  virtual std::vector<SearchHit> nearest(const Experience& query, size_t k, double maxDistance,
                                         const std::function<bool(const Experience&)>& accept) const = 0;
};

/// Exact search comparing the query with every stored experience.
class LinearScanSearch final : public NeighbourSearch {
 public:
  void insert(const Experience* experience) override;
  void remove(ExperienceId id) override;
  size_t size() const override { return items_.size(); }
  std::vector<SearchHit> nearest(const Experience& query, size_t k, double maxDistance,
                                 const std::function<bool(const Experience&)>& accept) const override;

 private:
  std::vector<const Experience*> items_;  // in insertion (= id) order
};

}  // namespace eiha::core
