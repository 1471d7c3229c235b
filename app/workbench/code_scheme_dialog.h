#pragma once

#include <vector>

#include <QDialog>
#include <QStringList>

#include "sessions/coding_dao.h"

class QLabel;
class QTableWidget;

namespace eiha::app {

/// Edits a study's coding scheme (ethogram): one row per code with its key,
/// name, kind (state: its key starts and stops it; point: an instant) and
/// colour. OK is refused, with the reason shown, for an empty or repeated
/// name, a repeated key or a key the Code mode already uses. GUI thread only.
class CodeSchemeDialog : public QDialog {
  Q_OBJECT
 public:
  /// `reservedKeys`: key sequences (QKeySequence::NativeText) of the mode's own bindings.
  CodeSchemeDialog(const std::vector<sessions::Code>& codes, const QStringList& reservedKeys,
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
  QStringList reserved_;
};

}  // namespace eiha::app
