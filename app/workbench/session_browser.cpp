#include "app/workbench/session_browser.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "sessions/database.h"
#include "sessions/trial_dao.h"

namespace eiha::app {

namespace {
QString learnedText(const std::optional<std::string>& outcomeJson) {
  if (!outcomeJson) return {};
  const QJsonObject outcome = QJsonDocument::fromJson(QByteArray::fromStdString(*outcomeJson)).object();
  QStringList learned;
  for (const auto& [key, label] : {std::pair{"peekaboo", "peek-a-boo"}, std::pair{"drumming", "drumming"}}) {
    const QJsonObject game = outcome.value(QLatin1String(key)).toObject();
    if (!game.value(QStringLiteral("learned")).toBool()) continue;
    const QJsonValue time = game.value(QStringLiteral("learning_time_s"));
    learned << (time.isDouble() ? QStringLiteral("%1 (%2 s)").arg(QLatin1String(label)).arg(time.toDouble(), 0, 'f', 1)
                                : QLatin1String(label));
  }
  return learned.isEmpty() ? QObject::tr("none") : learned.join(QStringLiteral(", "));
}

QString durationText(std::optional<int64_t> ms) {
  if (!ms) return {};
  const int64_t s = *ms / 1000;
  return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}
}  // namespace

SessionBrowser::SessionBrowser(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("sessionBrowser"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  list_ = new QTreeWidget(this);
  list_->setObjectName(QStringLiteral("trialList"));
  list_->setRootIsDecorated(false);
  list_->setAlternatingRowColors(true);
  list_->setSortingEnabled(true);
  list_->setHeaderLabels({tr("id"), tr("started (UTC)"), tr("study"), tr("participant"), tr("condition"),
                          tr("duration"), tr("status"), tr("learned")});
  list_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(status_);
  layout->addWidget(list_, 1);
  connect(list_, &QTreeWidget::itemActivated, this,
          [this](QTreeWidgetItem* item) { emit trialActivated(item->data(IdColumn, Qt::UserRole).toLongLong()); });
}

void SessionBrowser::refresh(const QString& databasePath) {
  databasePath_ = databasePath;
  list_->clear();
  if (databasePath.isEmpty() || !QFileInfo::exists(databasePath)) {
    status_->setText(tr("No database yet at %1: it is created when the first trial starts.").arg(databasePath));
    return;
  }
  sessions::Database database;
  sessions::StoreOptions options;
  options.recoverInterrupted = false;  // the recorder of a running trial may be alive in this process
  const sessions::OpenResult opened = database.open(databasePath.toStdString(), options);
  if (!opened.ok()) {
    status_->setText(tr("Cannot open %1: %2").arg(databasePath, QString::fromStdString(opened.message)));
    return;
  }
  std::vector<sessions::TrialSummary> summaries;
  try {
    summaries = sessions::TrialDao(database.connection()).summaries();
  } catch (const std::exception& error) {
    status_->setText(tr("Cannot read the trials of %1: %2").arg(databasePath, QString::fromUtf8(error.what())));
    return;
  }
  list_->setSortingEnabled(false);
  for (const sessions::TrialSummary& summary : summaries) {
    const sessions::TrialRow& trial = summary.trial;
    auto* item = new QTreeWidgetItem(list_);
    item->setData(IdColumn, Qt::DisplayRole, QVariant::fromValue<qlonglong>(trial.id));
    item->setData(IdColumn, Qt::UserRole, QVariant::fromValue<qlonglong>(trial.id));
    item->setText(StartedColumn, QString::fromStdString(trial.startedAt).left(19).replace('T', ' '));
    item->setText(StudyColumn, QString::fromStdString(trial.study));
    item->setText(ParticipantColumn, QString::fromStdString(trial.participant));
    item->setText(ConditionColumn, QString::fromStdString(trial.condition));
    item->setText(DurationColumn, durationText(summary.duration_ms));
    item->setText(StatusColumn, QString::fromStdString(trial.status));
    item->setText(LearnedColumn, learnedText(trial.outcomeJson));
    if (trial.status == "interrupted") {
      item->setForeground(StatusColumn, QColor(0xb0, 0x60, 0x00));
      item->setToolTip(StatusColumn, tr("The recording stopped without an end (crash or power loss); "
                                        "everything recorded up to then is kept."));
    }
  }
  list_->setSortingEnabled(true);
  list_->sortByColumn(IdColumn, Qt::DescendingOrder);
  status_->setText(tr("%n trial(s) in %1", "", static_cast<int>(summaries.size())).arg(databasePath));
}

int SessionBrowser::trialCount() const { return list_->topLevelItemCount(); }

QString SessionBrowser::text(qint64 trialId, Column column) const {
  for (int i = 0; i < list_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = list_->topLevelItem(i);
    if (item->data(IdColumn, Qt::UserRole).toLongLong() == trialId) return item->text(column);
  }
  return {};
}

void SessionBrowser::select(qint64 trialId) {
  for (int i = 0; i < list_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = list_->topLevelItem(i);
    if (item->data(IdColumn, Qt::UserRole).toLongLong() == trialId) list_->setCurrentItem(item);
  }
}

}  // namespace eiha::app
