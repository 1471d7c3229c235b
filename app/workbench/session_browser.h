#pragma once

#include <QList>
#include <QPointer>
#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

class QLabel;
class QThread;
class QTreeWidget;

namespace eiha::app {

/// The trials of the open study database: id, date, study, participant,
/// condition, duration, status (complete, aborted, interrupted, running) and
/// the behaviours learned. Interrupted trials stay listed and openable.
/// The database is opened and read on a loader thread (the open's integrity
/// check reads the whole file), so the window never waits for it; opening it
/// also runs the crash recovery, as the command line does: a trial whose
/// recorder is gone (crash, power loss) becomes `interrupted`, while a trial
/// this or another process is still recording is left alone (RecorderLock).
/// GUI thread only.
class SessionBrowser : public QWidget {
  Q_OBJECT
 public:
  enum Column {
    IdColumn,
    StartedColumn,
    StudyColumn,
    ParticipantColumn,
    ConditionColumn,
    DurationColumn,
    StatusColumn,
    LearnedColumn,
    ColumnCount
  };

  explicit SessionBrowser(QWidget* parent = nullptr);
  /// Waits for a loader still reading.
  ~SessionBrowser() override;

  /// Re-reads the trial list of the database in the background (recovering
  /// crashed trials), then emits listed(); shows an error naming the file when
  /// it cannot be opened. The list shown meanwhile is the previous one.
  void refresh(const QString& databasePath);
  void refresh() { refresh(databasePath_); }
  const QString& databasePath() const { return databasePath_; }
  /// Whether a refresh is still reading.
  bool isLoading() const { return loading_; }
  /// The status line above the list ("3 trial(s) in ...", or why the file cannot be read).
  QString statusText() const;
  /// Number of trials listed.
  int trialCount() const;
  /// The text of a column for the trial with this id ("" if not listed).
  QString text(qint64 trialId, Column column) const;
  /// Selects a trial's row (once the list being read arrives, if a refresh is under way).
  void select(qint64 trialId);
  /// From now on shows the lists `source` reads instead of reading the study
  /// itself (refresh() is passed on to it): two views of one study open it once,
  /// so its crash recovery runs once and both report it.
  void mirror(SessionBrowser* source);

 signals:
  /// A refresh finished: the list shows `trials` trials (0 when the file could not be read).
  void listed(int trials);
  /// A trial was chosen (double click or Enter).
  void trialActivated(qint64 trialId);

 private:
  struct Listing;
  void showListing(const Listing& listing);
  void selectNow(qint64 trialId);
  /// This browser and the ones mirroring it.
  std::vector<SessionBrowser*> views();

  QTreeWidget* list_;
  QLabel* status_;
  QString databasePath_;
  bool loading_ = false;
  int generation_ = 0;                  // of the latest refresh; older results are ignored
  std::optional<qint64> pendingSelection_;
  int unreportedRecoveries_ = 0;        // recovered by a superseded refresh, shown with the next list
  QPointer<SessionBrowser> source_;     // the browser whose lists this one shows (mirror())
  QList<QPointer<SessionBrowser>> mirrors_;
  QList<QPointer<QThread>> loaders_;
};

}  // namespace eiha::app
