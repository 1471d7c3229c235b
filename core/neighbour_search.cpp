#include "core/neighbour_search.h"

#include <algorithm>
#include <stdexcept>
#include <thread>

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

namespace {

/// Result order: (distance, id).
bool before(const SearchHit& a, const SearchHit& b) {
  return a.distance < b.distance || (a.distance == b.distance && a.experience->id < b.experience->id);
}

/// The k best hits seen so far (a max-heap on `before`: the worst kept hit on top).
class BestHits {
 public:
  BestHits(size_t k, double maxDistance) : k_(k), maxDistance_(maxDistance) { hits_.reserve(k + 1); }
  /// Hits must be closer than this (the radius, or the k-th best once k are kept).
  double threshold() const { return full() ? hits_.front().distance : maxDistance_; }
  bool full() const { return hits_.size() == k_; }
  void offer(const SearchHit& hit) {
    if (!(hit.distance < maxDistance_)) return;
    if (hits_.size() < k_) {
      hits_.push_back(hit);
      std::push_heap(hits_.begin(), hits_.end(), before);
    } else if (before(hit, hits_.front())) {
      std::pop_heap(hits_.begin(), hits_.end(), before);
      hits_.back() = hit;
      std::push_heap(hits_.begin(), hits_.end(), before);
    }
  }
  std::vector<SearchHit>& hits() { return hits_; }

 private:
  size_t k_;
  double maxDistance_;
  std::vector<SearchHit> hits_;
};

void sortAndCut(std::vector<SearchHit>& hits, size_t k) {
  if (hits.size() > k) {
    std::partial_sort(hits.begin(), hits.begin() + static_cast<std::ptrdiff_t>(k), hits.end(), before);
    hits.resize(k);
  } else {
    std::sort(hits.begin(), hits.end(), before);
  }
}

}  // namespace

struct LinearScanSearch::RangeResult {
  std::vector<SearchHit> hits;
  uint64_t candidates = 0, pruned = 0, blocks = 0, blocksSkipped = 0;
};

LinearScanSearch::LinearScanSearch(LinearScanOptions options) : options_(options) {
  if (options_.threads < 1) throw std::invalid_argument("a search needs at least one thread");
  if (options_.chunkBlocks < 1) throw std::invalid_argument("a chunk of packed windows needs at least one block");
  if (!kernel::unsupportedReason(options_.path).empty())
    throw std::invalid_argument(std::string("kernel path ") + kernel::pathName(options_.path) + ": " +
                                kernel::unsupportedReason(options_.path));
}

void LinearScanSearch::insert(const Experience* experience) {
  const StoredWindow& w = experience->window;
  if (slots_.empty()) {
    variables_ = w.variables();
    horizon_ = w.horizon();
    blocks_.reset();
    if (horizon_ >= 1 && horizon_ <= kernel::kMaxPackedHorizon)
      blocks_ = std::make_shared<kernel::WindowBlocks>(variables_, horizon_, options_.chunkBlocks);
  }
  if (w.variables() != variables_ || w.horizon() != horizon_)
    throw std::invalid_argument("experience windows differ in shape");
  if (blocks_) {
    if (w.held_) {
      // The packed record becomes the window's only copy.
      blocks_->append(*w.held_);
      w.held_.reset();
      w.store_ = blocks_;
      w.slot_ = slots_.size();
    } else if (w.store_) {
      blocks_->appendFrom(*w.store_, w.slot_);  // packed in another search: copied, left there
    } else {
      throw std::invalid_argument("an experience without a window cannot be searched");
    }
  }
  slotOf_[experience->id] = slots_.size();
  slots_.push_back(experience);
  ids_.push_back(experience->id);
}

void LinearScanSearch::remove(ExperienceId id) {
  auto it = slotOf_.find(id);
  if (it == slotOf_.end()) return;
  const size_t index = it->second;
  slotOf_.erase(it);
  auto ownsRecord = [&](const StoredWindow& w, size_t slot) { return w.store_ == blocks_ && w.slot_ == slot; };
  if (blocks_) {
    const StoredWindow& removed = slots_[index]->window;
    if (ownsRecord(removed, index)) {
      removed.held_ = std::make_unique<ExperienceWindow>(blocks_->window(index));
      removed.store_.reset();
    }
    const StoredWindow& moved = slots_.back()->window;
    blocks_->moveLastTo(index);
    if (index + 1 != slots_.size() && ownsRecord(moved, slots_.size() - 1)) moved.slot_ = index;
  }
  if (index + 1 != slots_.size()) {
    slots_[index] = slots_.back();
    ids_[index] = ids_.back();
    slotOf_[ids_[index]] = index;
  }
  slots_.pop_back();
  ids_.pop_back();
}

double LinearScanSearch::packedBytesPerExperience() const { return blocks_ ? blocks_->bytesPerWindow() : 0.0; }

