#pragma once

#include <cstdio>
#include <string>

namespace eiha::app::text {

/// One number printed with a printf format ("%.1f"), for the plain-text tables.
inline std::string fmt(const char* printfFormat, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, printfFormat, value);
  return buffer;
}

/// `s` padded with spaces to `width` columns; at least one space follows it.
inline std::string pad(const std::string& s, size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

}  // namespace eiha::app::text
