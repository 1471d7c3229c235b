#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <QSqlDatabase>

#include "sessions/schema_manager.h"

namespace eiha::sessions {

/// How to open a study database.
struct StoreOptions {
  /// How long a statement waits for another connection's write lock.
  std::chrono::milliseconds busyTimeout{30000};
  /// Size cap of the database file in bytes (0 = none); writing beyond it fails
  /// like a full disk (SQLITE_FULL). For labs that give a study a fixed quota.
  int64_t maxSizeBytes = 0;
  /// PRAGMA integrity_check instead of the faster quick_check at open.
  bool fullIntegrityCheck = false;
  /// Mark trials whose recorder is gone as interrupted (crash recovery).
  bool recoverInterrupted = true;
  /// Migrations to apply; empty = the built-in ones.
  std::vector<Migration> migrations;
};

/// Result of Database::open.
struct OpenResult {
  SchemaOutcome outcome = SchemaOutcome::Failed;
  int fromVersion = 0;
  int toVersion = 0;
  std::string message;      ///< names the file and what is wrong; empty on success
  int recoveredTrials = 0;  ///< trials marked interrupted by this open
  bool ok() const { return outcome != SchemaOutcome::Failed && outcome != SchemaOutcome::NewerIncompatible; }
};

/// One connection to a study database (one SQLite file per study or lab).
///
/// open(): checks that the file is an SQLite database and passes quick_check
/// (nothing is written to a file that fails), sets WAL journal, foreign keys,
/// synchronous=FULL and the busy timeout, applies the schema migrations, then
/// performs crash recovery (running trials whose recorder died become
/// `interrupted`). A new file is created readable by its owner only (0600).
/// Each Database has its own Qt connection name; use it from the thread that
/// opened it only.
class Database {
 public:
  Database();
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  OpenResult open(const std::string& path, const StoreOptions& options = {});
  /// open(), throwing std::runtime_error with the result's message on failure.
  OpenResult openOrThrow(const std::string& path, const StoreOptions& options = {});
  void close();
  bool isOpen() const;

  QSqlDatabase& connection() { return db_; }
  const std::string& path() const { return path_; }
  /// The folder beside the database where recorded media go (`<path>-media`).
  std::string mediaDirectory() const;

  /// Marks running trials whose recorder is gone as interrupted (ended_at = the
  /// last recorded frame or event); returns how many. Called by open().
  int recoverInterruptedTrials();

  /// PRAGMA integrity_check; returns "ok" or the problems found.
  std::string integrityCheck();

 private:
  QSqlDatabase db_;
  QString connectionName_;
  std::string path_;
};

/// The media folder of a database file (`<path>-media`).
std::string mediaDirectoryFor(const std::string& databasePath);

}  // namespace eiha::sessions
