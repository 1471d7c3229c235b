// AVX2 path of the distance kernel: this file alone is compiled with -mavx2 -mpopcnt
// (core/CMakeLists.txt) and is only called when the CPU reports both.

#include <immintrin.h>

#include "core/distance_kernel_terms.h"

namespace eiha::core::kernel::detail {

// Per window the scalar terms with POPCNT; four windows' terms laid out [variable][lane]
// are summed in one 256-bit register, lane by lane in variable order, so each lane performs
// exactly the scalar sequence of subtractions, divisions and additions.
void blockDistancesAvx2(const QueryView& q, const StoreView& s, size_t block, double* out, double* scratch) {
  constexpr size_t kGroup = 4;
  if (q.variables == 0) {
    for (size_t l = 0; l < kLanes; ++l) out[l] = 0.0;
    return;
  }
  double* P = scratch;
  double* Q = scratch + kGroup * q.variables;
  const __m256d h = _mm256_set1_pd(q.horizonAsDouble);
  for (size_t first = 0; first < kLanes; first += kGroup) {
    for (size_t l = 0; l < kGroup; ++l) windowTerms(q, s, block, first + l, kGroup, P + l, Q + l, HardwarePopcount{});
    __m256d sum = _mm256_setzero_pd();
    for (uint32_t k = 0; k < q.variables; ++k)
      sum = _mm256_add_pd(sum, _mm256_sub_pd(_mm256_loadu_pd(P + k * kGroup),
                                             _mm256_div_pd(_mm256_loadu_pd(Q + k * kGroup), h)));
    _mm256_storeu_pd(out + first, _mm256_div_pd(sum, _mm256_set1_pd(q.variablesAsDouble)));
  }
}

}  // namespace eiha::core::kernel::detail
