#pragma once

#include <vector>

#include <QDialog>

#include "app/workbench/key_binding.h"
#include "sessions/coding_dao.h"

class QLabel;
class QTableWidget;

namespace eiha::app {

/// Edits a study's coding scheme (ethogram): one row per code with its key,
/// name, kind (state: its key starts and stops it; point: an instant) and
/// colour. OK is refused, with the reason shown, for an empty or repeated
/// name, a repeated key or a key the Code mode or the window already uses
/// (the message names what that key does). GUI thread only.
class CodeSchemeDialog : public QDialog {
  Q_OBJECT
 public:
  /// `reservedKeys`: the mode's and the window's own bindings (keys as QKeySequence::NativeText).
  CodeSchemeDialog(const std::vector<sessions::Code>& codes, std::vector<KeyBinding> reservedKeys,
                   QWidget* parent = nullptr);
  /// The codes as edited, in row order (ids kept for existing codes, 0 for new ones).
  std::vector<sessions::Code> codes() const;
  /// Why the codes cannot be used ("" when they can).
  QString problem() const;
  QTableWidget* table() const { return table_; }

  void accept() override;

 private:
  void addRow(const sessions::Code& code);
  QTableWidget* table_;
  QLabel* problem_;
  std::vector<KeyBinding> reserved_;
};

}  // namespace eiha::app
