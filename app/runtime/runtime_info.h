#pragma once

#include <string>

namespace eiha::app {

/// One line naming the program and its version, for --version.
std::string versionLine(const std::string& programName);

}  // namespace eiha::app
