#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sessions/coding_dao.h"

namespace eiha::sessions {

class Database;

/// A coder's edits of coded events that survive a lost connection (a shared
/// PostgreSQL server restarted, the network gone). Each edit goes to the
/// database at once; when the database cannot be reached it is kept, in order,
/// and resent by resend() once the connection returns, so none is lost. An
/// insert kept this way gets a provisional (negative) handle, which later
/// updates and removals may use; rowOf() tells the row it became. A resent
/// insert whose first attempt did reach the database before the connection
/// broke is recognised by its creation time and not stored twice.
///
/// Errors that are not a lost connection (an event of another coder, an end
/// before the start) throw at once as CodingDao's do and keep nothing.
/// Connection's thread only.
class CodingOutbox {
 public:
  explicit CodingOutbox(Database& db) : db_(db) {}

  /// Stores an event; returns its row id, or a provisional negative handle when kept.
  int64_t insert(const CodedEvent& event);
  /// Changes times, label and comment of the event `handle` names (row id or provisional).
  void update(int64_t handle, const CodedEvent& event);
  void remove(int64_t handle);

  /// Reconnects if needed and sends what is kept, in order; true when nothing is left.
  /// An edit the database refuses for good (e.g. the event was deleted meanwhile by
  /// its coder) is dropped with its reason in failures().
  bool resend();
  /// Edits kept, waiting for the connection.
  size_t pending() const { return queue_.size(); }
  /// The row a handle stands for: itself for a row id, the stored row of a resent
  /// provisional handle, nullopt while its insert is still kept.
  std::optional<int64_t> rowOf(int64_t handle) const;
  /// Every coded event of `trialId` as the coder sees it: the database's (or,
  /// while it is out of reach, the last read) with the kept edits applied.
  std::vector<CodedEvent> events(int64_t trialId);
  /// Edits the database refused when they were resent (message per edit).
  const std::vector<std::string>& failures() const { return failures_; }

 private:
  enum class Kind { Insert, Update, Remove };
  struct Edit {
    Kind kind;
    int64_t handle;
    CodedEvent event;
    std::string createdAt;  ///< inserts: the creation time sent with every attempt
  };
  /// Runs one edit on the database; false when the connection is lost (edit not done).
  bool apply(const Edit& edit);
  void keep(Edit edit);
  std::optional<int64_t> findSent(const Edit& edit);

  Database& db_;
  std::deque<Edit> queue_;
  std::map<int64_t, int64_t> rows_;                      ///< provisional handle -> stored row
  std::map<int64_t, std::vector<CodedEvent>> lastRead_;  ///< per trial, the last events read
  std::vector<std::string> failures_;
  int64_t nextProvisional_ = -1;
};

}  // namespace eiha::sessions
