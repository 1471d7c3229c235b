#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>
#include <set>

#include "core/node_arena.h"

using namespace eiha::core;

// A map whose nodes come from the arena holds what a plain map holds through insertions
// and erasures past several of the arena's blocks; erased nodes are reused, so refilling
// after erasures takes no new block.
TEST(NodeArena, MapNodesComeFromBlocksAndAreReused) {
  NodeArena arena;
  using Allocator = ArenaAllocator<std::pair<const int64_t, size_t>>;
  std::map<int64_t, size_t, std::less<int64_t>, Allocator> pooled{Allocator(&arena)};
  std::map<int64_t, size_t> plain;
  std::mt19937 rng(5);
  for (size_t i = 0; i < 3 * NodeArena::kBlockNodes; ++i) {
    const int64_t key = static_cast<int64_t>(rng() % 100000);
    pooled[key] = i;
    plain[key] = i;
  }
  std::set<const void*> nodes;
  for (auto& entry : pooled) nodes.insert(&entry);
  for (int64_t key = 0; key < 100000; key += 3) {
    pooled.erase(key);
    plain.erase(key);
  }
  const size_t erased = nodes.size() - pooled.size();
  for (size_t i = 0; i < erased; ++i) pooled[100000 + static_cast<int64_t>(i)] = i;
  for (size_t i = 0; i < erased; ++i) plain[100000 + static_cast<int64_t>(i)] = i;
  for (auto& entry : pooled) EXPECT_TRUE(nodes.count(&entry)) << "a node outside the reused ones";
  ASSERT_EQ(pooled.size(), plain.size());
  auto p = plain.begin();
  for (const auto& [key, value] : pooled) {
    ASSERT_EQ(key, p->first);
    ASSERT_EQ(value, p->second);
    ++p;
  }
}
