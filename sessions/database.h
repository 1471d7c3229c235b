#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <memory>

#include <QSqlDatabase>

#include "sessions/schema_manager.h"
#include "sessions/sql_dialect.h"
#include "sessions/store_location.h"

namespace eiha::sessions {

class RecorderLock;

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
  /// Migrations to apply; empty = the built-in ones of the database's dialect.
  std::vector<Migration> migrations;
  /// False: an older schema is refused (Failed, naming the versions) instead of upgraded.
  bool upgradeSchema = true;
  /// PostgreSQL: the local folder recorded media go to (empty = the default,
  /// $XDG_DATA_HOME/eiha-workbench/media/<dbname>@<host>_<port>). SQLite always uses `<file>-media`.
  std::string mediaDirectory;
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

/// One connection to a study database: an SQLite file (one per study or lab),
/// or a PostgreSQL database shared by a lab (StoreLocation names either).
///
/// open() on a file: checks that the file is an SQLite database and passes
/// quick_check (nothing is written to a file that fails), sets WAL journal,
/// foreign keys, synchronous=FULL and the busy timeout. On a postgresql:// URL:
/// connects through QPSQL (password from PGPASSWORD or ~/.pgpass, never from the
/// URL) and sets lock_timeout to the busy timeout. Then on both: applies the
/// schema migrations of the dialect, then performs crash recovery (running
/// trials whose recorder died become `interrupted`). A new file is created
/// readable by its owner only (0600). Each Database has its own Qt connection
/// name; use it from the thread that opened it only.
class Database {
 public:
  Database();
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Opens `location`: a file path or a postgresql:// URL (StoreLocation::parse);
  /// a malformed URL fails naming it.
  OpenResult open(const std::string& location, const StoreOptions& options = {});
  /// open(), throwing std::runtime_error with the result's message on failure.
  OpenResult openOrThrow(const std::string& location, const StoreOptions& options = {});
  void close();
  bool isOpen() const;
  /// True when the database answers a trivial query now (false after a lost
  /// connection to a PostgreSQL server, or once closed).
  bool isReachable();
  /// Opens the same location again with the same options (no crash recovery) and
  /// the same acting coder, after a lost connection; false (with the reason in
  /// `error`) while the server is still out of reach.
  bool reconnect(std::string* error = nullptr);

  QSqlDatabase& connection() { return db_; }
  /// The file path or URL as given to open().
  const std::string& path() const { return path_; }
  const StoreLocation& location() const { return location_; }
  StoreBackend backend() const { return location_.backend; }
  const SqlDialect& dialect() const { return SqlDialect::of(location_.backend); }
  /// Where recorded media go: `<path>-media` beside an SQLite file, a local
  /// folder for PostgreSQL (StoreOptions::mediaDirectory).
  std::string mediaDirectory() const;
  /// The folder relative media and video paths are resolved against: the SQLite
  /// file's folder; "" for PostgreSQL, whose paths are stored absolute.
  std::string folder() const;

  /// The coder this connection edits for ("" = none: imports and tools may edit
  /// every coder's events). CodingDao refuses to change or delete another
  /// coder's events; on PostgreSQL the database refuses too (annotation_guard).
  void setActingCoder(const std::string& coder);
  const std::string& actingCoder() const { return actingCoder_; }

  /// Takes the liveness lock of a recording (RecorderLock): a lock file beside
  /// an SQLite file, an advisory lock held by this connection on PostgreSQL.
  std::unique_ptr<RecorderLock> lockRecording(const std::string& token);
  /// True when a live recorder (any process, any machine for PostgreSQL) holds `token`'s lock.
  bool recordingIsLive(const std::string& token);

  /// Marks running trials whose recorder is gone as interrupted (ended_at = the
  /// last recorded frame or event); returns how many. Called by open().
  int recoverInterruptedTrials();

  /// PRAGMA integrity_check; returns "ok" or the problems found. PostgreSQL
  /// checks its own pages: "ok" when the server answers.
  std::string integrityCheck();

 private:
  OpenResult openSqlite(const StoreOptions& options, OpenResult& result);
  OpenResult openPostgresql(const StoreOptions& options, OpenResult& result);
  OpenResult failed(OpenResult& result, const std::string& message);
  OpenResult finishOpen(const StoreOptions& options, OpenResult& result);

  QSqlDatabase db_;
  QString connectionName_;
  std::string path_;
  StoreLocation location_;
  std::string mediaDirectory_;
  std::string actingCoder_;
  StoreOptions options_;
};

/// The media folder of a database file (`<path>-media`).
std::string mediaDirectoryFor(const std::string& databasePath);

}  // namespace eiha::sessions
