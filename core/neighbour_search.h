#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "core/chunked_array.h"
#include "core/distance_kernel.h"
#include "core/experience.h"
#include "core/node_arena.h"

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

/// How LinearScanSearch scans.
struct LinearScanOptions {
  /// Threads per query (the calling one included). Spaces smaller than
  /// kMinPerThread experiences per thread are scanned by the calling thread alone.
  int threads = 1;
  static constexpr size_t kMinPerThread = 4096;
  /// Skip candidates whose marginal-entropy lower bound exceeds the current k-th distance.
  bool lowerBound = true;
  /// The kernel's instruction-set path (the CPU's fastest by default).
  kernel::Path path = kernel::selectedPath();
  /// Blocks per chunk of the packed storage (see kernel::WindowBlocks; tests use small ones).
  size_t chunkBlocks = kernel::kChunkBlocks;
};

/// Counters of the candidates LinearScanSearch looked at (since construction).
struct SearchStatistics {
  uint64_t queries = 0;
  uint64_t candidates = 0;     ///< stored experiences compared with a query (the query itself excluded)
  uint64_t pruned = 0;         ///< of those, ruled out by the lower bound
  uint64_t blocks = 0;         ///< blocks of kernel::kLanes stored windows looked at
  uint64_t blocksSkipped = 0;  ///< of those, skipped without computing distances (no lane left)
  double prunedFraction() const {
    return candidates ? static_cast<double>(pruned) / static_cast<double>(candidates) : 0.0;
  }
};

/// Exact search comparing the query with every stored experience, over the packed
/// bit-plane windows (kernel::WindowBlocks: 9 bytes per variable plus 4, 967 bytes at 107
/// variables and h = 20) with the bit-sliced kernel, whose distances are those of
/// InformationDistance bit for bit. Inserting an experience whose window is held unpacked
/// moves the window into the packed storage (its only copy from then on, see StoredWindow);
/// removing it hands the window back unpacked. Blocks of kernel::kLanes windows are computed together;
/// a block none of whose windows survives the bound and the filter is skipped.
///
/// Lower bound. For one variable, with the plug-in entropies of the h samples,
///   d_k = H(X|Y) + H(Y|X) = 2 H(X,Y) - H(X) - H(Y) >= 2 max(H(X), H(Y)) - H(X) - H(Y) = |H(X) - H(Y)|
/// because a joint entropy is at least either marginal (H(X,Y) = H(X) + H(Y|X), H(Y|X) >= 0).
/// This holds for any joint distribution, so for the empirical one the engine uses, and
/// also in the branches where one side is constant (there d_k = H(other) exactly). With
/// H(X_k) = log2 h - S_k / h the bound on the distance, the mean of d_k, is
///   D >= (1 / (N h)) sum_k |S_X,k - S_Y,k|.
/// The S_k are stored as 8-bit q_k = round(S_k * scale), |S_k - q_k / scale| <= 1 / (2 scale),
/// so |S_X,k - S_Y,k| >= (|q_X,k - q_Y,k| - 1) / scale and
///   D >= (sum_k |q_X,k - q_Y,k| - N) / (scale N h).
/// A candidate is skipped when this exceeds the current k-th best distance (or the
/// radius) by more than 1e-9, far above the rounding of D (~1e-14): a skipped candidate
/// could never have been a hit, so the results are exactly the full scan's. With two
/// threads the k-th best distance is the smaller of the two threads' (shared as it
/// falls): k hits of either half closer than a candidate keep it out of the merged top k.
///
/// Windows above kernel::kMaxPackedHorizon samples are compared with
/// InformationDistance directly. With threads > 1 the filter `accept` is called from
/// two threads at once and must be safe for that. Not thread safe otherwise.
class LinearScanSearch final : public NeighbourSearch {
 public:
  explicit LinearScanSearch(LinearScanOptions options = {});

  void insert(const Experience* experience) override;
  void remove(ExperienceId id) override;
  size_t size() const override { return slots_.size(); }
  std::vector<SearchHit> nearest(const Experience& query, size_t k, double maxDistance,
                                 const std::function<bool(const Experience&)>& accept) const override;

  const SearchStatistics& statistics() const { return statistics_; }
  /// Bytes of packed window storage (live records) per stored experience.
  double packedBytesPerExperience() const;

 private:
  struct RangeResult;
  RangeResult scan(const kernel::ExpandedQuery& query, const std::vector<kernel::WindowBlocks::View>& chunks,
                   ExperienceId queryId,
                   size_t firstBlock, size_t endBlock, size_t k, double maxDistance,
                   const std::function<bool(const Experience&)>& accept, std::atomic<double>* sharedThreshold) const;
  std::vector<SearchHit> nearestUnpacked(const Experience& query, size_t k, double maxDistance,
                                         const std::function<bool(const Experience&)>& accept) const;

  LinearScanOptions options_;
  size_t variables_ = 0;
  size_t horizon_ = 0;
  // Per experience; containers that never copy their elements as they grow (a doubling
  // vector or a hash table's rehash would, all at once, in the step that crosses the size).
  ChunkedArray<const Experience*> slots_;  ///< slot i = window i of blocks_ (when packed)
  ChunkedArray<ExperienceId> ids_;         ///< slots_[i]->id, read without touching the experience
  using SlotIndexAllocator = ArenaAllocator<std::pair<const ExperienceId, size_t>>;
  std::unique_ptr<NodeArena> slotNodes_ = std::make_unique<NodeArena>();  // before slotOf_: outlives it
  std::map<ExperienceId, size_t, std::less<ExperienceId>, SlotIndexAllocator> slotOf_{
      SlotIndexAllocator(slotNodes_.get())};
  std::shared_ptr<kernel::WindowBlocks> blocks_;  ///< null when the windows are too long to pack
  mutable SearchStatistics statistics_;
};

}  // namespace eiha::core
