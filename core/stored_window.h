#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "core/distance_kernel.h"
#include "core/experience_window.h"

namespace eiha::core {

/// An experience's window, held in one form only: unpacked (an ExperienceWindow) until a
/// LinearScanSearch stores it, from then on as its packed record in the search's
/// kernel::WindowBlocks (9 bytes per variable: 967 bytes at 107 variables and h = 20), the
/// only copy. Reading a packed window derives the unpacked one from the record, equal to
/// the original (bins, marginals, masks). The storage is shared, so a packed window stays
/// readable after its search is gone; a copy is unpacked. The search moves records within
/// its storage and takes the window over or hands it back through a const experience: the
/// window's value never changes, only where it is held.
class StoredWindow {
 public:
  StoredWindow() = default;
  /// Implicit, so that `experience.window = ExperienceWindow(...)` reads as before.
  StoredWindow(ExperienceWindow window);  // NOLINT(google-explicit-constructor)
  StoredWindow(const StoredWindow& other);
  StoredWindow& operator=(const StoredWindow& other);
  StoredWindow(StoredWindow&&) noexcept = default;
  StoredWindow& operator=(StoredWindow&&) noexcept = default;

  size_t variables() const;
  size_t horizon() const;
  /// Bin of sample j of variable k (see ExperienceWindow::at).
  uint8_t at(size_t k, size_t j) const;
  /// The window unpacked (a copy when held unpacked).
  ExperienceWindow unpacked() const;
  operator ExperienceWindow() const { return unpacked(); }  // NOLINT(google-explicit-constructor)
  /// The unpacked window when it is held unpacked, else null.
  const ExperienceWindow* held() const { return held_.get(); }
  bool isPacked() const { return store_ != nullptr; }
  /// The window expanded as a kernel query, from whichever form holds it.
  kernel::ExpandedQuery expanded() const;

 private:
  friend class LinearScanSearch;

  mutable std::unique_ptr<ExperienceWindow> held_;             // null while packed (or empty)
  mutable std::shared_ptr<const kernel::WindowBlocks> store_;  // set while packed
  mutable size_t slot_ = 0;                                    // the record's index in store_
};

}  // namespace eiha::core
