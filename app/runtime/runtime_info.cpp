#include "app/runtime/runtime_info.h"

#include "app/version.h"

namespace eiha::app {

std::string versionLine(const std::string& programName) {
  return programName + " " + kVersion + " (" + kApplicationName + ")";
}

}  // namespace eiha::app
