#include "tests/sessions/support_store.h"

#include <sys/stat.h>

#include <QSqlError>
#include <QSqlQuery>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tests/support/postgres_server.h"

namespace eiha::testing {

void BackendTest::SetUp() {
  StoreTest::SetUp();
  if (onPostgresql() && !PostgresServer::shared())
    GTEST_SKIP() << "no PostgreSQL server for the test: " << PostgresServer::sharedError();
}

void BackendTest::TearDown() {
  PostgresServer* server = onPostgresql() ? PostgresServer::shared() : nullptr;
  for (const auto& [name, url] : databases_) {
    try {
      if (server && server->running()) server->dropDatabase(url);
    } catch (const std::exception& error) {
      ADD_FAILURE() << "dropping " << url << ": " << error.what();
    }
  }
  databases_.clear();
}

std::string BackendTest::store(const std::string& name) {
  if (!onPostgresql()) return path(name);
  auto it = databases_.find(name);
  if (it == databases_.end()) it = databases_.emplace(name, PostgresServer::shared()->createDatabase()).first;
  return it->second;
}

sessions::StoreOptions BackendTest::storeOptions() const {
  sessions::StoreOptions options;
  options.mediaDirectory = dir_.filePath("media").toStdString();
  return options;
}

std::string backendName(const ::testing::TestParamInfo<sessions::StoreBackend>& info) {
  return info.param == sessions::StoreBackend::Postgresql ? "postgresql" : "sqlite";
}

QVariant scalar(sessions::Database& db, const std::string& sql) {
  QSqlQuery q(db.connection());
  if (!q.exec(QString::fromStdString(sql))) throw std::runtime_error(q.lastError().text().toStdString() + ": " + sql);
  if (!q.next()) return QVariant();
  return q.value(0);
}

std::string readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void writeFileBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

unsigned permissions(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return 0;
  return info.st_mode & 0777;
}

}  // namespace eiha::testing
