#include "sessions/schema_manager.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QSqlError>
#include <QSqlQuery>
#include <algorithm>
#include <stdexcept>

#include "sessions/logging.h"
#include "sessions/sql_dialect.h"
#include "sessions/sql_util.h"

namespace eiha::sessions {

const char* schemaOutcomeName(SchemaOutcome outcome) {
  switch (outcome) {
    case SchemaOutcome::Created:
      return "created";
    case SchemaOutcome::Current:
      return "current";
    case SchemaOutcome::Upgraded:
      return "upgraded";
    case SchemaOutcome::NewerIncompatible:
      return "newer-incompatible";
    case SchemaOutcome::Failed:
      return "failed";
  }
  return "failed";
}

SchemaManager::SchemaManager() : migrations_(builtInMigrations()) {}

SchemaManager::SchemaManager(std::vector<Migration> migrations) : migrations_(std::move(migrations)) {
  std::sort(migrations_.begin(), migrations_.end(),
            [](const Migration& a, const Migration& b) { return a.version < b.version; });
}

int SchemaManager::targetVersion() const { return migrations_.empty() ? 0 : migrations_.back().version; }

std::vector<Migration> SchemaManager::builtInMigrations(const QString& folder) {
  QDir dir(folder);
  const QRegularExpression pattern("^(\\d{4})_([a-z0-9_]+)\\.sql$");
  std::vector<Migration> result;
  for (const QString& file : dir.entryList(QDir::Files, QDir::Name)) {
    auto match = pattern.match(file);
    if (!match.hasMatch()) continue;
    QFile f(dir.filePath(file));
    if (!f.open(QIODevice::ReadOnly)) throw std::runtime_error("cannot read migration resource " + file.toStdString());
    result.push_back({match.captured(1).toInt(), match.captured(2).toStdString(), f.readAll().toStdString()});
  }
  for (size_t i = 0; i < result.size(); ++i) {
    if (result[i].version != static_cast<int>(i) + 1)
      throw std::runtime_error("schema migrations are misnumbered: expected " + std::to_string(i + 1) + ", found " +
                               std::to_string(result[i].version));
  }
  if (static_cast<int>(result.size()) != kSchemaVersion)
    throw std::runtime_error("the program needs schema version " + std::to_string(kSchemaVersion) + " but has " +
                             std::to_string(result.size()) + " migrations (resources not linked?)");
  return result;
}

std::vector<std::string> SchemaManager::splitStatements(const std::string& script) {
  std::vector<std::string> statements;
  std::string current;
  enum class State { Normal, Single, Double, Dollar, LineComment, BlockComment } state = State::Normal;
  for (size_t i = 0; i < script.size(); ++i) {
    const char c = script[i];
    const char next = i + 1 < script.size() ? script[i + 1] : '\0';
    switch (state) {
      case State::Normal:
        if (c == '$' && next == '$') {
          state = State::Dollar;
          current += "$$";
          ++i;
          continue;
        } else if (c == '\'')
          state = State::Single;
        else if (c == '"')
          state = State::Double;
        else if (c == '-' && next == '-') {
          state = State::LineComment;
          ++i;
          continue;
        } else if (c == '/' && next == '*') {
          state = State::BlockComment;
          ++i;
          continue;
        } else if (c == ';') {
          auto first = current.find_first_not_of(" \t\r\n");
          if (first != std::string::npos) statements.push_back(current.substr(first));
          current.clear();
          continue;
        }
        current += c;
        break;
      case State::Single:
        current += c;
        if (c == '\'') state = State::Normal;
        break;
      case State::Double:
        current += c;
        if (c == '"') state = State::Normal;
        break;
      case State::Dollar:
        current += c;
        if (c == '$' && next == '$') {
          current += '$';
          ++i;
          state = State::Normal;
        }
        break;
      case State::LineComment:
        if (c == '\n') {
          state = State::Normal;
          current += c;
        }
        break;
      case State::BlockComment:
        if (c == '*' && next == '/') {
          state = State::Normal;
          ++i;
          current += ' ';
        }
        break;
    }
  }
  auto first = current.find_first_not_of(" \t\r\n");
  if (first != std::string::npos) statements.push_back(current.substr(first));
  return statements;
}

int SchemaManager::version(QSqlDatabase& db) { return SqlDialect::of(db).schemaVersion(db); }

SchemaResult SchemaManager::upgrade(QSqlDatabase& db) const {
  SchemaResult result;
  const SqlDialect& dialect = SqlDialect::of(db);
  const int target = targetVersion();
  try {
    result.fromVersion = version(db);
  } catch (const std::exception& error) {
    result.message = error.what();
    return result;
  }
  result.toVersion = result.fromVersion;
  if (result.fromVersion > target) {
    result.outcome = SchemaOutcome::NewerIncompatible;
    result.message = "the database has schema version " + std::to_string(result.fromVersion) +
                     ", newer than this program's " + std::to_string(target) + "; upgrade the program";
    return result;
  }
  if (result.fromVersion == target) {
    result.outcome = SchemaOutcome::Current;
    return result;
  }
  for (const Migration& migration : migrations_) {
    if (migration.version <= result.toVersion) continue;
    try {
      WriteTransaction transaction(db);
      dialect.lockSchema(db);
      // Another process may have migrated while we waited for the write lock.
      const int now = version(db);
      if (now >= migration.version) {
        result.toVersion = now;
        continue;
      }
      if (now != migration.version - 1)
        throw std::runtime_error("expected schema version " + std::to_string(migration.version - 1) + ", found " +
                                 std::to_string(now));
      int statementNumber = 0;
      for (const std::string& statement : splitStatements(migration.sql)) {
        ++statementNumber;
        QSqlQuery query(db);
        if (!query.exec(QString::fromStdString(statement)))
          throw std::runtime_error("statement " + std::to_string(statementNumber) +
                                   " failed: " + query.lastError().text().toStdString());
      }
      dialect.setSchemaVersion(db, migration.version);
      if (dialect.tableExists(db, "schema_migration")) {
        QSqlQuery insert(db);
        insert.prepare(
            "INSERT INTO schema_migration(version, name, applied_at) VALUES (?, ?, ?) "
            "ON CONFLICT (version) DO UPDATE SET name = excluded.name, applied_at = excluded.applied_at");
        insert.addBindValue(migration.version);
        insert.addBindValue(QString::fromStdString(migration.name));
        insert.addBindValue(QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
        if (!insert.exec()) throw std::runtime_error(insert.lastError().text().toStdString());
      }
      transaction.commit();
      result.toVersion = migration.version;
      qCInfo(lc_sessions) << "applied schema migration" << migration.version << migration.name.c_str();
    } catch (const std::exception& error) {
      result.outcome = SchemaOutcome::Failed;
      result.message =
          "schema migration " + std::to_string(migration.version) + " (" + migration.name + "): " + error.what();
      // Earlier migrations of this call stay applied (each has its own transaction).
      try {
        result.toVersion = version(db);
      } catch (...) {
      }
      return result;
    }
  }
  result.outcome = result.fromVersion == 0 ? SchemaOutcome::Created : SchemaOutcome::Upgraded;
  return result;
}

}  // namespace eiha::sessions
