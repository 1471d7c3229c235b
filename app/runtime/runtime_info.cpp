#include "app/runtime/runtime_info.h"

#include "app/version.h"
#include "core/distance_kernel.h"

namespace eiha::app {

std::string versionLine(const std::string& programName) {
  return programName + " " + kVersion + " (" + kApplicationName + "; distance kernel " +
         eiha::core::kernel::pathName(eiha::core::kernel::selectedPath()) + ")";
}

std::string distanceKernelLine() {
  std::string available;
  for (eiha::core::kernel::Path path : eiha::core::kernel::availablePaths())
    available += std::string(available.empty() ? "" : ", ") + eiha::core::kernel::pathName(path);
  return std::string("Distance kernel: ") + eiha::core::kernel::pathName(eiha::core::kernel::selectedPath()) +
         " (this CPU runs: " + available + ")";
}

}  // namespace eiha::app
