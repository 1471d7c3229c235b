#include "app/workbench/code_scheme_dialog.h"

#include <QColorDialog>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QPushButton>
#include <QSet>
#include <QTableWidget>
#include <QVBoxLayout>

namespace eiha::app {

namespace {
enum Column { KeyColumn, NameColumn, KindColumn, ColourColumn, ColumnCount };
constexpr int kIdRole = Qt::UserRole + 1;
}  // namespace

CodeSchemeDialog::CodeSchemeDialog(const std::vector<sessions::Code>& codes, std::vector<KeyBinding> reservedKeys,
                                   QWidget* parent)
    : QDialog(parent), reserved_(std::move(reservedKeys)) {
  setWindowTitle(tr("Coding scheme"));
  table_ = new QTableWidget(0, ColumnCount, this);
  table_->setHorizontalHeaderLabels({tr("Key"), tr("Name"), tr("Kind"), tr("Colour")});
  table_->horizontalHeader()->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
  table_->verticalHeader()->hide();
  for (const auto& c : codes) addRow(c);
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int column) {
    if (column != ColourColumn) return;
    QTableWidgetItem* item = table_->item(row, column);
    const QColor colour = QColorDialog::getColor(QColor(item->text()), this, tr("Colour of the code"));
    if (colour.isValid()) {
      item->setText(colour.name());
      item->setBackground(colour);
    }
  });
  auto* add = new QPushButton(tr("Add code"), this);
  auto* remove = new QPushButton(tr("Remove code"), this);
  connect(add, &QPushButton::clicked, this, [this] {
    sessions::Code code;
    code.colour = "#808080";
    code.name = tr("new code %1").arg(table_->rowCount() + 1).toStdString();
    addRow(code);
  });
  connect(remove, &QPushButton::clicked, this, [this] {
    if (table_->currentRow() >= 0) table_->removeRow(table_->currentRow());
  });
  problem_ = new QLabel(this);
  problem_->setObjectName(QStringLiteral("schemeProblem"));
  problem_->setStyleSheet(QStringLiteral("color: #b00020"));
  problem_->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &CodeSchemeDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &CodeSchemeDialog::reject);
  auto* rowButtons = new QHBoxLayout;
  rowButtons->addWidget(add);
  rowButtons->addWidget(remove);
  rowButtons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(
      new QLabel(tr("A state code's key starts and stops it at the playhead; a point code's key codes an instant. "
                    "Double-click a colour to change it."),
                 this));
  layout->addWidget(table_, 1);
  layout->addLayout(rowButtons);
  layout->addWidget(problem_);
  layout->addWidget(buttons);
  resize(560, 380);
}

void CodeSchemeDialog::addRow(const sessions::Code& code) {
  const int row = table_->rowCount();
  table_->insertRow(row);
  auto* key = new QTableWidgetItem(QString::fromStdString(code.key));
  key->setData(kIdRole, QVariant::fromValue<qlonglong>(code.id));
  table_->setItem(row, KeyColumn, key);
  table_->setItem(row, NameColumn, new QTableWidgetItem(QString::fromStdString(code.name)));
  auto* kind = new QComboBox(table_);
  kind->addItems({tr("state"), tr("point")});
  kind->setCurrentIndex(code.kind == sessions::CodeKind::Point ? 1 : 0);
  table_->setCellWidget(row, KindColumn, kind);
  auto* colour = new QTableWidgetItem(QString::fromStdString(code.colour));
  colour->setBackground(QColor(QString::fromStdString(code.colour)));
  colour->setFlags(colour->flags() & ~Qt::ItemIsEditable);
  table_->setItem(row, ColourColumn, colour);
}

std::vector<sessions::Code> CodeSchemeDialog::codes() const {
  std::vector<sessions::Code> codes;
  for (int row = 0; row < table_->rowCount(); ++row) {
    sessions::Code code;
    code.id = table_->item(row, KeyColumn)->data(kIdRole).toLongLong();
    const QKeySequence key(table_->item(row, KeyColumn)->text().trimmed());
    code.key = key.toString().toStdString();
    code.name = table_->item(row, NameColumn)->text().trimmed().toStdString();
    code.kind = qobject_cast<QComboBox*>(table_->cellWidget(row, KindColumn))->currentIndex() == 1
                    ? sessions::CodeKind::Point
                    : sessions::CodeKind::State;
    code.colour = table_->item(row, ColourColumn)->text().toStdString();
    code.position = row;
    codes.push_back(code);
  }
  return codes;
}

QString CodeSchemeDialog::problem() const {
  QSet<QString> names, keys;
  int row = 0;
  for (const sessions::Code& c : codes()) {
    ++row;
    const QString name = QString::fromStdString(c.name), key = QString::fromStdString(c.key);
    if (name.isEmpty()) return tr("Row %1: the code has no name.").arg(row);
    if (names.contains(name)) return tr("Row %1: the name \"%2\" is used twice.").arg(row).arg(name);
    names.insert(name);
    if (key.isEmpty()) continue;
    if (keys.contains(key)) return tr("Row %1: the key %2 is used twice.").arg(row).arg(key);
    const QString native = QKeySequence(key).toString(QKeySequence::NativeText);
    for (const KeyBinding& taken : reserved_) {
      const QStringList takenKeys = taken.keys.split(QStringLiteral(", "));
      if (takenKeys.contains(native) || takenKeys.contains(key))
        return tr("Row %1: %2 is already the key of \"%3\"; choose another key (Help > Keyboard shortcuts "
                  "lists them all).")
            .arg(row)
            .arg(native, taken.action);
    }
    keys.insert(key);
  }
  return {};
}

void CodeSchemeDialog::accept() {
  const QString why = problem();
  problem_->setText(why);
  if (why.isEmpty()) QDialog::accept();
}

}  // namespace eiha::app
