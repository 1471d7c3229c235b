#include "core/neighbour_search.h"

#include <algorithm>

#include "core/information_distance.h"

namespace eiha::core {

std::optional<ActionId> Experience::dominantAction() const {
  int best = -1;
  uint32_t bestCount = 0;
  for (int i = 0; i < kActionCount; ++i) {
    if (actionCounts[i] > bestCount) {
      best = i;
      bestCount = actionCounts[i];
    }
  }
  if (best < 0) return std::nullopt;
  return static_cast<ActionId>(best);
}

void LinearScanSearch::insert(const Experience* experience) { items_.push_back(experience); }

void LinearScanSearch::remove(ExperienceId id) {
  auto it = std::find_if(items_.begin(), items_.end(), [id](const Experience* e) { return e->id == id; });
  if (it != items_.end()) items_.erase(it);
}

std::vector<SearchHit> LinearScanSearch::nearest(const Experience& query, size_t k, double maxDistance,
                                                 const std::function<bool(const Experience&)>& accept) const {
  std::vector<SearchHit> hits;
  for (const Experience* e : items_) {
    if (e->id == query.id || (accept && !accept(*e))) continue;
    const double d = InformationDistance::distance(query.window, e->window);
    if (d < maxDistance) hits.push_back({e, d});
  }
  auto before = [](const SearchHit& a, const SearchHit& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.experience->id < b.experience->id);
  };
  if (hits.size() > k) {
    std::partial_sort(hits.begin(), hits.begin() + static_cast<std::ptrdiff_t>(k), hits.end(), before);
    hits.resize(k);
  } else {
    std::sort(hits.begin(), hits.end(), before);
  }
  return hits;
}

}  // namespace eiha::core
