#pragma once
// Fixtures shared by the sessions tests: a fresh temporary folder per test, the
// same tests run on each back end (SQLite, PostgreSQL), and small SQL helpers
// that read the database through its connection.

#include <gtest/gtest.h>
#include <QTemporaryDir>
#include <map>
#include <ostream>
#include <string>

#include "sessions/database.h"
#include "sessions/store_location.h"

namespace eiha::sessions {
/// How gtest prints a back end in test listings ("sqlite", "postgresql"), found by ADL.
inline void PrintTo(StoreBackend backend, std::ostream* out) {
  *out << (backend == StoreBackend::Postgresql ? "postgresql" : "sqlite");
}
}  // namespace eiha::sessions

namespace eiha::testing {

/// A test with its own temporary folder (removed afterwards).
class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
  std::string path(const std::string& name) const { return dir_.filePath(QString::fromStdString(name)).toStdString(); }
  QTemporaryDir dir_;
};

/// A StoreTest run once per back end (the test parameter). store(name) is the
/// study database called `name` of this test: the file `name` in the temporary
/// folder on SQLite, a fresh database (one per name, dropped afterwards) on the
/// test process's own PostgreSQL server (tests/support/postgres_server.h). On
/// PostgreSQL the test is skipped, naming what is missing, when no server can start.
class BackendTest : public StoreTest, public ::testing::WithParamInterface<sessions::StoreBackend> {
 protected:
  void SetUp() override;
  void TearDown() override;
  std::string store(const std::string& name = "study.sqlite");
  bool onPostgresql() const { return GetParam() == sessions::StoreBackend::Postgresql; }
  /// Options that keep recorded media in the temporary folder on both back ends.
  sessions::StoreOptions storeOptions() const;

 private:
  std::map<std::string, std::string> databases_;  // name -> URL (PostgreSQL)
};

/// "sqlite" / "postgresql", the suffix of each test's name.
std::string backendName(const ::testing::TestParamInfo<sessions::StoreBackend>& info);

/// Runs every TEST_P of `Fixture` (a BackendTest) on SQLite and on PostgreSQL.
#define EIHA_ON_EVERY_BACKEND(Fixture)                                                                       \
  INSTANTIATE_TEST_SUITE_P(                                                                                  \
      Store, Fixture,                                                                                        \
      ::testing::Values(::eiha::sessions::StoreBackend::Sqlite, ::eiha::sessions::StoreBackend::Postgresql), \
      ::eiha::testing::backendName)

/// Skips the rest of a BackendTest on PostgreSQL, saying why it is SQLite's alone.
#define EIHA_SQLITE_ONLY(why) \
  if (onPostgresql()) GTEST_SKIP() << "SQLite only: " << why

/// The first column of the first row of `sql` run on `db` (throws on error).
QVariant scalar(sessions::Database& db, const std::string& sql);
/// Every byte of a file.
std::string readFileBytes(const std::string& path);
void writeFileBytes(const std::string& path, const std::string& bytes);
/// Permission bits (e.g. 0600) of a file.
unsigned permissions(const std::string& path);

/// The message of the exception `f` throws ("" if it throws none).
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& error) {
    return error.what();
  }
  return "";
}

}  // namespace eiha::testing
