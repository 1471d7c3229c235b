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
  double threshold() const { return hits_.size() == k_ ? hits_.front().distance : maxDistance_; }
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

/// Candidates handed to the kernel at once (a multiple of every path's lane count).
constexpr size_t kBatch = 16;

}  // namespace

struct LinearScanSearch::RangeResult {
  std::vector<SearchHit> hits;
  uint64_t candidates = 0;
  uint64_t pruned = 0;
};

LinearScanSearch::LinearScanSearch(LinearScanOptions options) : options_(options) {
  if (options_.threads < 1) throw std::invalid_argument("a search needs at least one thread");
  if (!kernel::unsupportedReason(options_.path).empty())
    throw std::invalid_argument(std::string("kernel path ") + kernel::pathName(options_.path) + ": " +
                                kernel::unsupportedReason(options_.path));
}

void LinearScanSearch::insert(const Experience* experience) {
  const ExperienceWindow& w = experience->window;
  if (slots_.empty() && arena_.empty()) {
    variables_ = w.variables();
    horizon_ = w.horizon();
  }
  if (w.variables() != variables_ || w.horizon() != horizon_)
    throw std::invalid_argument("experience windows differ in shape");
  if (packed_ && (horizon_ > kernel::kMaxPackedHorizon || !w.hasMasks())) {
    packed_ = false;
    arena_.clear();
    liveWords_ = 0;
  }
  Slot slot{experience, experience->id, arena_.size(), 0};
  if (packed_) {
    kernel::record::append(w, arena_);
    slot.words = arena_.size() - slot.offset;
    liveWords_ += slot.words;
  }
  slotOf_[slot.id] = slots_.size();
  slots_.push_back(slot);
}

void LinearScanSearch::remove(ExperienceId id) {
  auto it = slotOf_.find(id);
  if (it == slotOf_.end()) return;
  const size_t index = it->second;
  slotOf_.erase(it);
  liveWords_ -= slots_[index].words;
  if (index + 1 != slots_.size()) {
    slots_[index] = slots_.back();
    slotOf_[slots_[index].id] = index;
  }
  slots_.pop_back();
  if (arena_.size() > 1024 && liveWords_ * 2 < arena_.size()) compact();
}

void LinearScanSearch::compact() {
  std::vector<uint32_t> packed;
  packed.reserve(liveWords_);
  for (Slot& slot : slots_) {
    const size_t offset = packed.size();
    packed.insert(packed.end(), arena_.begin() + static_cast<std::ptrdiff_t>(slot.offset),
                  arena_.begin() + static_cast<std::ptrdiff_t>(slot.offset + slot.words));
    slot.offset = offset;
  }
  arena_.swap(packed);
}

double LinearScanSearch::packedBytesPerExperience() const {
  return slots_.empty() ? 0.0 : 4.0 * static_cast<double>(liveWords_) / static_cast<double>(slots_.size());
}

LinearScanSearch::RangeResult LinearScanSearch::scan(const kernel::ExpandedQuery& query, ExperienceId queryId,
                                                     size_t begin, size_t end, size_t k, double maxDistance,
                                                     const std::function<bool(const Experience&)>& accept) const {
  RangeResult result;
  BestHits best(k, maxDistance);
  const kernel::Path path = options_.path;
  // The lower bound in units of the quantised gap (see the class comment).
  const double n = static_cast<double>(variables_);
  const double gapPerBit = kernel::quantisationScale(horizon_) * n * static_cast<double>(horizon_);
  std::vector<double> scratch(16 * variables_ + 16);
  const uint32_t* records[kBatch];
  const Experience* batch[kBatch];
  double distances[kBatch];
  size_t queued = 0;
  auto flush = [&] {
    kernel::distances(path, query, records, queued, distances, scratch.data());
    for (size_t i = 0; i < queued; ++i) best.offer({batch[i], distances[i]});
    queued = 0;
  };
  for (size_t s = begin; s < end; ++s) {
    const Slot& slot = slots_[s];
    if (slot.id == queryId) continue;
    ++result.candidates;
    const uint32_t* rec = arena_.data() + slot.offset;
    if (options_.lowerBound) {
      const double gap = static_cast<double>(kernel::quantisedMarginalGap(path, query, rec));
      if (gap - n > (best.threshold() + 1e-9) * gapPerBit) {
        ++result.pruned;
        continue;
      }
    }
    if (accept && !accept(*slot.experience)) continue;
    records[queued] = rec;
    batch[queued++] = slot.experience;
    if (queued == kBatch) flush();
  }
  if (queued) flush();
  result.hits = std::move(best.hits());
  return result;
}

std::vector<SearchHit> LinearScanSearch::nearestUnpacked(const Experience& query, size_t k, double maxDistance,
                                                         const std::function<bool(const Experience&)>& accept) const {
  std::vector<SearchHit> hits;
  for (const Slot& slot : slots_) {
    const Experience* e = slot.experience;
    if (e->id == query.id || (accept && !accept(*e))) continue;
    const double d = InformationDistance::distance(query.window, e->window);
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
  if (!packed_) return nearestUnpacked(query, k, maxDistance, accept);

  const kernel::ExpandedQuery expanded(query.window);
  const size_t threads = std::min<size_t>(static_cast<size_t>(options_.threads),
                                          std::max<size_t>(1, slots_.size() / LinearScanOptions::kMinPerThread));
  std::vector<RangeResult> parts(threads);
  std::vector<std::thread> helpers;
  const size_t per = (slots_.size() + threads - 1) / threads;
  for (size_t t = 1; t < threads; ++t) {
    const size_t begin = std::min(slots_.size(), t * per), end = std::min(slots_.size(), (t + 1) * per);
    helpers.emplace_back([&, t, begin, end] { parts[t] = scan(expanded, query.id, begin, end, k, maxDistance, accept); });
  }
  parts[0] = scan(expanded, query.id, 0, std::min(slots_.size(), per), k, maxDistance, accept);
  for (std::thread& helper : helpers) helper.join();

  std::vector<SearchHit> hits;
  for (RangeResult& part : parts) {
    hits.insert(hits.end(), part.hits.begin(), part.hits.end());
    statistics_.candidates += part.candidates;
    statistics_.pruned += part.pruned;
  }
  sortAndCut(hits, k);
  return hits;
}

}  // namespace eiha::core
