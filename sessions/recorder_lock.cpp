#include "sessions/recorder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace eiha::sessions {
namespace {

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

RecorderLock::~RecorderLock() { release(); }

void RecorderLock::release() {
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
