// AVX-512 path of the distance kernel: this file alone is compiled with -mavx512f
// -mavx512bw -mavx512vpopcntdq -mpopcnt (core/CMakeLists.txt) and is only called when the
// CPU reports all of them.

#include <immintrin.h>

#include "core/distance_kernel_terms.h"

namespace eiha::core::kernel::detail {

namespace {
/// Eight candidates per 512-bit register.
struct Lanes512 {
  static constexpr size_t kCount = 8;
  static __m512d set1(double x) { return _mm512_set1_pd(x); }
  static __m512d zero() { return _mm512_setzero_pd(); }
  static __m512d load(const double* p) { return _mm512_loadu_pd(p); }
  static __m512d add(__m512d a, __m512d b) { return _mm512_add_pd(a, b); }
  static __m512d sub(__m512d a, __m512d b) { return _mm512_sub_pd(a, b); }
  static __m512d div(__m512d a, __m512d b) { return _mm512_div_pd(a, b); }
  static void store(double* p, __m512d a) { _mm512_store_pd(p, a); }
};
}  // namespace

void distancesAvx512(const ExpandedQuery::View& q, const uint32_t* const* records, size_t count, double* out,
                     double* scratch) {
  batchedDistances<Lanes512>(q, records, count, out, scratch, HardwarePopcount{});
}

uint32_t gapAvx512(const uint16_t* a, const uint16_t* b, size_t n) { return absoluteGap(a, b, n); }

}  // namespace eiha::core::kernel::detail
