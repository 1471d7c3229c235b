#include "app/runtime/trial_shard.h"

#include <charconv>
#include <stdexcept>

namespace eiha::app {
namespace {

bool parsePositive(const std::string& text, int& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && value >= 1;
}

}  // namespace

TrialShard TrialShard::parse(const std::string& text) {
  const size_t slash = text.find('/');
  TrialShard shard;
  if (slash == std::string::npos || !parsePositive(text.substr(0, slash), shard.index) ||
      !parsePositive(text.substr(slash + 1), shard.count) || shard.index > shard.count)
    throw std::invalid_argument("shard '" + text + "' is not I/N with 1 <= I <= N (e.g. 2/4)");
  return shard;
}

size_t TrialShard::begin(size_t trials) const {
  return trials * static_cast<size_t>(index - 1) / static_cast<size_t>(count);
}

size_t TrialShard::end(size_t trials) const {
  return trials * static_cast<size_t>(index) / static_cast<size_t>(count);
}

std::string TrialShard::text() const { return std::to_string(index) + "/" + std::to_string(count); }

}  // namespace eiha::app
