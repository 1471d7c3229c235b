#pragma once
// What a widget was asked to repaint, for tests of views that repaint only what changed.

#include <QEvent>
#include <QObject>
#include <QPaintEvent>
#include <QRegion>

namespace eiha::testing {

/// Installed as an event filter: the union of the regions of the paint events seen.
struct PaintedRegion : QObject {
  QRegion region;
  bool eventFilter(QObject*, QEvent* event) override {
    if (event->type() == QEvent::Paint) region += static_cast<QPaintEvent*>(event)->region();
    return false;
  }
};

}  // namespace eiha::testing
