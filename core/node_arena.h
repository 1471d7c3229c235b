#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace eiha::core {

/// Memory for the nodes of one node-based container (a std::map through ArenaAllocator):
/// nodes of one size come from blocks of kBlockNodes, allocated once and never moved, and
/// freed nodes are reused first. So the nodes sit together instead of between the other
/// objects made at the same time (a walk over those touches fewer cache lines), growth
/// copies nothing, and no node pays malloc's header. Requests of another size go to
/// operator new. Not thread safe; must outlive the container.
class NodeArena {
 public:
  static constexpr size_t kBlockNodes = 4096;

  void* allocate(size_t bytes) {
    if (nodeBytes_ == 0) nodeBytes_ = roundUp(bytes);
    if (roundUp(bytes) != nodeBytes_) return ::operator new(bytes);
    if (free_) {
      FreeNode* node = free_;
      free_ = node->next;
      return node;
    }
    if (used_ == kBlockNodes || blocks_.empty()) {
      blocks_.emplace_back(new std::byte[nodeBytes_ * kBlockNodes]);
      used_ = 0;
    }
    return blocks_.back().get() + nodeBytes_ * used_++;
  }
  void deallocate(void* p, size_t bytes) {
    if (roundUp(bytes) != nodeBytes_) {
      ::operator delete(p);
      return;
    }
    free_ = new (p) FreeNode{free_};
  }

 private:
  struct FreeNode {
    FreeNode* next;
  };
  static size_t roundUp(size_t bytes) {
    constexpr size_t align = alignof(std::max_align_t);
    return (std::max(bytes, sizeof(FreeNode)) + align - 1) / align * align;
  }

  size_t nodeBytes_ = 0;
  size_t used_ = 0;  // nodes handed out of the last block
  std::vector<std::unique_ptr<std::byte[]>> blocks_;
  FreeNode* free_ = nullptr;
};

/// A standard allocator drawing from a NodeArena (copies, rebound ones too, share it).
template <class T>
struct ArenaAllocator {
  using value_type = T;
  NodeArena* arena;
  explicit ArenaAllocator(NodeArena* a) : arena(a) {}
  template <class U>
  ArenaAllocator(const ArenaAllocator<U>& other) : arena(other.arena) {}  // NOLINT(google-explicit-constructor)
  T* allocate(size_t n) { return static_cast<T*>(arena->allocate(n * sizeof(T))); }
  void deallocate(T* p, size_t n) { arena->deallocate(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const ArenaAllocator<U>& other) const {
    return arena == other.arena;
  }
};

}  // namespace eiha::core
