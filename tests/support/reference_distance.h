#pragma once

#include <cstdint>
#include <vector>

/// Plain implementation of the information distance straight from its
/// definitions (probabilities and log2): the reference the engine's
/// InformationDistance and distance kernels are tested and benchmarked
/// against. Test support only, never linked into the workbench.
namespace eiha::core::reference {
/// H(X|Y) + H(Y|X) in bits for two equally long bin sequences.
double variableDistance(const std::vector<uint8_t>& x, const std::vector<uint8_t>& y);
/// Mean over variables; windows given as [variable][sample].
double distance(const std::vector<std::vector<uint8_t>>& a, const std::vector<std::vector<uint8_t>>& b);
}  // namespace eiha::core::reference
