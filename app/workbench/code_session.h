#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <QObject>
#include <QTimer>

#include "sessions/coding_dao.h"

namespace eiha::sessions {
class AnnotationWatcher;
class CodingOutbox;
class Database;
}  // namespace eiha::sessions

namespace eiha::app {

/// The coded events of one trial while it is coded: its own connection to the
/// study database and the coding store on it, every change committed before
/// the call returns. Events are named by a stable handle (the id they got when
/// first stored), so an undo that deletes an event and a redo that stores it
/// again under a new row id leave later edits pointing at it. Edits are made as
/// the coder given to setCoder (the store refuses changes to another coder's
/// events). Other windows' changes to the trial's events (another desk on a
/// shared PostgreSQL database, or another process on the same file) are noticed
/// within a second (sessions::AnnotationWatcher) and emitted as changedElsewhere(). When
/// the database is out of reach (a shared server restarted), edits of coded
/// events are kept and shown (sessions::CodingOutbox) and resent every second
/// until the connection returns; none is lost. GUI thread only.
class CodeSession : public QObject {
  Q_OBJECT
 public:
  /// Opens the database (no crash recovery: a trial being recorded stays as it is);
  /// throws std::runtime_error naming the file.
  CodeSession(const std::string& databasePath, int64_t trialId, QObject* parent = nullptr);
  ~CodeSession() override;

  int64_t trialId() const { return trialId_; }
  /// The coder the edits are made as ("" = none yet).
  void setCoder(const std::string& coder);
  /// Edits kept while the database is out of reach (0 when everything is stored).
  size_t pendingEdits() const;
  sessions::CodingDao& store() { return *store_; }
  /// Every coder's events of the trial (fresh from the database), handles as ids.
  std::vector<sessions::CodedEvent> events() const;

  /// Stores an event; returns its handle.
  int64_t insert(const sessions::CodedEvent& event);
  /// Stores the event again under the handle it had (redo of a deletion).
  void reinsert(int64_t handle, const sessions::CodedEvent& event);
  /// Changes times, label, comment of the event with this handle.
  void update(int64_t handle, const sessions::CodedEvent& event);
  void remove(int64_t handle);
  /// The event with this handle (nullopt when deleted).
  std::optional<sessions::CodedEvent> event(int64_t handle) const;

 signals:
  /// Something was stored, changed or deleted through this session.
  void changed();
  /// Another window changed the trial's coded events, or edits kept while the
  /// database was out of reach have been stored: the events are worth reading again.
  void changedElsewhere();

 private:
  /// Another connection changed some coded events: changed() if this trial's differ.
  void checkForeignChanges();
  /// Starts (again, after a reconnection) noticing other windows' changes.
  void watch();
  /// Keeps the resend timer running while edits are kept; maps provisional handles once stored.
  void keepOrSettle();
  /// Tries to send the kept edits (every second while there are some).
  void resend();
  /// (id, modified_at) of every event of the trial, to tell whether anything changed.
  std::vector<std::pair<int64_t, std::string>> fingerprint() const;
  int64_t rowOf(int64_t handle) const;
  int64_t handleOf(int64_t row) const;
  int64_t trialId_;
  std::unique_ptr<sessions::Database> database_;
  std::unique_ptr<sessions::CodingDao> store_;
  std::unique_ptr<sessions::CodingOutbox> outbox_;
  std::unique_ptr<sessions::AnnotationWatcher> watcher_;
  QTimer resendTimer_;
  std::vector<std::pair<int64_t, std::string>> seen_;  ///< fingerprint() when last shown
  std::unordered_map<int64_t, int64_t> rowOfHandle_;   ///< handles whose row id changed
  std::unordered_map<int64_t, int64_t> handleOfRow_;
};

}  // namespace eiha::app