LinearScanSearch::RangeResult LinearScanSearch::scan(const kernel::ExpandedQuery& query,
                                                     const std::vector<kernel::WindowBlocks::View>& chunks,
                                                     ExperienceId queryId,
                                                     size_t firstBlock, size_t endBlock, size_t k, double maxDistance,
                                                     const std::function<bool(const Experience&)>& accept,
                                                     std::atomic<double>* sharedThreshold) const {
  constexpr size_t kLanes = kernel::kLanes;
  RangeResult result;
  BestHits best(k, maxDistance);
  // The lower bound in units of the quantised gap (see the class comment).
  const double n = static_cast<double>(variables_);
  const double gapPerBit = kernel::quantisationScale(horizon_) * n * static_cast<double>(horizon_);
  std::vector<double> scratch(2 * kLanes * variables_ + 1);
  uint32_t gaps[kLanes];
  double distances[kLanes];
  const size_t chunkBlocks = blocks_->chunkBlocks();
  static_assert(decltype(ids_)::kChunkSize % kLanes == 0, "a block's ids lie in one chunk of ids_");
  // Block b is block inChunk of chunk `chunk`.
  size_t chunk = firstBlock / chunkBlocks, inChunk = firstBlock % chunkBlocks;
  for (size_t b = firstBlock; b < endBlock; ++b, ++inChunk) {
    if (inChunk == chunkBlocks) {
      ++chunk;
      inChunk = 0;
    }
    ++result.blocks;
    const kernel::WindowBlocks::View& stored = chunks[chunk];
    const ExperienceId* ids = &ids_[b * kLanes];
    const Experience* const* slots = &slots_[b * kLanes];
    const size_t lanes = std::min(kLanes, slots_.size() - b * kLanes);
    if (options_.lowerBound) kernel::blockMarginalGaps(query, stored, inChunk, gaps);
    double threshold = best.threshold();
    if (sharedThreshold) threshold = std::min(threshold, sharedThreshold->load(std::memory_order_relaxed));
    const double limit = (threshold + 1e-9) * gapPerBit;
    unsigned live = 0;  // bit l: lane l is a candidate still in the running
    for (size_t l = 0; l < lanes; ++l) {
      if (ids[l] == queryId) continue;
      ++result.candidates;
      if (options_.lowerBound && static_cast<double>(gaps[l]) - n > limit) {
        ++result.pruned;
        continue;
      }
      if (accept && !accept(*slots[l])) continue;
      live |= 1u << l;
    }
    if (!live) {
      ++result.blocksSkipped;
      continue;
    }
    kernel::blockDistances(options_.path, query, stored, inChunk, distances, scratch.data());
    for (size_t l = 0; l < lanes; ++l)
      if (live & (1u << l)) best.offer({slots[l], distances[l]});
    if (sharedThreshold && best.full()) {
      const double own = best.threshold();
      double seen = sharedThreshold->load(std::memory_order_relaxed);
      while (own < seen && !sharedThreshold->compare_exchange_weak(seen, own, std::memory_order_relaxed)) {
      }
    }
  }
  result.hits = std::move(best.hits());
  return result;
}

std::vector<SearchHit> LinearScanSearch::nearestUnpacked(const Experience& query, size_t k, double maxDistance,
                                                         const std::function<bool(const Experience&)>& accept) const {
  // Windows too long to pack are held unpacked.
  const ExperienceWindow q = query.window.unpacked();
  std::vector<SearchHit> hits;
  for (size_t i = 0; i < slots_.size(); ++i) {
    const Experience* e = slots_[i];
    if (e->id == query.id || (accept && !accept(*e))) continue;
    const ExperienceWindow* held = e->window.held();
    const double d = held ? InformationDistance::distance(q, *held) : InformationDistance::distance(q, e->window);
    if (d < maxDistance) hits.push_back({e, d});
  }
  sortAndCut(hits, k);
  return hits;
}

std::vector<SearchHit> LinearScanSearch::nearest(const Experience& query, size_t k, double maxDistance,
                                                 const std::function<bool(const Experience&)>& accept) const {
  ++statistics_.queries;
  if (slots_.empty() || k == 0) return {};
  if (query.window.variables() != variables_ || query.window.horizon() != horizon_)
    throw std::invalid_argument("experience windows differ in shape");
  if (!blocks_) return nearestUnpacked(query, k, maxDistance, accept);

  const kernel::ExpandedQuery expanded = query.window.expanded();
  std::vector<kernel::WindowBlocks::View> stored(blocks_->chunks());
  for (size_t c = 0; c < stored.size(); ++c) stored[c] = blocks_->view(c);
  const size_t blocks = blocks_->blocks();
  const size_t threads = std::min<size_t>(static_cast<size_t>(options_.threads),
                                          std::max<size_t>(1, slots_.size() / LinearScanOptions::kMinPerThread));
  std::vector<RangeResult> parts(threads);
  std::atomic<double> shared(maxDistance);
  std::atomic<double>* sharedThreshold = threads > 1 ? &shared : nullptr;
  std::vector<std::thread> helpers;
  const size_t per = (blocks + threads - 1) / threads;
  for (size_t t = 1; t < threads; ++t) {
    const size_t begin = std::min(blocks, t * per), end = std::min(blocks, (t + 1) * per);
    helpers.emplace_back([&, t, begin, end] {
      parts[t] = scan(expanded, stored, query.id, begin, end, k, maxDistance, accept, sharedThreshold);
    });
  }
  parts[0] = scan(expanded, stored, query.id, 0, std::min(blocks, per), k, maxDistance, accept, sharedThreshold);
  for (std::thread& helper : helpers) helper.join();

  std::vector<SearchHit> hits;
  for (RangeResult& part : parts) {
    hits.insert(hits.end(), part.hits.begin(), part.hits.end());
    statistics_.candidates += part.candidates;
    statistics_.pruned += part.pruned;
    statistics_.blocks += part.blocks;
    statistics_.blocksSkipped += part.blocksSkipped;
  }
  sortAndCut(hits, k);
  return hits;
}

}  // namespace eiha::core
