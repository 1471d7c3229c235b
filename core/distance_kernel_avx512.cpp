// AVX-512 path of the distance kernel: this file alone is compiled with -mavx512f
// -mavx512bw -mavx512vpopcntdq -mpopcnt (core/CMakeLists.txt) and is only called when the
// CPU reports all of them.
//
// Eight stored windows per 512-bit register throughout: per variable the 64-bit words of
// the block's eight lanes are unpacked from their label planes into four mask slots, their
// popcounts (VPOPCNTQ) index a c log2 c table held in registers, and every sum is taken lane
// by lane in the order of the scalar kernel (zero slots add +0.0, which changes no partial
// sum), so each lane's double is the scalar kernel's bit for bit. A query bin holding at
// most one sample makes a row of counts <= 1, whose c log2 c are all 0: the row is skipped;
// a query bin of fewer than 16 samples makes counts below 16, looked up in one permute.
// Lanes with overflow lists, and queries for which the pair-counting branch could apply,
// go through the scalar kernel.

#include <immintrin.h>

// GCC 12 reports the _mm512_undefined_* operands inside its own intrinsic headers as
// "may be used uninitialized" (a false positive of the headers, not of this code).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "core/distance_kernel_terms.h"

namespace eiha::core::kernel::detail {

namespace {

/// c log2 c for c = 0..23 in three registers (entries past h are 0).
struct CountLogTable {
  __m512d low, mid, high;
  explicit CountLogTable(const QueryView& q) {
    alignas(64) double t[24] = {};
    for (uint32_t c = 0; c <= q.horizon && c < 24; ++c) t[c] = q.clogc[c];
    low = _mm512_load_pd(t);
    mid = _mm512_load_pd(t + 8);
    high = _mm512_load_pd(t + 16);
  }
  /// The table entries at the (0..23) counts of each lane.
  __m512d operator()(__m512i counts) const {
    const __m512d below16 = _mm512_permutex2var_pd(low, counts, mid);
    return _mm512_mask_permutexvar_pd(below16, _mm512_cmpge_epu64_mask(counts, _mm512_set1_epi64(16)), counts, high);
  }
  /// The same for counts known to be below 16.
  __m512d below16(__m512i counts) const { return _mm512_permutex2var_pd(low, counts, mid); }
};

}  // namespace

void blockDistancesAvx512(const QueryView& q, const StoreView& s, size_t block, double* out, double* scratch) {
  if (q.variables == 0 || q.wide) {
    for (size_t l = 0; l < kLanes; ++l)
      out[l] = windowDistance(q, s, block, l, scratch, scratch + q.variables, HardwarePopcount{});
    return;
  }
  const CountLogTable lookup(q);
  const __m512i full = _mm512_set1_epi64(static_cast<long long>(q.fullMask));
  const __m512d zero = _mm512_setzero_pd();
  const __m512d h = _mm512_set1_pd(q.horizonAsDouble);
  const __m512d logH = _mm512_set1_pd(q.logHorizon);
  const __m512d two = _mm512_set1_pd(2.0);
  // Exact negation: flip the sign bit (AVX-512F has no floating-point xor).
  const __m512i signBit = _mm512_set1_epi64(static_cast<long long>(kOverflowBit));
  auto negate = [&](__m512d x) { return _mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(x), signBit)); };
  const uint64_t* words = s.words + block * s.variables * kLanes;
  __m512d sum = zero;
  for (uint32_t k = 0; k < q.variables; ++k) {
    const __m512i w = _mm512_loadu_si512(words + k * kLanes);
    const __m512i lowPlane = _mm512_and_si512(w, full);
    const __m512i highPlane = _mm512_and_si512(_mm512_srli_epi64(w, kHighPlaneShift), full);
    const __m512i either = _mm512_or_si512(lowPlane, highPlane);
    const __m512i s0 = _mm512_andnot_si512(either, full);
    const __m512i s1 = _mm512_andnot_si512(highPlane, lowPlane);
    const __m512i s2 = _mm512_andnot_si512(lowPlane, highPlane);
    const __m512i s3 = _mm512_and_si512(lowPlane, highPlane);
    const __mmask8 constant = _mm512_cmpeq_epi64_mask(either, _mm512_setzero_si512());
    // S_Y in bin (= label) order.
    __m512d sy = lookup(_mm512_popcnt_epi64(s0));
    sy = _mm512_add_pd(sy, lookup(_mm512_popcnt_epi64(s1)));
    sy = _mm512_add_pd(sy, lookup(_mm512_popcnt_epi64(s2)));
    sy = _mm512_add_pd(sy, lookup(_mm512_popcnt_epi64(s3)));
    const unsigned na = q.binCount[k];
    __m512d p, negNumerator;
    if (na == 1) {
      // Query constant: 0 where the window is constant too, else H(Y) = log2 h - S_Y / h.
      p = _mm512_mask_blend_pd(constant, logH, zero);
      negNumerator = _mm512_mask_blend_pd(constant, sy, zero);
    } else {
      __m512d sxy = zero;
      const uint64_t* qa = q.masks + q.maskStart[k];
      const uint8_t* qc = q.maskCount + q.maskStart[k];
      for (unsigned i = 0; i < na; ++i) {
        if (qc[i] <= 1) continue;  // every cell of the row counts 0 or 1: adds +0.0
        const __m512i m = _mm512_set1_epi64(static_cast<long long>(qa[i]));
        const __m512i c0 = _mm512_popcnt_epi64(_mm512_and_si512(m, s0));
        const __m512i c1 = _mm512_popcnt_epi64(_mm512_and_si512(m, s1));
        const __m512i c2 = _mm512_popcnt_epi64(_mm512_and_si512(m, s2));
        const __m512i c3 = _mm512_popcnt_epi64(_mm512_and_si512(m, s3));
        if (qc[i] < 16) {
          sxy = _mm512_add_pd(sxy, lookup.below16(c0));
          sxy = _mm512_add_pd(sxy, lookup.below16(c1));
          sxy = _mm512_add_pd(sxy, lookup.below16(c2));
          sxy = _mm512_add_pd(sxy, lookup.below16(c3));
        } else {
          sxy = _mm512_add_pd(sxy, lookup(c0));
          sxy = _mm512_add_pd(sxy, lookup(c1));
          sxy = _mm512_add_pd(sxy, lookup(c2));
          sxy = _mm512_add_pd(sxy, lookup(c3));
        }
      }
      const __m512d sa = _mm512_set1_pd(q.marginal[k]);
      const __m512d numerator = _mm512_sub_pd(_mm512_add_pd(sa, sy), _mm512_mul_pd(two, sxy));
      // Window constant: H(X) = log2 h - S_X / h; else the joint term.
      p = _mm512_mask_blend_pd(constant, zero, logH);
      negNumerator = _mm512_mask_blend_pd(constant, negate(numerator), sa);
    }
    sum = _mm512_add_pd(sum, _mm512_sub_pd(p, _mm512_div_pd(negNumerator, h)));
  }
  _mm512_storeu_pd(out, _mm512_div_pd(sum, _mm512_set1_pd(q.variablesAsDouble)));
  // Windows with more than four bins in some variable: the scalar kernel.
  for (size_t l = 0; l < kLanes; ++l)
    if (s.overflowStart[block * kLanes + l] != kNoOverflow)
      out[l] = windowDistance(q, s, block, l, scratch, scratch + q.variables, HardwarePopcount{});
}

}  // namespace eiha::core::kernel::detail
