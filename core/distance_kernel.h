#pragma once

#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/experience_window.h"

namespace eiha::core::kernel {

/// Instruction-set paths of the bit-sliced distance kernel. Every path returns the
/// same doubles, bit for bit, as InformationDistance::distance (the same operations in
/// the same order for every candidate); they differ in how they get there.
enum class Path {
  Portable,  ///< scalar, the block's eight candidates interleaved; popcount by table (baseline x86-64)
  Avx2,      ///< the same scalar code compiled for AVX2 and POPCNT (sums four lanes per register)
  Avx512,    ///< eight candidates per 512-bit register throughout, VPOPCNTQ for the joint counts
  Popcnt,    ///< the portable code compiled with the POPCNT instruction (x86-64-v2, any CPU since 2008)
};

/// Human-readable name: "portable", "avx2", "avx512-vpopcntdq", "popcnt".
const char* pathName(Path path);
/// Empty when this CPU can run `path`, else why not (e.g. "CPU lacks avx512vpopcntdq").
std::string unsupportedReason(Path path);
/// The paths this CPU can run, portable first, then by speed.
std::vector<Path> availablePaths();
/// The fastest available path, chosen once at start-up.
Path selectedPath();

/// Windows with at most this many samples are bit-sliced: two h-bit planes fit in 42 bits.
constexpr size_t kMaxPackedHorizon = 21;
/// Bins per variable held in the 64-bit word (a 2-bit label per sample); a variable with
/// more bins in a window, or a bin value from kPresenceBins up, is kept in the window's
/// overflow list instead.
constexpr size_t kSlots = 4;
/// Bit offset of the high label plane in the word.
constexpr unsigned kHighPlaneShift = 21;
/// Bit offset of the set of bins present, and the bins it can name (0..15, the quantizer's most).
constexpr unsigned kPresenceShift = 42;
constexpr unsigned kPresenceBins = 16;
/// Windows per block (the AVX-512 lanes).
constexpr size_t kLanes = 8;

/// The marginal terms S_k are stored as round(S_k * scale) in 8 bits; scale is the largest
/// power of two (at most 64) with h log2 h * scale <= 255, so |S_k - q_k / scale| <= 1 / (2 scale).
double quantisationScale(size_t horizon);

/// Blocks per chunk of WindowBlocks by default: 128 blocks of 8 windows (1 024 windows, at 107
/// variables 876 KB of words), a chunk allocated once and never moved.
constexpr size_t kChunkBlocks = 128;

/// Packed bit-plane storage of windows of one shape, structure of arrays in blocks of
/// kLanes windows. Per window and variable:
///   - one 64-bit word. Each sample j has a 2-bit label, the rank of its bin among the bins
///     present in the variable (0 = the lowest bin present); bit j of the low plane (bits
///     0..20) is the label's bit 0, bit j of the high plane (bits 21..41) its bit 1. Bits
///     42..57 are the set of bins present (bit b = bin b), from which the labels give the
///     bins back. So the position mask of the label-t bin is s0 = ~(L | H), s1 = L & ~H,
///     s2 = H & ~L, s3 = L & H (within the h bits), and all-zero planes mean a constant
///     variable. Bit 63 set = more than kSlots bins or a bin >= kPresenceBins: the variable
///     is in the window's overflow list;
///   - one byte: the quantised marginal term (see quantisationScale), for the lower bound.
/// Per window also a 4-byte offset into the overflow lists. That is 9 bytes per variable
/// plus 4 (967 bytes at 107 variables), plus the rare overflow lists, and it is the whole
/// window: window() gives back the unpacked form, bins included.
///
/// The blocks are held in chunks of chunkBlocks() blocks, each allocated once at its full
/// size and never moved or copied: appending a window copies no stored one, whatever the
/// count (only the list of chunks grows, 56 bytes per chunk of 1 024 windows). Each chunk holds
/// its windows' overflow lists, so their growth and compaction copy at most one chunk's
/// lists. Window i is in chunk i / chunkWindows(), block (i % chunkWindows()) / kLanes of
/// it; a word for block b of a chunk, variable k, lane l is at words[(b * variables + k) * kLanes + l]
/// of the chunk's View. At most one empty chunk is kept past the last window (so that
/// windows coming and going at a chunk's edge do not allocate every time).
class WindowBlocks {
 public:
  /// `chunkBlocks` >= 1: blocks per chunk (kChunkBlocks; tests use small chunks).
  WindowBlocks(size_t variables, size_t horizon, size_t chunkBlocks = kChunkBlocks);

