#include "sessions/database.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QDateTime>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QVariant>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "sessions/logging.h"
#include "sessions/recorder_lock.h"
#include "sessions/sql_util.h"

namespace eiha::sessions {
namespace {

std::atomic<uint64_t> connectionCounter{0};

/// Checks the 16-byte SQLite header of an existing, non-empty file.
std::optional<std::string> headerProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot read " + path;
  char header[16] = {};
  in.read(header, sizeof header);
  if (in.gcount() < 16 || std::memcmp(header, "SQLite format 3\0", 16) != 0)
    return path + " is not an SQLite database (wrong file header)";
  return std::nullopt;
}

}  // namespace

std::string mediaDirectoryFor(const std::string& databasePath) { return databasePath + "-media"; }

Database::Database() : connectionName_(QString("eiha.sessions.%1").arg(connectionCounter.fetch_add(1))) {}

Database::~Database() { close(); }

bool Database::isOpen() const { return db_.isValid() && db_.isOpen(); }

std::string Database::mediaDirectory() const {
  return location_.isPostgresql() ? mediaDirectory_ : mediaDirectoryFor(path_);
}

std::string Database::folder() const {
  if (location_.isPostgresql()) return "";
  return QFileInfo(QString::fromStdString(path_)).absolutePath().toStdString();
}

void Database::setActingCoder(const std::string& coder) {
  actingCoder_ = coder;  // also when the database is out of reach: reconnect() sets it
  dialect().setActingCoder(db_, coder);
}

std::unique_ptr<RecorderLock> Database::lockRecording(const std::string& token) {
  if (location_.isPostgresql()) return std::make_unique<RecorderLock>(db_, token);
  return std::make_unique<RecorderLock>(path_, token);
}

bool Database::recordingIsLive(const std::string& token) {
  if (location_.isPostgresql()) return RecorderLock::isHeld(db_, token);
  return RecorderLock::isHeld(path_, token);
}

void Database::close() {
  if (db_.isValid()) {
    db_.close();
    db_ = QSqlDatabase();
    QSqlDatabase::removeDatabase(connectionName_);
  }
}

OpenResult Database::openOrThrow(const std::string& location, const StoreOptions& options) {
  OpenResult result = open(location, options);
  if (!result.ok()) throw std::runtime_error(result.message);
  return result;
}

OpenResult Database::failed(OpenResult& result, const std::string& message) {
  result.outcome = SchemaOutcome::Failed;
  result.message = message;
  close();
  qCWarning(lc_sessions).noquote() << QString::fromStdString(message);
  return result;
}

bool Database::isReachable() {
  if (!isOpen()) return false;
  QSqlQuery probe(db_);
  return probe.exec("SELECT 1") && probe.next();
}

bool Database::reconnect(std::string* error) {
  const std::string coder = actingCoder_;
  StoreOptions options = options_;
  options.recoverInterrupted = false;
  const OpenResult result = open(path_, options);
  if (!result.ok()) {
    actingCoder_ = coder;  // still this coder's window: the next attempt sets it
    if (error) *error = result.message;
    return false;
  }
  try {
    if (!coder.empty()) setActingCoder(coder);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    close();
    return false;
  }
  return true;
}

OpenResult Database::open(const std::string& location, const StoreOptions& options) {
  close();
  path_ = location;
  options_ = options;
  actingCoder_.clear();
  OpenResult result;
  try {
    location_ = StoreLocation::parse(location);
  } catch (const std::invalid_argument& error) {
    location_ = StoreLocation{};
    location_.text = location;
    return failed(result, error.what());
  }
  return location_.isPostgresql() ? openPostgresql(options, result) : openSqlite(options, result);
}

