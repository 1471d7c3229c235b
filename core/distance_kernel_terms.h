#pragma once

// The scalar distance kernel over WindowBlocks, shared by the instruction-set specific
// translation units (each compiles it with its own flags). Everything here has internal
// linkage so that no copy built for one instruction set can stand in for another at
// link time. Only plain pointers cross in: no standard-library templates.

#include <cstddef>
#include <cstdint>

#include "core/distance_kernel.h"

namespace eiha::core::kernel::detail {

using QueryView = ExpandedQuery::View;
using StoreView = WindowBlocks::View;

/// The kLanes distances of one block; `scratch` holds 2 * kLanes * variables doubles.
void blockDistancesPortable(const QueryView& q, const StoreView& s, size_t block, double* out, double* scratch);
void blockDistancesAvx2(const QueryView& q, const StoreView& s, size_t block, double* out, double* scratch);
void blockDistancesAvx512(const QueryView& q, const StoreView& s, size_t block, double* out, double* scratch);

constexpr uint32_t kNoOverflow = 0xFFFFFFFFu;
constexpr uint64_t kOverflowBit = uint64_t{1} << 63;

namespace {

/// S_XY by counting the pairs in sample order, exactly as InformationDistance's
/// pair-counting branch does (the same sequence of additions of delta[c]); any
/// labelling of the record's bins works, zero masks included.
inline double pairCountingJointTerm(const QueryView& q, size_t k, const uint64_t* masks, unsigned count) {
  uint8_t yIndex[kMaxPackedHorizon];
  for (unsigned t = 0; t < count; ++t)
    for (uint64_t m = masks[t]; m; m &= m - 1) yIndex[__builtin_ctzll(m)] = static_cast<uint8_t>(t);
  uint8_t counts[kMaxPackedHorizon * kMaxPackedHorizon] = {};
  const uint8_t* xIndex = q.sampleBin + k * kMaxPackedHorizon;
  double s = 0.0;
  for (uint32_t j = 0; j < q.horizon; ++j) s += q.delta[counts[xIndex[j] * kMaxPackedHorizon + yIndex[j]]++];
  return s;
}

/// Writes, per variable k of window (block, lane), P[k * stride] and Q[k * stride] such that
/// the variable's term of the distance is P - Q / h, with the operations of the reference kernel:
///   both constant:  P = 0,       Q = 0
///   one constant:   P = log2 h,  Q = S of the other side   (H of the other side)
///   otherwise:      P = 0,       Q = -(S_X + S_Y - 2 S_XY)  (0 - (-x)/h == x/h exactly)
/// S_XY is the sum over bin pairs (query bins outer, record bins inner, both in bin order)
/// of c log2 c with c = popcount(maskX & maskY), or the pair-counting sum when the number
/// of bin pairs exceeds 2h, as in InformationDistance. Unused (zero) mask slots add
/// c log2 c = 0, which leaves every partial sum unchanged.
template <class Popcount>
inline void windowTerms(const QueryView& q, const StoreView& s, size_t block, size_t lane, size_t stride, double* P,
                        double* Q, Popcount popcount) {
  const uint64_t* words = s.words + block * s.variables * kLanes + lane;
  const size_t window = block * kLanes + lane;
  const uint32_t* overflow =
      s.overflowStart[window] == kNoOverflow ? nullptr : s.overflowData + s.overflowStart[window];
  const double* clogc = q.clogc;
  const uint64_t full = q.fullMask;
  const unsigned h = q.horizon;
  for (uint32_t k = 0; k < q.variables; ++k) {
    const uint64_t w = words[k * kLanes];
    uint64_t slots[kMaxPackedHorizon];
    unsigned count, nb;
    if (w & kOverflowBit) {
      nb = count = overflow[0];
      for (unsigned t = 0; t < count; ++t) slots[t] = overflow[1 + t];
      overflow += 1 + count;
    } else {
      slots[0] = w & full;
      slots[1] = (w >> h) & full;
      slots[2] = (w >> (2 * h)) & full;
      slots[3] = full & ~(slots[0] | slots[1] | slots[2]);
      count = kSlots;
      nb = 1u + (slots[0] != 0) + (slots[1] != 0) + (slots[2] != 0);
    }
    const unsigned na = q.binCount[k];
    double p = 0.0, negNumerator = 0.0;
    if (nb == 1) {
      if (na != 1) {
        p = q.logHorizon;
        negNumerator = q.marginal[k];
      }
    } else {
      double sy = 0.0;
      for (unsigned t = 0; t < count; ++t) sy += clogc[popcount(slots[t])];
      if (na == 1) {
        p = q.logHorizon;
        negNumerator = sy;
      } else {
        double sxy = 0.0;
        if (na * nb <= 2 * h) {
          const uint64_t* qa = q.masks + q.maskStart[k];
          for (unsigned i = 0; i < na; ++i)
            for (unsigned t = 0; t < count; ++t) sxy += clogc[popcount(qa[i] & slots[t])];
        } else {
          sxy = pairCountingJointTerm(q, k, slots, count);
        }
        negNumerator = -(q.marginal[k] + sy - 2.0 * sxy);
      }
    }
    P[k * stride] = p;
    Q[k * stride] = negNumerator;
  }
}

/// Distance of one window: its terms summed in variable order, then the mean.
template <class Popcount>
inline double windowDistance(const QueryView& q, const StoreView& s, size_t block, size_t lane, double* P, double* Q,
                             Popcount popcount) {
  if (q.variables == 0) return 0.0;
  windowTerms(q, s, block, lane, 1, P, Q, popcount);
  double sum = 0.0;
  for (uint32_t k = 0; k < q.variables; ++k) sum += P[k] - Q[k] / q.horizonAsDouble;
  return sum / q.variablesAsDouble;
}

/// POPCNT instruction (for the translation units compiled with it).
struct HardwarePopcount {
  unsigned operator()(uint64_t x) const { return static_cast<unsigned>(__builtin_popcountll(x)); }
};

}  // namespace
}  // namespace eiha::core::kernel::detail
