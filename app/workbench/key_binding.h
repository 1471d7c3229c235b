#pragma once

#include <QString>

namespace eiha::app {

/// One keyboard binding of the window or of a mode, for the shortcuts dialog,
/// the docs and the coding scheme's refusal of keys already taken.
struct KeyBinding {
  QString keys;    ///< as QKeySequence::NativeText writes them; several separated by ", "
  QString action;  ///< what the keys do
};

}  // namespace eiha::app
