#pragma once

#include <vector>

#include <QDialog>

#include <QString>

#include "app/workbench/key_binding.h"

class QTableWidget;

namespace eiha::app {

/// Help > Keyboard shortcuts: every key of the window, of the Run mode and of
/// the Code mode (its fixed keys and the study's scheme keys), one row per
/// binding, grouped by where it acts. GUI thread only.
class KeyboardShortcutsDialog : public QDialog {
  Q_OBJECT
 public:
  /// Bindings of one place ("Window", "Run mode", "Code mode").
  struct Group {
    QString where;
    std::vector<KeyBinding> keys;
  };
  explicit KeyboardShortcutsDialog(const std::vector<Group>& groups, QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }

 private:
  QTableWidget* table_;
};

}  // namespace eiha::app
