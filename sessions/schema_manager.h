#pragma once

#include <string>
#include <vector>

#include <QSqlDatabase>

namespace eiha::sessions {

/// The schema version this code reads and writes. Migrations 1..kSchemaVersion
/// live in resources/migrations/NNNN_name.sql (":/eiha/migrations/...") for
/// SQLite and resources/migrations/postgresql/NNNN_name.sql for PostgreSQL
/// (the same numbers and tables in each dialect).
inline constexpr int kSchemaVersion = 2;

/// One numbered schema migration: the SQL script that takes the database from
/// version `version - 1` to `version`.
struct Migration {
  int version = 0;
  std::string name;  ///< e.g. "initial"
  std::string sql;   ///< one or more statements separated by ';'
};

/// How opening a database went with respect to its schema.
enum class SchemaOutcome {
  Created,            ///< the file was empty: every migration applied
  Current,            ///< already at kSchemaVersion
  Upgraded,           ///< older schema, the missing migrations applied
  NewerIncompatible,  ///< written by a newer version of the program: not touched
  Failed,             ///< a migration failed: rolled back, file as it was
};

/// Text for an outcome ("created", "current", "upgraded", "newer-incompatible", "failed").
const char* schemaOutcomeName(SchemaOutcome outcome);

/// Result of SchemaManager::upgrade.
struct SchemaResult {
  SchemaOutcome outcome = SchemaOutcome::Failed;
  int fromVersion = 0;  ///< version found in the file (0 = empty)
  int toVersion = 0;    ///< version after the call
  std::string message;  ///< on failure: which migration, which statement, SQLite's message
};

/// Applies numbered migrations to one connection (Mixxx's SchemaManager).
/// Each migration runs in its own write transaction that also records the
/// version (SQLite: PRAGMA user_version; PostgreSQL: the schema_migration row,
/// under an advisory lock), so a migration that fails halfway leaves the
/// database as it was and concurrent openers never apply one twice. Use from
/// the connection's thread.
class SchemaManager {
 public:
  /// Uses the built-in SQLite migrations (builtInMigrations()).
  SchemaManager();
  /// Uses the given migrations (versions 1..n, consecutive), e.g. in tests.
  explicit SchemaManager(std::vector<Migration> migrations);

  /// The migrations compiled into the program for a dialect's folder
  /// (SqlDialect::migrationFolder), in version order; throws std::runtime_error
  /// when a resource is missing or misnumbered.
  static std::vector<Migration> builtInMigrations(const QString& folder = QStringLiteral(":/eiha/migrations"));

  /// Splits an SQL script into statements (';' outside quotes, $$-quoted bodies and comments).
  static std::vector<std::string> splitStatements(const std::string& script);

  /// Reads the schema version (SqlDialect::schemaVersion).
  static int version(QSqlDatabase& db);

  /// Brings the schema of `db` to the newest migration's version.
  SchemaResult upgrade(QSqlDatabase& db) const;

  int targetVersion() const;

 private:
  std::vector<Migration> migrations_;
};

}  // namespace eiha::sessions