  size_t size() const { return count_; }
  size_t blocks() const { return (count_ + kLanes - 1) / kLanes; }
  size_t variables() const { return variables_; }
  size_t horizon() const { return horizon_; }
  size_t chunkBlocks() const { return chunkBlocks_; }
  size_t chunkWindows() const { return chunkBlocks_ * kLanes; }
  /// Chunks holding windows (the last one partly filled).
  size_t chunks() const { return (blocks() + chunkBlocks_ - 1) / chunkBlocks_; }
  /// Blocks in use in chunk `chunk` (chunkBlocks() for all but the last).
  size_t blocksIn(size_t chunk) const { return std::min(chunkBlocks_, blocks() - chunk * chunkBlocks_); }
  /// Appends `window` (same shape, horizon <= kMaxPackedHorizon) as window size().
  void append(const ExperienceWindow& window);
  /// Appends window `index` of `other` (same shape), copied packed.
  void appendFrom(const WindowBlocks& other, size_t index);
  /// Moves the last window to `index` and drops the last place.
  void moveLastTo(size_t index);
  /// Bytes held per stored window (words, quantised marginals, overflow offsets and lists).
  double bytesPerWindow() const;
  /// Window `index` unpacked: equal to the appended window (bins, marginals, masks).
  ExperienceWindow window(size_t index) const;
  /// The bin of sample `j` of variable `k` of window `index`.
  uint8_t bin(size_t index, size_t k, size_t j) const;
  /// The present bins of variable `k` of window `index` in bin order: their position
  /// masks and bin values (up to kMaxPackedHorizon of each); returns how many.
  size_t masksOf(size_t index, size_t k, uint64_t* masks, uint8_t* bins) const;

  /// Plain view of one chunk, handed to the instruction-set specific code (block indices
  /// given with it count within the chunk). Valid until the next append or move.
  struct View {
    uint32_t variables = 0;
    uint32_t horizon = 0;
    const uint64_t* words = nullptr;
    const uint8_t* quantised = nullptr;
    /// Per window: offset into overflowData, or UINT32_MAX when it has no overflow.
    const uint32_t* overflowStart = nullptr;
    /// Per overflowing window: for each overflowing variable in order, 1 count word then
    /// per bin (bin order) its position mask | bin << 24. The word before the start is
    /// the list's length.
    const uint32_t* overflowData = nullptr;
  };
  /// The view of chunk `chunk` (< chunks(), or 0 while empty).
  View view(size_t chunk = 0) const;

 private:
  /// One chunk: chunkBlocks blocks of words, quantised marginals and overflow offsets, and
  /// the overflow lists of its windows.
  struct Chunk {
    std::unique_ptr<uint64_t[]> words;
    std::unique_ptr<uint8_t[]> quantised;
    std::unique_ptr<uint32_t[]> overflowStart;  // per lane of every block
    std::vector<uint32_t> overflowData;
    size_t overflowLive = 0;  // words of overflowData that live windows refer to
  };
  /// Where window `index` is: its chunk, and the offset of its lane's variable-0 word in
  /// the chunk's words (variable k is kLanes * k further on); its place within the chunk.
  struct Place {
    size_t chunk, word, window;
  };
  Place placeOf(size_t index) const;
  /// A place for window count_, a new block zeroed (and a chunk allocated) when needed.
  Place appendPlace();
  void appendOverflow(Chunk& chunk, size_t window, const uint32_t* list, size_t length);
  void dropOverflow(Chunk& chunk, size_t window);
  static void compactOverflow(Chunk& chunk, size_t windows);

