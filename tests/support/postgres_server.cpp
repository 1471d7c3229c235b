#include "tests/support/postgres_server.h"

#include <pwd.h>
#include <unistd.h>

#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <atomic>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "tests/support/loopback_port.h"

namespace eiha::testing {
namespace {

constexpr const char* kSuperuser = "eiha";
constexpr const char* kUnprivilegedUser = "postgres";

bool runningAsRoot() { return ::geteuid() == 0; }

/// Runs a PostgreSQL program (as the unprivileged user when root); exit code and output.
std::pair<int, std::string> runServerProgram(const std::string& program, const QStringList& args) {
  QProcess process;
  process.setProcessChannelMode(QProcess::MergedChannels);
  const QString path = QString::fromStdString(PostgresServer::binFolder() + "/" + program);
  if (runningAsRoot())
    process.start("runuser", QStringList{"-u", kUnprivilegedUser, "--", path} + args);
  else
    process.start(path, args);
  if (!process.waitForFinished(120000)) {
    process.kill();
    process.waitForFinished();
    return {-1, program + " did not finish in 120 s"};
  }
  return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1, process.readAll().toStdString()};
}

std::string urlHost(int port, const std::string& name) {
  return std::string("postgresql://") + kSuperuser + "@127.0.0.1:" + std::to_string(port) + "/" + name;
}

std::string errorOfShared;

}  // namespace

std::string PostgresServer::binFolder() {
  const QByteArray fromEnvironment = qgetenv("PG_BIN");
  return fromEnvironment.isEmpty() ? "/usr/lib/postgresql/15/bin" : fromEnvironment.toStdString();
}

std::optional<std::string> PostgresServer::missingCapability() {
  for (const char* program : {"initdb", "pg_ctl", "postgres"})
    if (!QFileInfo(QString::fromStdString(binFolder() + "/" + program)).isExecutable())
      return binFolder() + "/" + program + " (install the Debian package postgresql, or set PG_BIN)";
  if (!QSqlDatabase::isDriverAvailable("QPSQL"))
    return std::string("the Qt PostgreSQL driver QPSQL (install the Debian package libqt6sql6-psql)");
  if (runningAsRoot()) {
    if (!::getpwnam(kUnprivilegedUser))
      return std::string("an unprivileged user '") + kUnprivilegedUser +
             "' to run the server as (PostgreSQL refuses to run as root)";
    if (QProcess::execute("runuser", {"-u", kUnprivilegedUser, "--", "true"}) != 0)
      return std::string("runuser -u ") + kUnprivilegedUser + " (to run the server as an unprivileged user)";
  }
  return std::nullopt;
}

PostgresServer* PostgresServer::shared() {
  static std::unique_ptr<PostgresServer> server;
  static bool tried = false;
  if (!tried) {
    tried = true;
    if (auto missing = missingCapability()) {
      errorOfShared = "missing " + *missing;
    } else {
      server = std::make_unique<PostgresServer>();
      errorOfShared = server->start();
      if (!errorOfShared.empty()) server.reset();
    }
  }
  return server.get();
}

const std::string& PostgresServer::sharedError() { return errorOfShared; }

PostgresServer::~PostgresServer() { stop(); }

std::string PostgresServer::log() const {
  std::ifstream file(dir_.filePath("server.log").toStdString());
  std::stringstream text;
  text << file.rdbuf();
  const std::string all = text.str();
  return "\n--- server.log\n" + (all.size() > 2000 ? all.substr(all.size() - 2000) : all);
}

std::string PostgresServer::start() {
  if (running_) return "";
  if (!dir_.isValid()) return "cannot create a temporary folder";
  const QString data = dir_.filePath("data");
  if (runningAsRoot()) {
    const passwd* user = ::getpwnam(kUnprivilegedUser);
    if (!user || ::chown(dir_.path().toLocal8Bit().constData(), user->pw_uid, user->pw_gid) != 0)
      return std::string("cannot hand the temporary folder to the user ") + kUnprivilegedUser;
  }
  if (!initialised_) {
    auto [code, out] = runServerProgram(
        "initdb", {"-D", data, "-U", kSuperuser, "--auth=trust", "-E", "UTF8", "--locale=C", "--no-sync"});
    if (code != 0) return "initdb failed: " + out;
    initialised_ = true;
    port_ = freeLoopbackPort();
    if (port_ == 0) return "no free TCP port on 127.0.0.1";
  }
  const QString options = QString("-c listen_addresses=127.0.0.1 -p %1 -k %2 -c fsync=off -c full_page_writes=off")
                              .arg(port_)
                              .arg(dir_.path());
  auto [code, out] = runServerProgram(
      "pg_ctl", {"-D", data, "-l", dir_.filePath("server.log"), "-o", options, "-w", "-t", "60", "start"});
  if (code != 0) return "pg_ctl start failed: " + out + log();
  running_ = true;
  return "";
}

std::string PostgresServer::stop() {
  if (!running_) return "";
  auto [code, out] = runServerProgram("pg_ctl", {"-D", dir_.filePath("data"), "-m", "fast", "-w", "stop"});
  running_ = false;
  return code == 0 ? "" : "pg_ctl stop failed: " + out;
}

void PostgresServer::execute(const std::string& name, const std::string& sql) {
  static std::atomic<int> counter{0};
  const QString connection = QString("eiha.postgres.admin.%1").arg(counter++);
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QPSQL", connection);
    db.setHostName("127.0.0.1");
    db.setPort(port_);
    db.setUserName(kSuperuser);
    db.setDatabaseName(QString::fromStdString(name));
    std::string error;
    if (!db.open()) {
      error = "cannot connect to the test server: " + db.lastError().text().toStdString();
    } else {
      QSqlQuery q(db);
      if (!q.exec(QString::fromStdString(sql))) error = q.lastError().text().toStdString() + " (in: " + sql + ")";
    }
    db.close();
    if (!error.empty()) {
      db = QSqlDatabase();
      QSqlDatabase::removeDatabase(connection);
      throw std::runtime_error(error);
    }
  }
  QSqlDatabase::removeDatabase(connection);
}

std::string PostgresServer::createDatabase() {
  const std::string name = "study_" + std::to_string(::getpid()) + "_" + std::to_string(++databases_);
  execute("postgres", "CREATE DATABASE " + name);
  return urlHost(port_, name);
}

void PostgresServer::dropDatabase(const std::string& url) {
  const std::string name = url.substr(url.rfind('/') + 1);
  execute("postgres", "DROP DATABASE IF EXISTS " + name + " WITH (FORCE)");
}

}  // namespace eiha::testing
