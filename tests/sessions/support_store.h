#pragma once
// Fixtures shared by the sessions tests: a fresh temporary folder per test and
// small SQL helpers that read the database through their own connection.

#include <gtest/gtest.h>
#include <QTemporaryDir>
#include <string>

#include "sessions/database.h"

namespace eiha::testing {

/// A test with its own temporary folder (removed afterwards).
class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
  std::string path(const std::string& name) const { return dir_.filePath(QString::fromStdString(name)).toStdString(); }
  QTemporaryDir dir_;
};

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
