#include "app/workbench/link_video_dialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

#include "app/workbench/code_page.h"
#include "app/workbench/code_session.h"

namespace eiha::app {

namespace {
constexpr int kOffsetLimit_ms = 24 * 3600 * 1000;  // a day either way
}

LinkVideoDialog::LinkVideoDialog(CodePage* page, QWidget* parent) : QDialog(parent), page_(page) {
  setObjectName(QStringLiteral("linkVideoDialog"));
  setWindowTitle(tr("Link external video to trial %1").arg(page->trialId()));
  path_ = new QLineEdit(this);
  path_->setObjectName(QStringLiteral("linkVideoPath"));
  path_->setPlaceholderText(tr("video file (e.g. a room camera's recording)"));
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString file =
        QFileDialog::getOpenFileName(this, tr("External video"), QFileInfo(path_->text()).path(),
                                     tr("Videos (*.mp4 *.avi *.mov *.mkv *.m4v *.webm);;All files (*)"));
    if (!file.isEmpty()) path_->setText(file);
  });
  auto* fileRow = new QHBoxLayout;
  fileRow->addWidget(path_, 1);
  fileRow->addWidget(browse);
  label_ = new QLineEdit(this);
  label_->setObjectName(QStringLiteral("linkVideoLabel"));
  label_->setPlaceholderText(tr("what it shows, e.g. room camera (optional)"));
  offset_ = new QSpinBox(this);
  offset_->setObjectName(QStringLiteral("linkVideoOffset"));
  offset_->setRange(-kOffsetLimit_ms, kOffsetLimit_ms);
  offset_->setSuffix(tr(" ms"));
  offset_->setGroupSeparatorShown(true);
  if (const auto& link = page->externalLink()) {
    if (page->session()) path_->setText(QString::fromStdString(page->session()->store().absoluteVideoPath(*link)));
    label_->setText(QString::fromStdString(link->label));
    offset_->setValue(static_cast<int>(std::clamp<int64_t>(link->offset_ms, -kOffsetLimit_ms, kOffsetLimit_ms)));
  }
  auto* help = new QLabel(tr("The offset is the trial time at which the video starts: trial time = video time + "
                             "offset (negative if the video started before the trial). If unknown, leave 0 and "
                             "align it in Code mode: put the playhead on an event in a recorded camera, then press "
                             "Alt+Left / Alt+Right until the external video shows the same moment (one of its frames "
                             "per press, stored at once)."),
                          this);
  help->setWordWrap(true);
  problem_ = new QLabel(this);
  problem_->setObjectName(QStringLiteral("linkVideoProblem"));
  problem_->setStyleSheet(QStringLiteral("color: #b00020"));
  problem_->setWordWrap(true);
  problem_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  problem_->hide();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Link"));
  connect(buttons, &QDialogButtonBox::accepted, this, &LinkVideoDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &LinkVideoDialog::reject);

  auto* form = new QFormLayout;
  form->addRow(tr("Video file:"), fileRow);
  form->addRow(tr("Shows:"), label_);
  form->addRow(tr("Offset:"), offset_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(help);
  layout->addWidget(problem_);
  layout->addStretch(1);
  layout->addWidget(buttons);
  resize(560, sizeHint().height());
}

QString LinkVideoDialog::problem() const { return problem_->text(); }

void LinkVideoDialog::accept() {
  const QString path = path_->text().trimmed();
  QString why;
  if (path.isEmpty())
    why = tr("Choose the video file to link.");
  else if (!page_->linkVideo(path, offset_->value(), label_->text()))
    why = page_->lastError();
  problem_->setText(why);
  problem_->setVisible(!why.isEmpty());
  if (why.isEmpty()) {
    QDialog::accept();
    return;
  }
  // The wrapped reason may need more lines than the dialog has room for: grow to fit.
  layout()->activate();
  resize(width(), std::max(height(), heightForWidth(width())));
}

}  // namespace eiha::app