OpenResult Database::openPostgresql(const StoreOptions& options, OpenResult& result) {
  const std::string name = location_.describe();
  db_ = QSqlDatabase::addDatabase("QPSQL", connectionName_);
  if (!db_.isValid())
    return failed(result, "cannot open " + name +
                              ": the Qt PostgreSQL driver (QPSQL, Debian package libqt6sql6-psql) is not available");
  db_.setHostName(QString::fromStdString(location_.host));
  db_.setPort(location_.port);
  db_.setDatabaseName(QString::fromStdString(location_.database));
  if (!location_.user.empty()) db_.setUserName(QString::fromStdString(location_.user));
  QString connectOptions = QStringLiteral("connect_timeout=10");
  if (!location_.sslmode.empty()) connectOptions += ";sslmode=" + QString::fromStdString(location_.sslmode);
  db_.setConnectOptions(connectOptions);
  // No password is set: libpq reads PGPASSWORD or ~/.pgpass itself.
  if (!db_.open()) return failed(result, "cannot connect to " + name + ": " + db_.lastError().text().toStdString());
  try {
    execOrThrow(db_, "SET client_min_messages = warning");
    execOrThrow(db_, "SET lock_timeout = " + std::to_string(options.busyTimeout.count()));
  } catch (const std::exception& error) {
    return failed(result, name + ": " + error.what());
  }
  mediaDirectory_ = options.mediaDirectory;
  if (mediaDirectory_.empty()) {
    QString base = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    QString folder =
        QString::fromStdString(location_.database + "@" + location_.host + "_" + std::to_string(location_.port));
    folder.replace('/', '_');
    mediaDirectory_ = (base + "/eiha-workbench/media/" + folder).toStdString();
  }
  return finishOpen(options, result);
}

OpenResult Database::openSqlite(const StoreOptions& options, OpenResult& result) {
  const std::string& path = path_;
  auto fail = [&](const std::string& message) { return failed(result, message); };

  struct stat info {};
  const bool exists = ::stat(path.c_str(), &info) == 0;
  if (exists && !S_ISREG(info.st_mode)) return fail(path + " is not a regular file");
  if (exists && info.st_size > 0) {
    if (auto problem = headerProblem(path)) return fail(*problem);
  }
  if (!exists) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0 && errno != EEXIST) return fail("cannot create " + path + ": " + std::strerror(errno));
    if (fd >= 0) ::close(fd);
  }

  db_ = QSqlDatabase::addDatabase("QSQLITE", connectionName_);
  if (!db_.isValid()) return fail("the Qt SQLite driver (QSQLITE) is not available");
  db_.setDatabaseName(QString::fromStdString(path));
  db_.setConnectOptions(QString("QSQLITE_BUSY_TIMEOUT=%1").arg(options.busyTimeout.count()));
  if (!db_.open()) return fail("cannot open " + path + ": " + db_.lastError().text().toStdString());

  try {
    if (exists && info.st_size > 0) {
      QSqlQuery check(db_);
      const char* pragma = options.fullIntegrityCheck ? "PRAGMA integrity_check" : "PRAGMA quick_check";
      if (!check.exec(pragma))
        return fail(path + " is corrupt or not a database: " + check.lastError().text().toStdString());
      std::string problems;
      while (check.next()) {
        const std::string line = check.value(0).toString().toStdString();
        if (line != "ok") problems += (problems.empty() ? "" : "; ") + line;
      }
      if (!problems.empty()) return fail(path + " is corrupt (integrity check: " + problems + "); left untouched");
    }
    QSqlQuery journal(db_);
    if (!journal.exec("PRAGMA journal_mode = WAL") || !journal.next())
      return fail("cannot switch " + path + " to WAL journal: " + journal.lastError().text().toStdString());
    if (journal.value(0).toString().toLower() != "wal")
      return fail("cannot switch " + path + " to WAL journal (got " + journal.value(0).toString().toStdString() + ")");
    execOrThrow(db_, "PRAGMA foreign_keys = ON");
    execOrThrow(db_, "PRAGMA synchronous = FULL");
    if (options.maxSizeBytes > 0) {
      QSqlQuery pageSize(db_);
      if (!pageSize.exec("PRAGMA page_size") || !pageSize.next()) return fail("cannot read the page size of " + path);
      const int64_t pages = std::max<int64_t>(1, options.maxSizeBytes / pageSize.value(0).toLongLong());
      execOrThrow(db_, "PRAGMA max_page_count = " + std::to_string(pages));
    }
  } catch (const std::exception& error) {
    return fail(path + ": " + error.what());
  }
  return finishOpen(options, result);
}

