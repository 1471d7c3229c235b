#include <gtest/gtest.h>

#include <random>

#include "core/information_distance.h"
#include "core/neighbour_search.h"

using namespace eiha::core;

namespace {
std::unique_ptr<Experience> randomExperience(std::mt19937& rng, ExperienceId id, size_t vars, size_t h) {
  std::vector<uint8_t> bins(vars * h);
  for (auto& b : bins) b = static_cast<uint8_t>(rng() % 4);
  auto e = std::make_unique<Experience>();
  e->id = id;
  e->window = ExperienceWindow(vars, h, bins);
  return e;
}
}  // namespace

// The linear scan returns the k nearest below the radius, ordered by (distance, id), as a
// full sort of the reference distances does.
TEST(LinearScanSearch, KNearestBelowRadiusInOrder) {
  std::mt19937 rng(3);
  std::vector<std::unique_ptr<Experience>> pool;
  LinearScanSearch search;
  for (ExperienceId id = 1; id <= 200; ++id) {
    pool.push_back(randomExperience(rng, id, 12, 20));
    search.insert(pool.back().get());
  }
  const Experience& query = *pool[17];
  std::vector<std::pair<double, ExperienceId>> all;
  for (const auto& e : pool)
    if (e->id != query.id) all.push_back({InformationDistance::distance(query.window, e->window), e->id});
  std::sort(all.begin(), all.end());
  const double radius = all[10].first + 1e-9;  // about 11 within the radius
  const auto hits = search.nearest(query, 6, radius, nullptr);
  ASSERT_EQ(hits.size(), 6u);
  for (size_t i = 0; i < hits.size(); ++i) {
    EXPECT_EQ(hits[i].experience->id, all[i].second);
    EXPECT_DOUBLE_EQ(hits[i].distance, all[i].first);
  }
  // A filter restricts the candidates; removal takes an experience out.
  const auto even = search.nearest(query, 100, 1e9, [](const Experience& e) { return e.id % 2 == 0; });
  EXPECT_EQ(even.size(), 99u);  // ids 2, 4, ..., 200 without the query itself (id 18)
  search.remove(all[0].second);
  EXPECT_EQ(search.size(), 199u);
  EXPECT_EQ(search.nearest(query, 1, 1e9, nullptr).front().experience->id, all[1].second);
}
