#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/experience_window.h"

namespace eiha::core::kernel {

/// Instruction-set paths of the bit-sliced distance kernel. Every path returns the
/// same doubles, bit for bit, as InformationDistance::distance (same operations in
/// the same order); they differ only in how many candidates they reduce at once
/// and in the popcount instruction.
enum class Path {
  Portable,  ///< one candidate at a time, 64-bit popcount by bit arithmetic (any x86-64)
  Avx2,      ///< four candidates per 256-bit reduction, POPCNT
  Avx512,    ///< eight candidates per 512-bit reduction, AVX-512 VPOPCNTDQ for the bound
};

/// Human-readable name: "portable", "avx2", "avx512-vpopcntdq".
const char* pathName(Path path);
/// Empty when this CPU can run `path`, else why not (e.g. "CPU lacks avx512vpopcntdq").
std::string unsupportedReason(Path path);
/// The paths this CPU can run, portable first.
std::vector<Path> availablePaths();
/// The fastest available path, chosen once at start-up.
Path selectedPath();

/// Windows with at most this many samples are bit-sliced (one 32-bit mask per bin).
constexpr size_t kMaxPackedHorizon = 32;

/// The query side of a search, expanded once: per variable the position mask of
/// every bin present (bin order), the cached marginal term S_X, the mask index of
/// each sample (for the pair-counting branch) and the quantised marginal for the
/// lower bound. Built from an ExperienceWindow with horizon <= kMaxPackedHorizon.
class ExpandedQuery {
 public:
  explicit ExpandedQuery(const ExperienceWindow& window);

  size_t variables() const { return variables_; }
  size_t horizon() const { return horizon_; }
  /// Quantised marginal terms, round(S_k * scale), one per variable.
  const uint16_t* quantisedMarginals() const { return quantised_.data(); }

  /// Plain view handed to the instruction-set specific code.
  struct View {
    uint32_t variables = 0;
    uint32_t horizon = 0;
    uint32_t fullMask = 0;       ///< the h low bits set
    uint32_t maskWordsOffset = 0;  ///< where a record's masks start (32-bit words)
    double horizonAsDouble = 0.0;
    double variablesAsDouble = 0.0;
    double logHorizon = 0.0;     ///< log2(h)
    const double* clogc = nullptr;  ///< c log2 c, c = 0..h
    const double* delta = nullptr;  ///< (c+1) log2(c+1) - c log2 c
    const uint8_t* binCount = nullptr;   ///< bins present per variable
    const uint32_t* maskStart = nullptr;  ///< variables + 1 offsets into masks
    const uint32_t* masks = nullptr;
    const double* marginal = nullptr;     ///< S_X per variable
    const uint8_t* sampleBin = nullptr;   ///< [k * 32 + j]: index of the mask holding sample j
  };
  const View& view() const { return view_; }

 private:
  size_t variables_ = 0;
  size_t horizon_ = 0;
  std::vector<double> delta_;
  std::vector<uint8_t> binCount_;
  std::vector<uint32_t> maskStart_;
  std::vector<uint32_t> masks_;
  std::vector<double> marginal_;
  std::vector<uint8_t> sampleBin_;
  std::vector<uint16_t> quantised_;
  View view_;
};

/// Packed bit-plane record of one stored window, in 32-bit words:
///   [bin counts, 1 byte per variable][quantised S_k, 2 bytes per variable][masks]
/// where the masks are those of every present bin but the last (bin order), the last
/// being the complement of the others within the h sample bits. A variable constant
/// over the window therefore stores no mask at all.
namespace record {
size_t countWords(size_t variables);
size_t quantisedWordsOffset(size_t variables);
size_t maskWordsOffset(size_t variables);
/// Appends the record of `window` (horizon <= kMaxPackedHorizon) to `out`.
void append(const ExperienceWindow& window, std::vector<uint32_t>& out);
/// Words the record of `window` takes.
size_t words(const ExperienceWindow& window);
inline const uint16_t* quantised(const uint32_t* rec, size_t variables) {
  return reinterpret_cast<const uint16_t*>(rec + quantisedWordsOffset(variables));
}
}  // namespace record

/// The marginal terms S_k are stored as round(S_k * scale) in 16 bits; scale is the
/// largest power of two with h log2 h * scale < 65536, so |S_k - q_k / scale| <= 1 / (2 scale).
double quantisationScale(size_t horizon);

/// Distances of the query to `count` records, written to `distances`. `scratch` holds
/// 16 * variables doubles.
void distances(Path path, const ExpandedQuery& query, const uint32_t* const* records, size_t count, double* distances,
               double* scratch);
/// Sum over variables of |q_X,k - q_Y,k| (quantised marginals of the query and a record).
uint32_t quantisedMarginalGap(Path path, const ExpandedQuery& query, const uint32_t* rec);

/// Convenience: the distance between two windows through `path` (expands `a`).
double distance(Path path, const ExperienceWindow& a, const ExperienceWindow& b);

}  // namespace eiha::core::kernel
