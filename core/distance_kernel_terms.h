#pragma once

// The per-variable terms of the bit-sliced distance kernel, shared by the instruction-set
// specific translation units (each compiles them with its own flags). Everything here has
// internal linkage so that no copy built for one instruction set can stand in for another
// at link time. Only plain pointers cross in: no standard-library templates.

#include <cstddef>
#include <cstdint>

#include "core/distance_kernel.h"

namespace eiha::core::kernel::detail {

void distancesPortable(const ExpandedQuery::View& q, const uint32_t* const* records, size_t count, double* out,
                       double* scratch);
void distancesAvx2(const ExpandedQuery::View& q, const uint32_t* const* records, size_t count, double* out,
                   double* scratch);
void distancesAvx512(const ExpandedQuery::View& q, const uint32_t* const* records, size_t count, double* out,
                     double* scratch);
uint32_t gapPortable(const uint16_t* a, const uint16_t* b, size_t n);
uint32_t gapAvx2(const uint16_t* a, const uint16_t* b, size_t n);
uint32_t gapAvx512(const uint16_t* a, const uint16_t* b, size_t n);

namespace {

/// S_XY by counting the pairs in sample order, exactly as InformationDistance's
/// pair-counting branch does (the same sequence of additions of delta[c]).
inline double pairCountingJointTerm(const ExpandedQuery::View& q, size_t k, const uint32_t* masks, unsigned nb) {
  uint8_t yIndex[kMaxPackedHorizon];
  for (unsigned t = 0; t < nb; ++t)
    for (uint32_t m = masks[t]; m; m &= m - 1) yIndex[__builtin_ctz(m)] = static_cast<uint8_t>(t);
  uint8_t counts[kMaxPackedHorizon * kMaxPackedHorizon] = {};
  const uint8_t* xIndex = q.sampleBin + k * kMaxPackedHorizon;
  double s = 0.0;
  for (uint32_t j = 0; j < q.horizon; ++j) s += q.delta[counts[xIndex[j] * kMaxPackedHorizon + yIndex[j]]++];
  return s;
}

/// Writes, per variable k, P[k * stride] and Q[k * stride] such that the variable's
/// term of the distance is P - Q / h, with the same operations as the reference kernel:
///   both constant:  P = 0,       Q = 0
///   one constant:   P = log2 h,  Q = S of the other side   (H of the other side)
///   otherwise:      P = 0,       Q = -(S_X + S_Y - 2 S_XY)  (0 - (-x)/h == x/h exactly)
/// S_XY is the sum over bin pairs (query bins outer, record bins inner, both in bin
/// order) of c log2 c with c = popcount(maskX & maskY), or the pair-counting sum when
/// the number of bin pairs exceeds 2h, as in InformationDistance.
template <class Popcount>
inline void variableTerms(const ExpandedQuery::View& q, const uint32_t* rec, size_t stride, double* P, double* Q,
                          Popcount popcount) {
  const uint8_t* counts = reinterpret_cast<const uint8_t*>(rec);
  const uint32_t* stored = rec + q.maskWordsOffset;
  const double* clogc = q.clogc;
  for (uint32_t k = 0; k < q.variables; ++k) {
    const unsigned nb = counts[k];
    const unsigned na = q.binCount[k];
    double p = 0.0, negNumerator = 0.0;
    if (nb == 1) {
      if (na != 1) {
        p = q.logHorizon;
        negNumerator = q.marginal[k];
      }
    } else {
      uint32_t masks[kMaxPackedHorizon];
      uint32_t used = 0;
      for (unsigned t = 0; t + 1 < nb; ++t) {
        masks[t] = stored[t];
        used |= stored[t];
      }
      masks[nb - 1] = q.fullMask & ~used;
      stored += nb - 1;
      double sy = 0.0;
      for (unsigned t = 0; t < nb; ++t) sy += clogc[popcount(masks[t])];
      if (na == 1) {
        p = q.logHorizon;
        negNumerator = sy;
      } else {
        double sxy = 0.0;
        if (na * nb <= 2 * q.horizon) {
          const uint32_t* qa = q.masks + q.maskStart[k];
          for (unsigned i = 0; i < na; ++i)
            for (unsigned j = 0; j < nb; ++j) sxy += clogc[popcount(qa[i] & masks[j])];
        } else {
          sxy = pairCountingJointTerm(q, k, masks, nb);
        }
        negNumerator = -(q.marginal[k] + sy - 2.0 * sxy);
      }
    }
    P[k * stride] = p;
    Q[k * stride] = negNumerator;
  }
}

/// Distances of `count` records, `Lanes::kCount` at a time: their per-variable terms are
/// laid out [variable][lane] and summed over the variables in one vector register, lane by
/// lane in variable order, so each lane performs exactly the scalar sequence of
/// subtractions, divisions and additions of the reference kernel. `Lanes` wraps the
/// vector type (load, set1, zero, add, sub, div, store).
template <class Lanes, class Popcount>
inline void batchedDistances(const ExpandedQuery::View& q, const uint32_t* const* records, size_t count, double* out,
                             double* scratch, Popcount popcount) {
  constexpr size_t kLanes = Lanes::kCount;
  double* P = scratch;
  double* Q = scratch + kLanes * q.variables;
  const auto h = Lanes::set1(q.horizonAsDouble);
  const auto n = Lanes::set1(q.variablesAsDouble);
  for (size_t first = 0; first < count; first += kLanes) {
    const size_t lanes = count - first < kLanes ? count - first : kLanes;
    if (q.variables == 0) {
      for (size_t l = 0; l < lanes; ++l) out[first + l] = 0.0;
      continue;
    }
    for (size_t l = 0; l < kLanes; ++l)
      variableTerms(q, records[first + (l < lanes ? l : 0)], kLanes, P + l, Q + l, popcount);
    auto sum = Lanes::zero();
    for (uint32_t k = 0; k < q.variables; ++k)
      sum = Lanes::add(sum, Lanes::sub(Lanes::load(P + k * kLanes), Lanes::div(Lanes::load(Q + k * kLanes), h)));
    alignas(64) double result[kLanes];
    Lanes::store(result, Lanes::div(sum, n));
    for (size_t l = 0; l < lanes; ++l) out[first + l] = result[l];
  }
}

/// POPCNT instruction (for the translation units compiled with it).
struct HardwarePopcount {
  unsigned operator()(uint32_t x) const { return static_cast<unsigned>(__builtin_popcount(x)); }
};

/// Sum of |a_k - b_k| over n 16-bit values (written so the compiler vectorises it).
inline uint32_t absoluteGap(const uint16_t* a, const uint16_t* b, size_t n) {
  uint32_t sum = 0;
  for (size_t k = 0; k < n; ++k) {
    const int32_t d = static_cast<int32_t>(a[k]) - static_cast<int32_t>(b[k]);
    sum += static_cast<uint32_t>(d < 0 ? -d : d);
  }
  return sum;
}

}  // namespace
}  // namespace eiha::core::kernel::detail
