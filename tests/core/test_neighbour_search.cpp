#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <random>
#include <set>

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

namespace {

/// The windows of clusteredPool's experiences as made, kept apart from the experiences
/// (whose windows the search packs), for the expected results.
std::map<const Experience*, ExperienceWindow>& originals() {
  static std::map<const Experience*, ExperienceWindow> windows;
  return windows;
}
const ExperienceWindow& originalWindow(const Experience& e) { return originals().at(&e); }

/// Experiences around a few prototypes (each variable of a prototype re-drawn with
/// probability `noise`), so that near and far candidates both occur and the bound prunes.
std::vector<std::unique_ptr<Experience>> clusteredPool(std::mt19937& rng, size_t count, size_t vars, size_t h,
                                                       double noise) {
  originals().clear();  // one pool at a time
  std::vector<std::vector<uint8_t>> prototypes;
  for (int p = 0; p < 5; ++p) {
    std::vector<uint8_t> bins(vars * h);
    for (size_t k = 0; k < vars; ++k) {
      const unsigned spread = 1 + rng() % 4;
      const unsigned base = rng() % 8;
      for (size_t j = 0; j < h; ++j) bins[k * h + j] = static_cast<uint8_t>((base + rng() % spread) % 8);
    }
    prototypes.push_back(bins);
  }
  std::vector<std::unique_ptr<Experience>> pool;
  std::bernoulli_distribution redraw(noise);
  for (size_t i = 0; i < count; ++i) {
    std::vector<uint8_t> bins = prototypes[rng() % prototypes.size()];
    for (size_t k = 0; k < vars; ++k)
      if (redraw(rng))
        for (size_t j = 0; j < h; ++j) bins[k * h + j] = static_cast<uint8_t>(rng() % 8);
    auto e = std::make_unique<Experience>();
    e->id = static_cast<ExperienceId>(i + 1);
    e->createdStep = static_cast<int64_t>(i);
    e->window = ExperienceWindow(vars, h, bins);
    originals()[e.get()] = *e->window.held();
    pool.push_back(std::move(e));
  }
  return pool;
}

/// The expected hits worked out independently: every distance, fully sorted by (distance, id).
std::vector<std::pair<double, ExperienceId>> fullSort(const std::vector<std::unique_ptr<Experience>>& pool,
                                                      const Experience& query, size_t k, double radius,
                                                      const std::function<bool(const Experience&)>& accept,
                                                      const std::set<ExperienceId>& removed) {
  std::vector<std::pair<double, ExperienceId>> all;
  for (const auto& e : pool) {
    if (e->id == query.id || removed.count(e->id) || (accept && !accept(*e))) continue;
    const double d = InformationDistance::distance(originalWindow(query), originalWindow(*e));
    if (d < radius) all.push_back({d, e->id});
  }
  std::sort(all.begin(), all.end());
  if (all.size() > k) all.resize(k);
  return all;
}

struct ScanCase {
  kernel::Path path;
  int threads;
  bool lowerBound;
};

class PackedScan : public ::testing::TestWithParam<ScanCase> {
 protected:
  void SetUp() override {
    const std::string reason = kernel::unsupportedReason(GetParam().path);
    if (!reason.empty()) {
      std::cout << "skipping the " << kernel::pathName(GetParam().path) << " path: " << reason << "\n";
      GTEST_SKIP() << reason;
    }
  }
};

}  // namespace

