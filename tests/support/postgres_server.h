#pragma once
// A real PostgreSQL server for tests: initdb into a temporary folder, then
// pg_ctl start listening on 127.0.0.1 at a free port only (and on a unix socket
// inside that folder), stopped and removed by the destructor. Trust
// authentication for the generated superuser `eiha`: nothing but this process's
// tests can reach it. As root (CI), initdb and postgres refuse to run, so they
// run as the unprivileged `postgres` system user (runuser), who then owns the folder.

#include <QTemporaryDir>
#include <optional>
#include <string>

namespace eiha::testing {

class PostgresServer {
 public:
  PostgresServer() = default;
  ~PostgresServer();
  PostgresServer(const PostgresServer&) = delete;
  PostgresServer& operator=(const PostgresServer&) = delete;

  /// One server for the whole test process, started on first use and stopped at
  /// exit; nullptr when it cannot start (sharedError() says why: "missing <capability>",
  /// or what initdb or pg_ctl said).
  static PostgresServer* shared();
  static const std::string& sharedError();

  /// The folder of PostgreSQL 15's programs (PG_BIN, else /usr/lib/postgresql/15/bin).
  static std::string binFolder();
  /// The capability that is missing (a program not installed, no unprivileged
  /// user to run it as root, the Qt PostgreSQL driver), or nullopt.
  static std::optional<std::string> missingCapability();

  /// initdb (first time) and pg_ctl start; returns "" or what went wrong (with the server's log).
  std::string start();
  /// pg_ctl stop -m fast (connections are cut, the data stay); returns "" or the error.
  std::string stop();
  bool running() const { return running_; }
  int port() const { return port_; }

  /// Creates an empty database and returns its URL (postgresql://eiha@127.0.0.1:PORT/NAME).
  /// Throws std::runtime_error with the server's message.
  std::string createDatabase();
  /// Drops a database made by createDatabase, cutting its connections.
  void dropDatabase(const std::string& url);
  /// Runs one SQL statement as the superuser in database `name`; throws with the server's message.
  void execute(const std::string& name, const std::string& sql);

 private:
  std::string log() const;
  QTemporaryDir dir_;
  int port_ = 0;
  bool initialised_ = false;
  bool running_ = false;
  int databases_ = 0;
};

}  // namespace eiha::testing
