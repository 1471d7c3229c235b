#include "app/workbench/code_shortcuts_dialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

namespace eiha::app {

KeyboardShortcutsDialog::KeyboardShortcutsDialog(const std::vector<Group>& groups, QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("keyboardShortcuts"));
  setWindowTitle(tr("Keyboard shortcuts"));
  table_ = new QTableWidget(0, 3, this);
  table_->setObjectName(QStringLiteral("shortcuts"));
  table_->setHorizontalHeaderLabels({tr("Where"), tr("Keys"), tr("Action")});
  table_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto add = [this](const QString& where, const std::vector<KeyBinding>& keys) {
    for (const KeyBinding& key : keys) {
      const int row = table_->rowCount();
      table_->insertRow(row);
      table_->setItem(row, 0, new QTableWidgetItem(where));
      table_->setItem(row, 1, new QTableWidgetItem(key.keys));
      table_->setItem(row, 2, new QTableWidgetItem(key.action));
    }
  };
  for (const Group& group : groups) add(group.where, group.keys);
  table_->resizeColumnsToContents();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table_, 1);
  layout->addWidget(buttons);
  resize(640, 620);
}

}  // namespace eiha::app
