#pragma once

#include <string>

#include <QSqlDatabase>

namespace eiha::sessions {

/// Liveness lock of one recording. SQLite: an flock()ed file
/// `<db>-locks/<token>.lock`; the kernel releases it when the recording process
/// dies (even on SIGKILL). PostgreSQL: a session advisory lock on the token held
/// by the recorder's connection; the server releases it when that connection
/// ends, whichever machine it came from. Either way crash recovery can tell a
/// trial that is still being recorded by another process or thread from one
/// whose recorder is gone. Not copyable; the file lock from any thread, the
/// advisory lock from its connection's thread.
class RecorderLock {
 public:
  /// Creates and locks the file; throws std::runtime_error naming it.
  RecorderLock(const std::string& databasePath, const std::string& token);
  /// PostgreSQL: takes the advisory lock of `token` on `connection`; throws std::runtime_error.
  RecorderLock(QSqlDatabase& connection, const std::string& token);
  ~RecorderLock();  ///< unlocks and removes the file
  RecorderLock(const RecorderLock&) = delete;
  RecorderLock& operator=(const RecorderLock&) = delete;

  /// Releases early (idempotent).
  void release();

  /// True when some live recorder holds the lock for `token`.
  static bool isHeld(const std::string& databasePath, const std::string& token);
  /// PostgreSQL: true when another connection holds the advisory lock of `token`.
  static bool isHeld(QSqlDatabase& connection, const std::string& token);
  /// Removes a stale lock file (after recovery).
  static void removeStale(const std::string& databasePath, const std::string& token);
  /// The lock folder of a database (`<databasePath>-locks`).
  static std::string lockDirectory(const std::string& databasePath);

 private:
  std::string path_;
  int fd_ = -1;
  QSqlDatabase connection_;  ///< PostgreSQL only
  std::string token_;        ///< PostgreSQL only
};

}  // namespace eiha::sessions
