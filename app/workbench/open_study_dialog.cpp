#include "app/workbench/open_study_dialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <stdexcept>

#include "sessions/store_location.h"

namespace eiha::app {

OpenStudyDialog::OpenStudyDialog(const QString& current, QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("openStudyDialog"));
  setWindowTitle(tr("Open a study database"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("A study database file, or a lab's PostgreSQL database as "
                                  "<tt>postgresql://user@host[:port]/dbname</tt> (its password comes from "
                                  "~/.pgpass or PGPASSWORD)."),
                               this));
  auto* line = new QHBoxLayout;
  edit_ = new QLineEdit(current, this);
  edit_->setObjectName(QStringLiteral("studyLocation"));
  edit_->setPlaceholderText(tr("study.sqlite or postgresql://user@host/dbname"));
  auto* browse = new QPushButton(tr("Browse…"), this);
  line->addWidget(edit_, 1);
  line->addWidget(browse);
  layout->addLayout(line);
  problem_ = new QLabel(this);
  problem_->setObjectName(QStringLiteral("studyLocationProblem"));
  problem_->setWordWrap(true);
  problem_->setStyleSheet(QStringLiteral("QLabel { color: #b00020; }"));
  layout->addWidget(problem_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &OpenStudyDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &OpenStudyDialog::reject);
  connect(browse, &QPushButton::clicked, this, &OpenStudyDialog::browse);
  connect(edit_, &QLineEdit::textChanged, problem_, &QLabel::clear);
}

QString OpenStudyDialog::location() const { return edit_->text().trimmed(); }

void OpenStudyDialog::accept() {
  try {
    sessions::StoreLocation::parse(location().toStdString());
  } catch (const std::invalid_argument& error) {
    problem_->setText(QString::fromUtf8(error.what()));
    // The wrapped message may need more lines than the dialog has room for: grow to fit.
    layout()->activate();
    resize(width(), std::max(height(), heightForWidth(width())));
    return;
  }
  QDialog::accept();
}

void OpenStudyDialog::browse() {
  const QString start =
      sessions::StoreLocation::looksLikeUrl(location().toStdString()) ? QString() : QFileInfo(location()).path();
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a study database"), start,
                                                    tr("Study databases (*.sqlite *.db);;All files (*)"));
  if (!path.isEmpty()) edit_->setText(path);
}

}  // namespace eiha::app
