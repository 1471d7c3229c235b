#pragma once

#include <QObject>
#include <QTimer>
#include <chrono>
#include <cstdint>

namespace eiha::sessions {

class Database;

/// Tells a window when other connections (other windows, other desks) changed
/// coded events, so it reloads them within a moment.
///
/// PostgreSQL: LISTEN eiha_annotation; the trigger annotation_notify sends the
/// trial id of every inserted, updated or deleted annotation once its
/// transaction commits, and the driver delivers it through the event loop
/// (typically within milliseconds). Notifications from this very connection are
/// not reported (the caller knows its own edits).
/// SQLite: there is no notification between processes, so it polls PRAGMA
/// data_version (SqlDialect::changeCounter) every pollInterval; the value
/// changes when another connection commits anything, and the trial is then
/// unknown (-1). PostgreSQL polls too if LISTEN fails.
///
/// Lives on the thread of `db` (GUI thread for a window); needs an event loop;
/// `db` must outlive it.
class AnnotationWatcher : public QObject {
  Q_OBJECT
 public:
  explicit AnnotationWatcher(Database& db, std::chrono::milliseconds pollInterval = std::chrono::milliseconds(250),
                             QObject* parent = nullptr);
  ~AnnotationWatcher() override;

  /// True when changes arrive by notification (PostgreSQL), false when polled (SQLite).
  bool notified() const { return notified_; }

 signals:
  /// Another connection changed coded events of `trialId` (-1: some trial, SQLite cannot tell which).
  void annotationsChanged(qint64 trialId);

 private:
  void poll();
  Database& db_;
  QTimer timer_;
  bool notified_ = false;
  QString lastVersion_;  ///< SqlDialect::changeCounter when last polled (null before the first poll)
};

}  // namespace eiha::sessions
