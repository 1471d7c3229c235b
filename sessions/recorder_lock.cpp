#include "sessions/recorder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace eiha::sessions {
namespace {

constexpr const char* kAdvisoryKey = "hashtextextended('eiha recording ' || ?, 0)";

/// Runs `function`(advisory key of token) on `db` and returns its boolean result.
bool advisory(QSqlDatabase& db, const char* function, const std::string& token) {
  QSqlQuery q(db);
  q.prepare(QStringLiteral("SELECT %1(%2)").arg(QLatin1String(function), QLatin1String(kAdvisoryKey)));
  q.addBindValue(QString::fromStdString(token));
  if (!q.exec() || !q.next())
    throw std::runtime_error(std::string(function) + " on the recording lock: " + q.lastError().text().toStdString());
  return q.value(0).toBool();
}

std::string lockFile(const std::string& databasePath, const std::string& token) {
  return RecorderLock::lockDirectory(databasePath) + "/" + token + ".lock";
}

}  // namespace

std::string RecorderLock::lockDirectory(const std::string& databasePath) { return databasePath + "-locks"; }

RecorderLock::RecorderLock(const std::string& databasePath, const std::string& token)
    : path_(lockFile(databasePath, token)) {
  const std::string dir = lockDirectory(databasePath);
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST)
    throw std::runtime_error("cannot create the lock folder " + dir + ": " + std::strerror(errno));
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd_ < 0) throw std::runtime_error("cannot create the lock file " + path_ + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("cannot lock " + path_ + ": " + std::strerror(error));
  }
}

RecorderLock::RecorderLock(QSqlDatabase& connection, const std::string& token)
    : path_("advisory lock of recording " + token), connection_(connection), token_(token) {
  if (!advisory(connection_, "pg_try_advisory_lock", token_))
    throw std::runtime_error("cannot lock the recording " + token + ": another connection holds it");
}

RecorderLock::~RecorderLock() { release(); }

bool RecorderLock::isHeld(QSqlDatabase& connection, const std::string& token) {
  if (!advisory(connection, "pg_try_advisory_lock", token)) return true;
  advisory(connection, "pg_advisory_unlock", token);
  return false;
}

void RecorderLock::release() {
  if (!token_.empty()) {
    try {
      if (connection_.isOpen()) advisory(connection_, "pg_advisory_unlock", token_);
    } catch (const std::exception&) {
      // The connection is gone, and the server released the lock with it.
    }
    token_.clear();
    return;
  }
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::flock(fd_, LOCK_UN);
  ::close(fd_);
  fd_ = -1;
}

bool RecorderLock::isHeld(const std::string& databasePath, const std::string& token) {
  const std::string path = lockFile(databasePath, token);
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return false;  // no file: the recorder released it or never got that far
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  if (!held) ::flock(fd, LOCK_UN);
  ::close(fd);
  return held;
}

void RecorderLock::removeStale(const std::string& databasePath, const std::string& token) {
  const std::string path = lockFile(databasePath, token);
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return;
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
    ::unlink(path.c_str());
    ::flock(fd, LOCK_UN);
  }
  ::close(fd);
}

}  // namespace eiha::sessions