  size_t variables_;
  size_t horizon_;
  size_t chunkBlocks_;
  size_t count_ = 0;
  std::vector<Chunk> chunks_;  // chunks_.size() <= chunks() + 1
  size_t overflowLive_ = 0;    // sum of the chunks' overflowLive
};

/// The query side of a search, expanded once: per variable the position mask of every
/// bin present (bin order), the cached marginal term S_X, the mask index of each sample
/// (for the pair-counting branch) and the quantised marginal for the lower bound.
class ExpandedQuery {
 public:
  /// `window` must have horizon <= kMaxPackedHorizon.
  explicit ExpandedQuery(const ExperienceWindow& window);
  /// Window `index` of `stored`, read packed (the same query as from its unpacked window).
  ExpandedQuery(const WindowBlocks& stored, size_t index);
  ExpandedQuery(ExpandedQuery&&) noexcept = default;
  ExpandedQuery(const ExpandedQuery&) = delete;  // the view points into the object's own arrays
  ExpandedQuery& operator=(const ExpandedQuery&) = delete;

  size_t variables() const { return variables_; }
  size_t horizon() const { return horizon_; }

  struct View {
    uint32_t variables = 0;
    uint32_t horizon = 0;
    uint64_t fullMask = 0;  ///< the h low bits set
    bool wide = false;      ///< some variable has na * kSlots > 2h bins (pair counting possible)
    double horizonAsDouble = 0.0;
    double variablesAsDouble = 0.0;
    double logHorizon = 0.0;              ///< log2(h)
    const double* clogc = nullptr;        ///< c log2 c, c = 0..h
    const double* delta = nullptr;        ///< (c+1) log2(c+1) - c log2 c
    const uint8_t* binCount = nullptr;    ///< bins present per variable (na)
    const uint32_t* maskStart = nullptr;  ///< variables + 1 offsets into masks
    const uint64_t* masks = nullptr;
    const uint8_t* maskCount = nullptr;  ///< popcount of each mask (indexed as masks)
    const double* marginal = nullptr;    ///< S_X per variable
    const uint8_t* sampleBin = nullptr;  ///< [k * kMaxPackedHorizon + j]: index of the mask holding sample j
    const uint8_t* quantised = nullptr;  ///< quantised S_X per variable
  };
  const View& view() const { return view_; }

 private:
  /// `masksOf(k, masks)` writes variable k's masks in bin order and returns their number.
  template <class MasksOf>
  void expand(MasksOf masksOf);

  size_t variables_ = 0;
  size_t horizon_ = 0;
  std::vector<double> delta_;
  std::vector<uint8_t> binCount_;
  std::vector<uint32_t> maskStart_;
  std::vector<uint64_t> masks_;
  std::vector<uint8_t> maskCount_;
  std::vector<double> marginal_;
  std::vector<uint8_t> sampleBin_;
  std::vector<uint8_t> quantised_;
  View view_;
};

/// Distances of the query to the kLanes windows of block `block` of the chunk `stored`
/// (lanes past size() give unspecified values). `scratch` holds 2 * kLanes * variables doubles.
void blockDistances(Path path, const ExpandedQuery& query, const WindowBlocks::View& stored, size_t block,
                    double distances[kLanes], double* scratch);
/// Per lane of the block: sum over variables of |q_X,k - q_Y,k| (quantised marginals).
void blockMarginalGaps(const ExpandedQuery& query, const WindowBlocks::View& stored, size_t block,
                       uint32_t gaps[kLanes]);

/// Convenience: the distance between two windows through `path` (expands `a`, packs `b`).
double distance(Path path, const ExperienceWindow& a, const ExperienceWindow& b);

}  // namespace eiha::core::kernel
