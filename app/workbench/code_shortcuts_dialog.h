#pragma once

#include <vector>

#include <QDialog>

#include "app/workbench/code_page.h"

class QTableWidget;

namespace eiha::app {

/// Help > Keyboard shortcuts: every key of the window and of the Code mode
/// (its fixed keys and the study's scheme keys), grouped. GUI thread only.
class KeyboardShortcutsDialog : public QDialog {
  Q_OBJECT
 public:
  KeyboardShortcutsDialog(const std::vector<CodeKeyBinding>& windowKeys, const std::vector<CodeKeyBinding>& codeKeys,
                          QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }

 private:
  QTableWidget* table_;
};

}  // namespace eiha::app
