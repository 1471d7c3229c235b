#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/chunked_array.h"

using namespace eiha::core;

// Chunks of four elements: values read back across the chunk boundaries, an element's
// address stays where it was while the array grows past several chunks, a block of four
// starting at a multiple of four is contiguous, and popping back then pushing again works.
TEST(ChunkedArray, GrowsWithoutMovingElements) {
  ChunkedArray<int64_t, 2> a;
  EXPECT_EQ(a.kChunkSize, 4u);
  EXPECT_TRUE(a.empty());
  a.push_back(100);
  const int64_t* first = &a[0];
  for (int64_t v = 101; v < 123; ++v) a.push_back(v);  // 23 elements: six chunks
  ASSERT_EQ(a.size(), 23u);
  EXPECT_EQ(&a[0], first);
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], 100 + static_cast<int64_t>(i));
  const int64_t* block = &a[8];
  for (size_t l = 0; l < 4; ++l) EXPECT_EQ(block[l], 108 + static_cast<int64_t>(l));
  a[5] = -5;
  EXPECT_EQ(a[5], -5);
  EXPECT_EQ(a.back(), 122);
  while (a.size() > 3) a.pop_back();
  EXPECT_EQ(a.back(), 102);
  EXPECT_EQ(&a[0], first);
  for (int64_t v = 3; v < 10; ++v) a.push_back(v);
  ASSERT_EQ(a.size(), 10u);
  const std::vector<int64_t> expected = {100, 101, 102, 3, 4, 5, 6, 7, 8, 9};
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], expected[i]);
}
