#include "tests/core/support_windows.h"

namespace eiha::core::test_support {

ExperienceWindow windowOf(const Series& s) {
  std::vector<uint8_t> bins;
  for (const auto& v : s) bins.insert(bins.end(), v.begin(), v.end());
  return ExperienceWindow(s.size(), s.front().size(), bins);
}

}  // namespace eiha::core::test_support
