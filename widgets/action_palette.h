#pragma once

#include <QColor>
#include <QString>

namespace eiha::widgets {

/// The colours every view uses for the robot's actions, the two games and
/// experience values, so that a colour means the same thing everywhere.
/// Stateless; callable from any thread.
class ActionPalette {
 public:
  /// Colour of an action by its index 0..10 (core::ActionId order); grey for anything else (no action).
  static QColor actionColour(int actionIndex);
  /// Colour of a game: 0 = peek-a-boo, 1 = drumming; grey otherwise.
  static QColor behaviourColour(int behaviour);
  /// A perceptually ordered blue-to-yellow colour for `value` within [lo, hi] (clamped).
  static QColor valueColour(double value, double lo, double hi);
  /// Black or white, whichever reads better on `background`.
  static QColor textColourOn(const QColor& background);
};

}  // namespace eiha::widgets
