#include "core/stored_window.h"

#include <stdexcept>

namespace eiha::core {

StoredWindow::StoredWindow(ExperienceWindow window) : held_(std::make_unique<ExperienceWindow>(std::move(window))) {}

StoredWindow::StoredWindow(const StoredWindow& other)
    : held_(other.variables() || other.horizon() ? std::make_unique<ExperienceWindow>(other.unpacked()) : nullptr) {}

StoredWindow& StoredWindow::operator=(const StoredWindow& other) {
  if (this != &other) *this = StoredWindow(other);
  return *this;
}

size_t StoredWindow::variables() const { return held_ ? held_->variables() : store_ ? store_->variables() : 0; }

size_t StoredWindow::horizon() const { return held_ ? held_->horizon() : store_ ? store_->horizon() : 0; }

uint8_t StoredWindow::at(size_t k, size_t j) const {
  if (held_) return held_->at(k, j);
  if (!store_) throw std::out_of_range("the window is empty");
  return store_->bin(slot_, k, j);
}

ExperienceWindow StoredWindow::unpacked() const {
  if (held_) return *held_;
  if (store_) return store_->window(slot_);
  return ExperienceWindow();
}

kernel::ExpandedQuery StoredWindow::expanded() const {
  if (store_) return kernel::ExpandedQuery(*store_, slot_);
  if (!held_) throw std::invalid_argument("the window is empty");
  return kernel::ExpandedQuery(*held_);
}

}  // namespace eiha::core
