#pragma once

#include <QString>
#include <QWidget>

class QLabel;
class QTreeWidget;

namespace eiha::app {

/// The trials of the open study database: id, date, study, participant,
/// condition, duration, status (complete, aborted, interrupted, running) and
/// the behaviours learned. Interrupted trials stay listed and openable.
/// Reads through the sessions layer on the GUI thread (one summary query).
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

  /// Re-reads the trial list of the database; shows an error naming the file when it cannot be opened.
  void refresh(const QString& databasePath);
  void refresh() { refresh(databasePath_); }
  const QString& databasePath() const { return databasePath_; }
  /// Number of trials listed.
  int trialCount() const;
  /// The text of a column for the trial with this id ("" if not listed).
  QString text(qint64 trialId, Column column) const;
  /// Selects a trial's row.
  void select(qint64 trialId);

 signals:
  /// A trial was chosen (double click or Enter).
  void trialActivated(qint64 trialId);

 private:
  QTreeWidget* list_;
  QLabel* status_;
  QString databasePath_;
};

}  // namespace eiha::app
