#pragma once

#include <string>

namespace eiha::app {

/// One line naming the program, its version and the distance kernel path in use, for --version.
std::string versionLine(const std::string& programName);

/// One line naming the distance kernel's instruction-set path chosen for this CPU
/// and the paths the CPU can run (for `eiha devices`).
std::string distanceKernelLine();

}  // namespace eiha::app
