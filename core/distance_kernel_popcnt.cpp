// POPCNT path of the distance kernel: the portable scalar code, this file alone compiled
// with -mpopcnt (core/CMakeLists.txt), so that every popcount of the shared inline code is
// the one instruction; called only when the CPU reports POPCNT. A separate file rather than
// a function target attribute: the attribute applies to one function, and the inline
// helpers it calls would keep the generic popcount wherever GCC does not inline them.

#include "core/distance_kernel_terms.h"

namespace eiha::core::kernel::detail {

void blockDistancesPopcnt(const QueryView& q, const StoreView& s, size_t block, double* out, double* scratch) {
  blockDistancesInterleaved(q, s, block, out, scratch, HardwarePopcount{});
}

}  // namespace eiha::core::kernel::detail
