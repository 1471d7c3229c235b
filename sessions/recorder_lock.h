#pragma once

#include <string>

namespace eiha::sessions {

/// Liveness lock of one recording: an flock()ed file `<db>-locks/<token>.lock`.
/// The kernel releases it when the recording process dies (even on SIGKILL), so
/// crash recovery can tell a trial that is still being recorded by another
/// process or thread from one whose recorder is gone. Not copyable; any thread.
class RecorderLock {
 public:
  /// Creates and locks the file; throws std::runtime_error naming it.
  RecorderLock(const std::string& databasePath, const std::string& token);
  ~RecorderLock();  ///< unlocks and removes the file
  RecorderLock(const RecorderLock&) = delete;
  RecorderLock& operator=(const RecorderLock&) = delete;

  /// Releases early (idempotent).
  void release();

  /// True when some live recorder holds the lock for `token`.
  static bool isHeld(const std::string& databasePath, const std::string& token);
  /// Removes a stale lock file (after recovery).
  static void removeStale(const std::string& databasePath, const std::string& token);
  /// The lock folder of a database (`<databasePath>-locks`).
  static std::string lockDirectory(const std::string& databasePath);

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace eiha::sessions
