#pragma once

#include <string>

namespace eiha::sessions {

/// Which database engine holds a study.
enum class StoreBackend {
  Sqlite,      ///< one SQLite file (the default)
  Postgresql,  ///< a database on a PostgreSQL 15 server, shared by a lab
};

/// Where a study database lives: an SQLite file path, or a PostgreSQL database
/// named by a URL `postgresql://[user@]host[:port]/dbname` (also `postgres://`).
/// The one place where `--db` values and the window's "Open study" text are
/// parsed and checked. A URL never carries a password: libpq reads PGPASSWORD
/// or ~/.pgpass itself. Plain value type, any thread.
struct StoreLocation {
  StoreBackend backend = StoreBackend::Sqlite;
  std::string text;  ///< as given: the file path or the URL

  // PostgreSQL only (user, host and dbname percent-decoded).
  std::string user;      ///< empty = libpq's default (the login name)
  std::string host;      ///< a name, an address, or a unix socket folder (starts with '/')
  int port = 5432;       ///< TCP port (or the socket's number)
  std::string database;  ///< the database name
  std::string sslmode;   ///< ?sslmode=... (empty = libpq's default)

  /// Parses `text`: a postgresql:// or postgres:// URL, otherwise a file path.
  /// Throws std::invalid_argument naming the text and what is wrong (a password
  /// in the URL, a missing host or database name, a bad port, an unknown parameter).
  static StoreLocation parse(const std::string& text);
  /// True when `text` starts with postgresql:// or postgres:// (whether or not it is valid).
  static bool looksLikeUrl(const std::string& text);

  bool isPostgresql() const { return backend == StoreBackend::Postgresql; }
  /// The URL again, normalised (explicit port), or the file path.
  std::string describe() const;
};

}  // namespace eiha::sessions
