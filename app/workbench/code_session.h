#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <QObject>

#include "sessions/coding_dao.h"

namespace eiha::sessions {
class Database;
}

namespace eiha::app {

/// The coded events of one trial while it is coded: its own connection to the
/// study database and the coding store on it, every change committed before
/// the call returns. Events are named by a stable handle (the id they got when
/// first stored), so an undo that deletes an event and a redo that stores it
/// again under a new row id leave later edits pointing at it. GUI thread only.
class CodeSession : public QObject {
  Q_OBJECT
 public:
  /// Opens the database (no crash recovery: a trial being recorded stays as it is);
  /// throws std::runtime_error naming the file.
  CodeSession(const std::string& databasePath, int64_t trialId, QObject* parent = nullptr);
  ~CodeSession() override;

  int64_t trialId() const { return trialId_; }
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
  /// Something was stored, changed or deleted.
  void changed();

 private:
  int64_t rowOf(int64_t handle) const;
  int64_t handleOf(int64_t row) const;
  int64_t trialId_;
  std::unique_ptr<sessions::Database> database_;
  std::unique_ptr<sessions::CodingDao> store_;
  std::unordered_map<int64_t, int64_t> rowOfHandle_;  ///< handles whose row id changed
  std::unordered_map<int64_t, int64_t> handleOfRow_;
};

}  // namespace eiha::app
