#pragma once

#include <vector>

#include "core/experience_window.h"

namespace eiha::core::test_support {

using Series = std::vector<std::vector<uint8_t>>;  ///< [variable][sample]

/// The experience window holding `s` (all variables equally long).
ExperienceWindow windowOf(const Series& s);

}  // namespace eiha::core::test_support
