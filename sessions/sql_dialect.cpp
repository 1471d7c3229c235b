#include "sessions/sql_dialect.h"

#include <QSqlDriver>
#include <QSqlQuery>
#include <QVariant>
#include <stdexcept>

#include "sessions/sql_util.h"

namespace eiha::sessions {
namespace {

QSqlQuery runOrThrow(QSqlDatabase& db, const QString& sql, const QVariantList& values, const char* what) {
  QSqlQuery q(db);
  if (!q.prepare(sql)) throw std::runtime_error(std::string(what) + ": " + q.lastError().text().toStdString());
  for (const QVariant& v : values) q.addBindValue(v);
  execOrThrow(q, what);
  return q;
}

class SqliteDialect final : public SqlDialect {
 public:
  StoreBackend backend() const override { return StoreBackend::Sqlite; }
  const char* qtDriver() const override { return "QSQLITE"; }
  QString migrationFolder() const override { return QStringLiteral(":/eiha/migrations"); }
  const char* beginWrite() const override { return "BEGIN IMMEDIATE"; }
  void lockSchema(QSqlDatabase&) const override {}
  int schemaVersion(QSqlDatabase& db) const override {
    QSqlQuery query(db);
    if (!query.exec("PRAGMA user_version") || !query.next())
      throw std::runtime_error("cannot read the schema version: " + query.lastError().text().toStdString());
    return query.value(0).toInt();
  }
  void setSchemaVersion(QSqlDatabase& db, int version) const override {
    execOrThrow(db, "PRAGMA user_version = " + std::to_string(version));
  }
  bool tableExists(QSqlDatabase& db, const QString& table) const override {
    return runOrThrow(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?", {table},
                      "looking up a table")
        .next();
  }
  bool isDiskFull(const QSqlError& error) const override {
    // SQLITE_FULL = 13 (extended codes keep 13 in the low byte).
    bool ok = false;
    const int code = error.nativeErrorCode().toInt(&ok);
    return (ok && (code & 0xff) == 13) || error.text().contains("full", Qt::CaseInsensitive);
  }
  bool isUniqueViolation(const QSqlError& error, const char* table, const char* column) const override {
    const QString text = error.text();
    return text.contains("UNIQUE") &&
           text.contains(column ? QStringLiteral("%1.%2").arg(QLatin1String(table), QLatin1String(column))
                                : QStringLiteral("%1.").arg(QLatin1String(table)));
  }
  const char* integrityCheck() const override { return "PRAGMA integrity_check"; }
  const char* changeCounter() const override { return "PRAGMA data_version"; }
  void setActingCoder(QSqlDatabase&, const std::string&) const override {}
};

class PostgresqlDialect final : public SqlDialect {
 public:
  StoreBackend backend() const override { return StoreBackend::Postgresql; }
  const char* qtDriver() const override { return "QPSQL"; }
  QString migrationFolder() const override { return QStringLiteral(":/eiha/migrations/postgresql"); }
  const char* beginWrite() const override { return "BEGIN"; }
  void lockSchema(QSqlDatabase& db) const override {
    execOrThrow(db, "SELECT pg_advisory_xact_lock(hashtextextended('eiha schema migration', 0))");
  }
  int schemaVersion(QSqlDatabase& db) const override {
    try {
      if (!tableExists(db, "schema_migration")) return 0;
      QSqlQuery q = runOrThrow(db, "SELECT coalesce(max(version), 0) FROM schema_migration", {}, "reading");
      return q.next() ? q.value(0).toInt() : 0;
    } catch (const std::exception& error) {
      throw std::runtime_error(std::string("cannot read the schema version: ") + error.what());
    }
  }
  void setSchemaVersion(QSqlDatabase&, int) const override {}
  bool tableExists(QSqlDatabase& db, const QString& table) const override {
    return runOrThrow(db, "SELECT 1 FROM pg_catalog.pg_tables WHERE schemaname = current_schema() AND tablename = ?",
                      {table}, "looking up a table")
        .next();
  }
  bool isDiskFull(const QSqlError& error) const override {
    // SQLSTATE 53100 disk_full, 53200 out_of_memory-class "insufficient resources".
    return error.nativeErrorCode() == "53100" || error.text().contains("No space left", Qt::CaseInsensitive);
  }
  bool isUniqueViolation(const QSqlError& error, const char* table, const char* column) const override {
    if (error.nativeErrorCode() != "23505" && !error.text().contains("duplicate key")) return false;
    return error.text().contains(column
                                     ? QStringLiteral("%1_%2_unique").arg(QLatin1String(table), QLatin1String(column))
                                     : QString::fromLatin1(table));
  }
  const char* integrityCheck() const override { return "SELECT 'ok'"; }
  const char* changeCounter() const override {
    return "SELECT count(*) || '/' || coalesce(max(modified_at), '') FROM annotation";
  }
  void setActingCoder(QSqlDatabase& db, const std::string& coder) const override {
    runOrThrow(db, "SELECT set_config('eiha.coder', ?, false)", {qs(coder)}, "setting the acting coder");
  }
};

}  // namespace

const SqlDialect& SqlDialect::sqlite() {
  static const SqliteDialect dialect;
  return dialect;
}

const SqlDialect& SqlDialect::postgresql() {
  static const PostgresqlDialect dialect;
  return dialect;
}

const SqlDialect& SqlDialect::of(StoreBackend backend) {
  return backend == StoreBackend::Postgresql ? postgresql() : sqlite();
}

const SqlDialect& SqlDialect::of(const QSqlQuery& query) {
  const QSqlDriver* driver = query.driver();
  return driver && driver->dbmsType() == QSqlDriver::PostgreSQL ? postgresql() : sqlite();
}

const SqlDialect& SqlDialect::of(const QSqlDatabase& db) {
  return db.driverName() == QLatin1String("QPSQL") ? postgresql() : sqlite();
}

}  // namespace eiha::sessions
