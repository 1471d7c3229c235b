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
void blockDistancesPopcnt(const QueryView& q, const StoreView& s, size_t block, double* out, double* scratch);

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
      for (unsigned t = 0; t < count; ++t) slots[t] = overflow[1 + t] & full;
      overflow += 1 + count;
    } else {
      const uint64_t low = w & full, high = (w >> kHighPlaneShift) & full;
      slots[0] = full & ~(low | high);
      slots[1] = low & ~high;
      slots[2] = high & ~low;
      slots[3] = low & high;
      count = kSlots;
      nb = 1u + (slots[1] != 0) + (slots[2] != 0) + (slots[3] != 0);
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

/// One variable of a block's eight lanes for a query variable of na >= 2 bins (na = NA,
/// or q.binCount[k] when NA is 0): see blockDistancesInterleaved.
template <unsigned NA, class Popcount>
inline void interleavedRows(const uint64_t* w, const uint64_t* qa, const uint8_t* qc, unsigned na, double sa,
                            const QueryView& q, double* p, double* negNumerator, Popcount popcount) {
  const double* clogc = q.clogc;
  const uint64_t full = q.fullMask;
  const unsigned h = q.horizon;
  const unsigned rows = NA ? NA : na;
  for (size_t l = 0; l < kLanes; ++l) {
    const uint64_t low = w[l] & full, high = (w[l] >> kHighPlaneShift) & full, both = low & high;
    const unsigned cl = popcount(low), ch = popcount(high), n3 = popcount(both);
    unsigned r0 = h + n3 - cl - ch, r1 = cl - n3, r2 = ch - n3, r3 = n3;
    const double sy = clogc[r0] + clogc[r1] + clogc[r2] + clogc[r3];
    double sxy = 0.0;
    for (unsigned i = 0; i + 1 < rows; ++i) {
      const uint64_t a = qa[i];
      const unsigned x1 = popcount(a & low), x2 = popcount(a & high), x3 = popcount(a & both);
      const unsigned c0 = qc[i] + x3 - x1 - x2, c1 = x1 - x3, c2 = x2 - x3;
      sxy += clogc[c0];
      sxy += clogc[c1];
      sxy += clogc[c2];
      sxy += clogc[x3];
      r0 -= c0;
      r1 -= c1;
      r2 -= c2;
      r3 -= x3;
    }
    sxy += clogc[r0];
    sxy += clogc[r1];
    sxy += clogc[r2];
    sxy += clogc[r3];
    const bool constant = (low | high) == 0;
    // Window constant: H(X) = log2 h - S_X / h; else the joint term (0 - (-x) / h == x / h exactly).
    p[l] = constant ? q.logHorizon : 0.0;
    negNumerator[l] = constant ? sa : -(sa + sy - 2.0 * sxy);
  }
}

/// The kLanes distances of a block by the scalar kernel, the block's lanes interleaved
/// (per variable all eight lanes, so that their independent sums overlap) and without
/// branches on the stored side. Per variable and lane, from the planes L and H:
///   column counts (samples per stored label) n3 = |L&H|, n1 = |L| - n3, n2 = |H| - n3,
///   n0 = h - |L| - |H| + n3; S_Y = sum of c log2 c over them in label (= bin) order;
///   per query bin i but the last, with its mask a and count |a|: x1 = |a&L|, x2 = |a&H|,
///   x3 = |a&L&H| give the row c_i3 = x3, c_i1 = x1 - x3, c_i2 = x2 - x3,
///   c_i0 = |a| - x1 - x2 + x3; the last row is the column counts minus the rows above
///   (the query's bins partition the samples too).
/// Three popcounts per row instead of four, none for the last. S_XY adds the cells' c log2 c
/// row by row in label order: the nonzero terms of InformationDistance in its order (absent
/// labels count 0 and add +0.0), so every double equals the per-window kernel's bit for
/// bit. Not for wide queries (pair counting); overflowing lanes are redone per window.
template <class Popcount>
inline void blockDistancesInterleaved(const QueryView& q, const StoreView& s, size_t block, double* out,
                                      double* scratch, Popcount popcount) {
  if (q.variables == 0 || q.wide) {
    for (size_t l = 0; l < kLanes; ++l)
      out[l] = windowDistance(q, s, block, l, scratch, scratch + q.variables, popcount);
    return;
  }
  double* P = scratch;                         // [k][lane]
  double* Q = scratch + kLanes * q.variables;  // [k][lane]
  const uint64_t* words = s.words + block * s.variables * kLanes;
  const double* clogc = q.clogc;
  const uint64_t full = q.fullMask;
  const unsigned h = q.horizon;
  const double logH = q.logHorizon;
  for (uint32_t k = 0; k < q.variables; ++k) {
    const uint64_t* w = words + k * kLanes;
    double* p = P + k * kLanes;
    double* negNumerator = Q + k * kLanes;
    const unsigned na = q.binCount[k];
    if (na == 1) {
      // Query constant: 0 where the window is constant too, else H(Y) = log2 h - S_Y / h.
      for (size_t l = 0; l < kLanes; ++l) {
        const uint64_t low = w[l] & full, high = (w[l] >> kHighPlaneShift) & full;
        const unsigned cl = popcount(low), ch = popcount(high), n3 = popcount(low & high);
        const double sy = clogc[h + n3 - cl - ch] + clogc[cl - n3] + clogc[ch - n3] + clogc[n3];
        const bool constant = (low | high) == 0;
        p[l] = constant ? 0.0 : logH;
        negNumerator[l] = constant ? 0.0 : sy;
      }
      continue;
    }
    const uint64_t* qa = q.masks + q.maskStart[k];
    const uint8_t* qc = q.maskCount + q.maskStart[k];
    const double sa = q.marginal[k];
    // The usual bin counts with the row loop unrolled (the same operations in the same order).
    switch (na) {
      case 2:
        interleavedRows<2>(w, qa, qc, na, sa, q, p, negNumerator, popcount);
        break;
      case 3:
        interleavedRows<3>(w, qa, qc, na, sa, q, p, negNumerator, popcount);
        break;
      case 4:
        interleavedRows<4>(w, qa, qc, na, sa, q, p, negNumerator, popcount);
        break;
      default:
        interleavedRows<0>(w, qa, qc, na, sa, q, p, negNumerator, popcount);
    }
  }
  double sum[kLanes] = {};
  for (uint32_t k = 0; k < q.variables; ++k)
    for (size_t l = 0; l < kLanes; ++l) sum[l] += P[k * kLanes + l] - Q[k * kLanes + l] / q.horizonAsDouble;
  for (size_t l = 0; l < kLanes; ++l) out[l] = sum[l] / q.variablesAsDouble;
  // Windows with an overflowing variable: the per-window kernel.
  for (size_t l = 0; l < kLanes; ++l)
    if (s.overflowStart[block * kLanes + l] != kNoOverflow)
      out[l] = windowDistance(q, s, block, l, scratch, scratch + q.variables, popcount);
}

/// POPCNT instruction (for the translation units compiled with it).
struct HardwarePopcount {
  unsigned operator()(uint64_t x) const { return static_cast<unsigned>(__builtin_popcountll(x)); }
};

}  // namespace
}  // namespace eiha::core::kernel::detail