// The packed scan (every path, one or two threads, with and without the bound) returns the
// full sort's hits with bit-identical distances, for several k, radii and filters, and
// after removals that compact the packed storage. 9 000 experiences: two threads engage.
TEST_P(PackedScan, ReturnsTheFullSortsHits) {
  std::mt19937 rng(41);
  auto pool = clusteredPool(rng, 9000, 16, 20, 0.15);
  LinearScanSearch search({GetParam().threads, GetParam().lowerBound, GetParam().path});
  for (const auto& e : pool) search.insert(e.get());
  std::set<ExperienceId> removed;
  auto settledBefore = [](int64_t step) { return [step](const Experience& e) { return e.createdStep < step; }; };
  for (int round = 0; round < 2; ++round) {
    for (size_t q : {17u, 4500u, 8999u}) {
      const Experience& query = *pool[q];
      for (size_t k : {1u, 6u, 100u}) {
        for (double radius : {0.3, 3.0, 1e9}) {
          for (bool filtered : {false, true}) {
            const std::function<bool(const Experience&)> accept =
                filtered ? std::function<bool(const Experience&)>(settledBefore(6000)) : nullptr;
            const auto expected = fullSort(pool, query, k, radius, accept, removed);
            const auto hits = search.nearest(query, k, radius, accept);
            ASSERT_EQ(hits.size(), expected.size()) << "query " << q << " k " << k << " radius " << radius;
            for (size_t i = 0; i < hits.size(); ++i) {
              ASSERT_EQ(hits[i].experience->id, expected[i].second);
              ASSERT_EQ(hits[i].distance, expected[i].first);
            }
          }
        }
      }
    }
    // Remove two thirds (odd ids and every third even one): the storage compacts.
    for (const auto& e : pool)
      if ((e->id % 2 == 1 || e->id % 3 == 0) && e->id != 1 && e->id != 18 && e->id != 4501 && e->id != 9000) {
        search.remove(e->id);
        removed.insert(e->id);
      }
    EXPECT_EQ(search.size(), pool.size() - removed.size());
  }
  if (GetParam().lowerBound) {
    EXPECT_GT(search.statistics().pruned, 0u);
    EXPECT_GT(search.statistics().blocksSkipped, 0u);
  } else {
    EXPECT_EQ(search.statistics().pruned, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Search, PackedScan,
    ::testing::Values(ScanCase{kernel::Path::Portable, 1, true}, ScanCase{kernel::Path::Portable, 2, false},
                      ScanCase{kernel::Path::Popcnt, 2, true}, ScanCase{kernel::Path::Avx2, 2, true},
                      ScanCase{kernel::Path::Avx512, 1, true}, ScanCase{kernel::Path::Avx512, 2, true},
                      ScanCase{kernel::Path::Avx512, 1, false}),
    [](const ::testing::TestParamInfo<ScanCase>& info) {
      std::string name = kernel::pathName(info.param.path);
      for (char& c : name)
        if (c == '-') c = '_';
      return name + "_threads" + std::to_string(info.param.threads) + (info.param.lowerBound ? "_bound" : "_nobound");
    });

// 107 variables, h = 20: the packed storage is one 64-bit word of label planes and bins
// present and one byte of quantised marginal per variable, 107 * 9 = 963 bytes, with 2 bins
// per variable as here, and the window's 4-byte offset into the (empty) overflow lists.
TEST(LinearScanSearch, PackedStorageIsCountedPerExperience) {
  std::vector<uint8_t> bins(107 * 20);
  for (size_t i = 0; i < bins.size(); ++i) bins[i] = static_cast<uint8_t>(i % 2);
  Experience e;
  e.id = 1;
  e.window = ExperienceWindow(107, 20, bins);
  LinearScanSearch search;
  search.insert(&e);
  EXPECT_DOUBLE_EQ(search.packedBytesPerExperience(), 967.0);
  EXPECT_TRUE(e.window.isPacked());
  EXPECT_EQ(e.window.held(), nullptr);
}

// Inserting moves an experience's window into the packed storage (its only copy); it reads
// the same bins and distances from there, also after removals move records, and removal
// hands it back unpacked. A second search copies the record and leaves the window where it is.
TEST(LinearScanSearch, WindowsLiveInThePackedStorageWhileStored) {
  std::mt19937 rng(53);
  std::vector<std::unique_ptr<Experience>> pool;
  std::vector<ExperienceWindow> originals;
  LinearScanSearch search;
  for (ExperienceId id = 1; id <= 20; ++id) {
    pool.push_back(randomExperience(rng, id, 12, 20));
    originals.push_back(*pool.back()->window.held());
    search.insert(pool.back().get());
    ASSERT_TRUE(pool.back()->window.isPacked());
  }
  LinearScanSearch second;
  for (const auto& e : pool) second.insert(e.get());
  search.remove(3);
  search.remove(20);
  search.remove(1);
  second.remove(5);
  for (size_t i = 0; i < pool.size(); ++i) {
    const StoredWindow& w = pool[i]->window;
    const bool removed = pool[i]->id == 3 || pool[i]->id == 20 || pool[i]->id == 1;
    EXPECT_EQ(w.isPacked(), !removed) << "experience " << pool[i]->id;
    EXPECT_EQ(w.held() != nullptr, removed);
    EXPECT_EQ(w.unpacked().bins(), originals[i].bins());
    EXPECT_EQ(w.at(4, 7), originals[i].at(4, 7));
    EXPECT_EQ(InformationDistance::distance(w, originals[0]),
              InformationDistance::distance(originals[i], originals[0]));
  }
  const auto hits = search.nearest(*pool[9], 3, 1e9, nullptr);
  const auto again =
      second.nearest(*pool[9], 3, 1e9, [](const Experience& e) { return e.id != 3 && e.id != 20 && e.id != 1; });
  ASSERT_EQ(hits.size(), 3u);
  for (size_t i = 0; i < hits.size(); ++i) {
    EXPECT_EQ(hits[i].experience->id, again[i].experience->id);
    EXPECT_EQ(hits[i].distance, InformationDistance::distance(originals[9], originals[hits[i].experience->id - 1]));
  }
  Experience copy = *pool[9];
  EXPECT_FALSE(copy.window.isPacked());
  EXPECT_EQ(copy.window.held()->bins(), originals[9].bins());
  // The packed storage outlives its search while a window is held there.
  auto lone = randomExperience(rng, 99, 12, 20);
  const ExperienceWindow loneOriginal = *lone->window.held();
  {
    LinearScanSearch temporary;
    temporary.insert(lone.get());
  }
  EXPECT_TRUE(lone->window.isPacked());
  EXPECT_EQ(lone->window.unpacked().bins(), loneOriginal.bins());
}

// Windows above 32 samples are compared unpacked, with the same results.
TEST(LinearScanSearch, LongWindowsAreSearchedUnpacked) {
  std::mt19937 rng(43);
  auto pool = clusteredPool(rng, 300, 8, 40, 0.3);
  LinearScanSearch search;
  for (const auto& e : pool) search.insert(e.get());
  const auto expected = fullSort(pool, *pool[3], 6, 3.0, nullptr, {});
  const auto hits = search.nearest(*pool[3], 6, 3.0, nullptr);
  ASSERT_EQ(hits.size(), expected.size());
  for (size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i].experience->id, expected[i].second);
  EXPECT_EQ(search.packedBytesPerExperience(), 0.0);
}

// Chunks of three blocks (24 windows), windows with overflow lists among them: the scan over
// 9 000 experiences (two threads engage) returns the full sort's hits with bit-identical
// distances before and after removals that move records from the last chunk into earlier
// ones and empty the last chunks, and after new insertions fill them again.
TEST(LinearScanSearch, SmallChunksGiveTheFullSortsHits) {
  std::mt19937 rng(59);
  auto pool = clusteredPool(rng, 9000, 10, 20, 0.15);
  for (size_t i = 0; i < pool.size(); i += 7) {
    // Bins from 16 up and more than four bins: the window's overflow list.
    std::vector<uint8_t> bins = originals()[pool[i].get()].bins();
    for (size_t j = 0; j < 20; ++j) bins[3 * 20 + j] = static_cast<uint8_t>(i % 2 ? 20 + j % 3 : j % 6);
    pool[i]->window = ExperienceWindow(10, 20, bins);
    originals()[pool[i].get()] = *pool[i]->window.held();
  }
  for (const ScanCase& c : {ScanCase{kernel::Path::Portable, 1, true}, ScanCase{kernel::selectedPath(), 2, true},
                            ScanCase{kernel::selectedPath(), 2, false}}) {
    LinearScanOptions options{c.threads, c.lowerBound, c.path};
    options.chunkBlocks = 3;
    LinearScanSearch search(options);
    std::set<ExperienceId> removed;
    for (const auto& e : pool) search.insert(e.get());  // the first search owns the records, the others copy
    auto expectFullSort = [&] {
      for (size_t q : {0u, 17u, 4500u, 8999u}) {
        for (size_t k : {1u, 6u, 50u}) {
          const auto expected = fullSort(pool, *pool[q], k, 3.0, nullptr, removed);
          const auto hits = search.nearest(*pool[q], k, 3.0, nullptr);
          ASSERT_EQ(hits.size(), expected.size()) << "query " << q << " k " << k;
          for (size_t i = 0; i < hits.size(); ++i) {
            ASSERT_EQ(hits[i].experience->id, expected[i].second);
            ASSERT_EQ(hits[i].distance, expected[i].first);
          }
        }
      }
    };
    expectFullSort();
    // Early ids leave (the last records move into the first chunks), then the newest
    // (the last chunks empty), keeping the queries.
    for (ExperienceId id = 2; id <= 3000; id += 3) {
      search.remove(id);
      removed.insert(id);
    }
    for (ExperienceId id = 8998; id >= 6000; --id)
      if (id != 4501 && !removed.count(id)) {
        search.remove(id);
        removed.insert(id);
      }
    EXPECT_EQ(search.size(), pool.size() - removed.size());
    expectFullSort();
    for (ExperienceId id = 6000; id <= 6500; ++id) {
      search.insert(pool[static_cast<size_t>(id - 1)].get());
      removed.erase(id);
    }
    expectFullSort();
  }
  // The records still unpack to the original windows.
  for (const auto& e : pool) ASSERT_EQ(e->window.unpacked().bins(), originals()[e.get()].bins());
}
