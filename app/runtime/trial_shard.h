#pragma once

#include <cstddef>
#include <string>

namespace eiha::app {

/// One of N disjoint, contiguous parts of an experiment's trial list
/// (`--shard I/N`, I from 1). Part I of a list of n trials is
/// [(I-1)·n/N, I·n/N): the parts are in list order, their sizes differ by at
/// most one, and their union is the whole list. A trial keeps its index and
/// seed whichever part it falls in.
struct TrialShard {
  int index = 1;  ///< 1-based
  int count = 1;  ///< 1 = the whole list

  /// "I/N" with 1 <= I <= N. Throws std::invalid_argument naming the text otherwise.
  static TrialShard parse(const std::string& text);
  size_t begin(size_t trials) const;  ///< first trial of this part
  size_t end(size_t trials) const;    ///< one past its last trial
  bool whole() const { return count == 1; }
  std::string text() const;  ///< "I/N"
};

}  // namespace eiha::app
