#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace eiha::core {

/// An array that grows at the back in chunks of 2^ChunkShift elements, each allocated once
/// and never moved: appending never copies the stored elements (a doubling vector copies
/// all of them when it crosses its capacity), and element addresses stay put. Elements
/// i..i+n-1 are contiguous when they lie in one chunk (n a divisor of the chunk size and i a
/// multiple of n). At most one empty chunk is kept past the last element. T must be
/// trivially copyable (elements past size() are left as they are).
template <class T, unsigned ChunkShift = 12>
class ChunkedArray {
 public:
  static constexpr size_t kChunkSize = size_t{1} << ChunkShift;

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](size_t i) { return chunks_[i >> ChunkShift][i & (kChunkSize - 1)]; }
  const T& operator[](size_t i) const { return chunks_[i >> ChunkShift][i & (kChunkSize - 1)]; }
  T& back() { return (*this)[size_ - 1]; }
  void push_back(const T& value) {
    if ((size_ >> ChunkShift) == chunks_.size()) chunks_.emplace_back(new T[kChunkSize]);
    (*this)[size_++] = value;
  }
  void pop_back() {
    --size_;
    const size_t used = (size_ + kChunkSize - 1) >> ChunkShift;
    while (chunks_.size() > used + 1) chunks_.pop_back();
  }
 private:
  std::vector<std::unique_ptr<T[]>> chunks_;
  size_t size_ = 0;
};

}  // namespace eiha::core
