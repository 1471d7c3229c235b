#pragma once

#include <string>

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>

#include "sessions/store_location.h"

namespace eiha::sessions {

/// The SQL that differs between SQLite and PostgreSQL, one function per
/// statement; everything else in the store is written once and runs on both.
/// The two dialects are immutable singletons (any thread); the functions taking
/// a connection run on that connection's thread.
class SqlDialect {
 public:
  virtual ~SqlDialect() = default;
  static const SqlDialect& sqlite();
  static const SqlDialect& postgresql();
  static const SqlDialect& of(StoreBackend backend);
  /// The dialect of an open connection (by its Qt driver).
  static const SqlDialect& of(const QSqlDatabase& db);
  /// The dialect of the connection a query runs on.
  static const SqlDialect& of(const QSqlQuery& query);

  virtual StoreBackend backend() const = 0;
  /// The Qt SQL driver ("QSQLITE", "QPSQL").
  virtual const char* qtDriver() const = 0;
  /// Resource folder of this dialect's numbered migrations (same numbers, same tables on both).
  virtual QString migrationFolder() const = 0;
  /// Starts a write transaction (SQLite: BEGIN IMMEDIATE, taking the write lock at once).
  virtual const char* beginWrite() const = 0;
  /// Inside a migration's transaction, before reading the version again: makes a
  /// concurrent opener wait (PostgreSQL: a transaction advisory lock; SQLite: the write lock already does).
  virtual void lockSchema(QSqlDatabase& db) const = 0;
  /// The schema version (0 = an empty database). SQLite: PRAGMA user_version;
  /// PostgreSQL: the highest schema_migration row.
  virtual int schemaVersion(QSqlDatabase& db) const = 0;
  /// Records `version` inside the migration's transaction (PostgreSQL: schema_migration, written by the caller).
  virtual void setSchemaVersion(QSqlDatabase& db, int version) const = 0;
  /// True when the table exists in the connection's (main) schema.
  virtual bool tableExists(QSqlDatabase& db, const QString& table) const = 0;
  /// True when `error` means the disk (or SQLite's size limit) is full.
  virtual bool isDiskFull(const QSqlError& error) const = 0;
  /// True when `error` violates the unique constraint on table.column, or any of
  /// the table's when `column` is null (PostgreSQL constraints are named
  /// <table>_<column>_unique in its migrations).
  virtual bool isUniqueViolation(const QSqlError& error, const char* table, const char* column) const = 0;
  /// One row per problem, "ok" when there is none. SQLite: PRAGMA integrity_check;
  /// PostgreSQL checks its own pages, so only that the server answers.
  virtual const char* integrityCheck() const = 0;
  /// A value that changes when another connection commits (for polling).
  /// SQLite: PRAGMA data_version; PostgreSQL (where LISTEN is the way, and this
  /// only the fallback): the count and newest modification of the annotations.
  virtual const char* changeCounter() const = 0;
  /// Tells the database which coder this connection acts for ("" = none: tools).
  /// PostgreSQL: the session setting eiha.coder, which the annotation trigger checks; SQLite: nothing.
  virtual void setActingCoder(QSqlDatabase& db, const std::string& coder) const = 0;
};

}  // namespace eiha::sessions