OpenResult Database::finishOpen(const StoreOptions& options, OpenResult& result) {
  const std::string& path = path_;
  auto fail = [&](const std::string& message) { return failed(result, message); };
  SchemaResult schema;
  try {
    SchemaManager manager(options.migrations.empty() ? SchemaManager::builtInMigrations(dialect().migrationFolder())
                                                     : options.migrations);
    if (!options.upgradeSchema) {
      const int found = SchemaManager::version(db_);
      if (found < manager.targetVersion())
        return fail(path + " has schema version " + std::to_string(found) + ", not " +
                    std::to_string(manager.targetVersion()) +
                    " (open it once with this version of eiha to migrate it)");
    }
    schema = manager.upgrade(db_);
  } catch (const std::exception& error) {
    return fail(path + ": " + error.what());
  }
  result.outcome = schema.outcome;
  result.fromVersion = schema.fromVersion;
  result.toVersion = schema.toVersion;
  if (schema.outcome == SchemaOutcome::Failed) return fail(path + ": " + schema.message);
  if (schema.outcome == SchemaOutcome::NewerIncompatible) {
    result.message = path + ": " + schema.message;
    close();
    return result;
  }
  if (options.recoverInterrupted) {
    try {
      result.recoveredTrials = recoverInterruptedTrials();
    } catch (const std::exception& error) {
      return fail(path + ": crash recovery failed: " + error.what());
    }
  }
  return result;
}

int Database::recoverInterruptedTrials() {
  // Cheap read first: most opens find nothing to recover and write nothing.
  {
    QSqlQuery probe(db_);
    if (!probe.exec("SELECT 1 FROM trial WHERE status = 'running' LIMIT 1"))
      throw std::runtime_error(probe.lastError().text().toStdString());
    if (!probe.next()) return 0;
  }
  WriteTransaction transaction(db_);
  QSqlQuery running(db_);
  if (!running.exec("SELECT id, recorder_token, started_at FROM trial WHERE status = 'running'"))
    throw std::runtime_error(running.lastError().text().toStdString());
  struct Stale {
    qint64 id;
    std::string token;
    QDateTime startedAt;
  };
  std::vector<Stale> stale;
  while (running.next()) {
    const std::string token = running.value(1).toString().toStdString();
    if (!token.empty() && recordingIsLive(token)) continue;  // still being recorded
    stale.push_back(
        {running.value(0).toLongLong(), token, QDateTime::fromString(running.value(2).toString(), Qt::ISODateWithMs)});
  }
  for (const Stale& trial : stale) {
    QSqlQuery last(db_);
    last.prepare(
        "SELECT max(t) FROM (SELECT max(t_ms) AS t FROM frame WHERE trial_id = ? "
        "UNION ALL SELECT max(t_ms) FROM event WHERE trial_id = ?) AS recorded");
    last.addBindValue(trial.id);
    last.addBindValue(trial.id);
    execOrThrow(last, "reading the last recorded time");
    QVariant endedAt;
    if (last.next() && !last.value(0).isNull() && trial.startedAt.isValid())
      endedAt = trial.startedAt.addMSecs(last.value(0).toLongLong()).toString(Qt::ISODateWithMs);
    QSqlQuery mark(db_);
    mark.prepare("UPDATE trial SET status = 'interrupted', ended_at = coalesce(ended_at, ?) WHERE id = ?");
    mark.addBindValue(endedAt);
    mark.addBindValue(trial.id);
    execOrThrow(mark, "marking a trial interrupted");
    qCWarning(lc_sessions) << "trial" << trial.id << "of" << QString::fromStdString(path_)
                           << "was still running when its recorder stopped: marked interrupted";
  }
  transaction.commit();
  for (const Stale& trial : stale)
    if (!trial.token.empty() && !location_.isPostgresql()) RecorderLock::removeStale(path_, trial.token);
  return static_cast<int>(stale.size());
}

std::string Database::integrityCheck() {
  QSqlQuery check(db_);
  if (!check.exec(dialect().integrityCheck())) return check.lastError().text().toStdString();
  std::string all;
  while (check.next()) all += (all.empty() ? "" : "; ") + check.value(0).toString().toStdString();
  return all;
}

}  // namespace eiha::sessions
