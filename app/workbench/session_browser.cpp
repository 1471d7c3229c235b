#include "app/workbench/session_browser.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QHeaderView>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QTreeWidget>
#include <QThread>
#include <QVBoxLayout>

#include <memory>
#include <utility>
#include <vector>

#include "sessions/database.h"
#include "sessions/store_location.h"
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

/// What a loader read: the trials, or why it could not.
struct SessionBrowser::Listing {
  QString databasePath;
  std::vector<sessions::TrialSummary> summaries;
  QString problem;         ///< empty when the list was read
  int recoveredTrials = 0; ///< trials this open marked interrupted
};

SessionBrowser::~SessionBrowser() {
  for (const QPointer<QThread>& loader : loaders_)
    if (loader) loader->wait();
}

std::vector<SessionBrowser*> SessionBrowser::views() {
  std::vector<SessionBrowser*> views{this};
  for (const QPointer<SessionBrowser>& mirror : mirrors_)
    if (mirror) views.push_back(mirror);
  return views;
}

void SessionBrowser::mirror(SessionBrowser* source) {
  source_ = source;
  if (source) source->mirrors_.append(this);
}

void SessionBrowser::refresh(const QString& databasePath) {
  if (source_) {
    source_->refresh(databasePath);
    return;
  }
  const int generation = ++generation_;
  const bool onServer = sessions::StoreLocation::looksLikeUrl(databasePath.toStdString());
  const bool missing = databasePath.isEmpty() || (!onServer && !QFileInfo::exists(databasePath));
  for (SessionBrowser* view : views()) {
    view->databasePath_ = databasePath;
    view->loading_ = !missing;
    if (!missing) {
      view->status_->setText(tr("Reading %1...").arg(databasePath));
      continue;
    }
    view->list_->clear();
    view->status_->setText(tr("No database yet at %1: it is created when the first trial starts.").arg(databasePath));
    view->pendingSelection_.reset();
    emit view->listed(0);
  }
  if (missing) return;
  QPointer<SessionBrowser> self(this);
  QThread* loader = QThread::create([self, databasePath, generation] {
    auto listing = std::make_shared<Listing>();
    listing->databasePath = databasePath;
    sessions::Database database;
    // Crash recovery as in the command line: trials whose recorder is gone become
    // interrupted; one still recorded (by this process or another) keeps its lock.
    const sessions::OpenResult opened = database.open(databasePath.toStdString());
    if (!opened.ok()) {
      listing->problem = tr("Cannot open %1: %2").arg(databasePath, QString::fromStdString(opened.message));
    } else {
      listing->recoveredTrials = opened.recoveredTrials;
      try {
        listing->summaries = sessions::TrialDao(database.connection()).summaries();
      } catch (const std::exception& error) {
        listing->problem =
            tr("Cannot read the trials of %1: %2").arg(databasePath, QString::fromUtf8(error.what()));
      }
    }
    QMetaObject::invokeMethod(
        qApp,
        [self, listing, generation] {
          if (!self) return;
          if (self->generation_ != generation) {  // a newer refresh is under way: it reports this one's recovery
            self->unreportedRecoveries_ += listing->recoveredTrials;
            return;
          }
          listing->recoveredTrials += std::exchange(self->unreportedRecoveries_, 0);
          for (SessionBrowser* view : self->views()) {
            view->loading_ = false;
            view->showListing(*listing);
          }
        },
        Qt::QueuedConnection);
  });
  loader->setObjectName(QStringLiteral("trial-list-loader"));
  connect(loader, &QThread::finished, loader, &QObject::deleteLater);
  loaders_.removeAll(QPointer<QThread>());
  loaders_.append(loader);
  loader->start();
}

void SessionBrowser::showListing(const Listing& listing) {
  list_->clear();
  if (!listing.problem.isEmpty()) {
    status_->setText(listing.problem);
    pendingSelection_.reset();
    emit listed(0);
    return;
  }
  const std::vector<sessions::TrialSummary>& summaries = listing.summaries;
  list_->setSortingEnabled(false);
  QList<QTreeWidgetItem*> items;  // added at once: one layout of the list, not one per trial
  items.reserve(static_cast<qsizetype>(summaries.size()));
  for (const sessions::TrialSummary& summary : summaries) {
    const sessions::TrialRow& trial = summary.trial;
    auto* item = new QTreeWidgetItem();
    items.append(item);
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
  list_->addTopLevelItems(items);
  list_->setSortingEnabled(true);
  list_->sortByColumn(IdColumn, Qt::DescendingOrder);
  QString status = tr("%n trial(s) in %1", "", static_cast<int>(summaries.size())).arg(listing.databasePath);
  if (listing.recoveredTrials > 0)
    status += tr("; %n trial(s) found still running after a crash, now marked interrupted", "",
                 listing.recoveredTrials);
  status_->setText(status);
  if (pendingSelection_) selectNow(*pendingSelection_);
  pendingSelection_.reset();
  emit listed(static_cast<int>(summaries.size()));
}

QString SessionBrowser::statusText() const { return status_->text(); }

int SessionBrowser::trialCount() const { return list_->topLevelItemCount(); }

QString SessionBrowser::text(qint64 trialId, Column column) const {
  for (int i = 0; i < list_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = list_->topLevelItem(i);
    if (item->data(IdColumn, Qt::UserRole).toLongLong() == trialId) return item->text(column);
  }
  return {};
}

void SessionBrowser::select(qint64 trialId) {
  if (loading_)
    pendingSelection_ = trialId;
  else
    selectNow(trialId);
}

void SessionBrowser::selectNow(qint64 trialId) {
  for (int i = 0; i < list_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = list_->topLevelItem(i);
    if (item->data(IdColumn, Qt::UserRole).toLongLong() == trialId) list_->setCurrentItem(item);
  }
}

}  // namespace eiha::app
