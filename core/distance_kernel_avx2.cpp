// AVX2 path of the distance kernel: this file alone is compiled with -mavx2 -mpopcnt
// (core/CMakeLists.txt) and is only called when the CPU reports both.

#include "core/distance_kernel_terms.h"

namespace eiha::core::kernel::detail {

// The interleaved scalar kernel with POPCNT; compiled for AVX2, the lane loops of the final
// sums run four lanes per 256-bit register (the same operations lane by lane).
void blockDistancesAvx2(const QueryView& q, const StoreView& s, size_t block, double* out, double* scratch) {
  blockDistancesInterleaved(q, s, block, out, scratch, HardwarePopcount{});
}

}  // namespace eiha::core::kernel::detail
