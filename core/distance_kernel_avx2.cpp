// AVX2 path of the distance kernel: this file alone is compiled with -mavx2 -mpopcnt
// (core/CMakeLists.txt) and is only called when the CPU reports both.

#include <immintrin.h>

#include "core/distance_kernel_terms.h"

namespace eiha::core::kernel::detail {

namespace {
/// Four candidates per 256-bit register.
struct Lanes256 {
  static constexpr size_t kCount = 4;
  static __m256d set1(double x) { return _mm256_set1_pd(x); }
  static __m256d zero() { return _mm256_setzero_pd(); }
  static __m256d load(const double* p) { return _mm256_loadu_pd(p); }
  static __m256d add(__m256d a, __m256d b) { return _mm256_add_pd(a, b); }
  static __m256d sub(__m256d a, __m256d b) { return _mm256_sub_pd(a, b); }
  static __m256d div(__m256d a, __m256d b) { return _mm256_div_pd(a, b); }
  static void store(double* p, __m256d a) { _mm256_store_pd(p, a); }
};
}  // namespace

void distancesAvx2(const ExpandedQuery::View& q, const uint32_t* const* records, size_t count, double* out,
                   double* scratch) {
  batchedDistances<Lanes256>(q, records, count, out, scratch, HardwarePopcount{});
}

uint32_t gapAvx2(const uint16_t* a, const uint16_t* b, size_t n) { return absoluteGap(a, b, n); }

}  // namespace eiha::core::kernel::detail
