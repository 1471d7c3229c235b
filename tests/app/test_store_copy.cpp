// eiha copy and --db with a postgresql:// URL, end to end with the built eiha
// binary and the test's own PostgreSQL server: a recorded trial copied from a
// file into PostgreSQL and back is the same trial row by row, a second copy adds
// nothing, and a URL with a password is refused by name.

#include <gtest/gtest.h>

#include <QTemporaryDir>

#include "tests/app/support_cluster.h"
#include "tests/support/postgres_server.h"

namespace {

using eiha::testing::runEiha;
using eiha::testing::trialDumps;

class StoreCopy : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    server_ = eiha::testing::PostgresServer::shared();
    if (!server_) GTEST_SKIP() << "no PostgreSQL server for the test: " << eiha::testing::PostgresServer::sharedError();
    url_ = server_->createDatabase();
  }
  void TearDown() override {
    if (server_ && !url_.empty()) server_->dropDatabase(url_);
  }
  std::string path(const char* name) const { return dir_.filePath(name).toStdString(); }
  QTemporaryDir dir_;
  eiha::testing::PostgresServer* server_ = nullptr;
  std::string url_;
};

}  // namespace

TEST_F(StoreCopy, ATrialCopiedIntoPostgresqlAndBackIsTheSameTrialAndIsCopiedOnce) {
  const QString file = QString::fromStdString(path("laptop.sqlite"));
  const QString url = QString::fromStdString(url_);
  auto recorded = runEiha({"run", "--minutes", "0.2", "--seed", "4", "--db", file});
  ASSERT_EQ(recorded.exitCode, 0) << recorded.err;
  // One trial recorded straight into PostgreSQL too.
  auto direct = runEiha({"run", "--minutes", "0.1", "--seed", "5", "--db", url});
  ASSERT_EQ(direct.exitCode, 0) << direct.err;

  auto in = runEiha({"copy", "--from", file, "--to", url});
  ASSERT_EQ(in.exitCode, 0) << in.err;
  EXPECT_NE(in.out.find("1 trials copied, 0 already there"), std::string::npos) << in.out;
  auto again = runEiha({"copy", "--from", file, "--to", url});
  EXPECT_NE(again.out.find("0 trials copied, 1 already there"), std::string::npos) << again.out;

  const QString back = QString::fromStdString(path("back.sqlite"));
  auto out = runEiha({"copy", "--from", url, "--to", back});
  ASSERT_EQ(out.exitCode, 0) << out.err;
  EXPECT_NE(out.out.find("2 trials copied, 0 already there"), std::string::npos) << out.out;
  auto outAgain = runEiha({"copy", "--from", url, "--to", back});
  EXPECT_NE(outAgain.out.find("0 trials copied, 2 already there"), std::string::npos) << outAgain.out;

  // Row by row: the file's trial in PostgreSQL (after the one recorded there) and back in a file.
  const std::vector<std::string> original = trialDumps(path("laptop.sqlite"));
  const std::vector<std::string> onServer = trialDumps(url_);
  const std::vector<std::string> returned = trialDumps(path("back.sqlite"));
  ASSERT_EQ(original.size(), 1u);
  ASSERT_EQ(onServer.size(), 2u);
  ASSERT_EQ(returned.size(), 2u);
  EXPECT_EQ(onServer[1], original[0]);
  EXPECT_EQ(returned[1], original[0]);
  EXPECT_EQ(returned[0], onServer[0]);

  auto listed = runEiha({"trials", "--db", url});
  ASSERT_EQ(listed.exitCode, 0) << listed.err;
  EXPECT_NE(listed.out.find("complete"), std::string::npos) << listed.out;
}

TEST_F(StoreCopy, AUrlWithAPasswordOrWithoutADatabaseIsRefusedByName) {
  auto withPassword = runEiha({"trials", "--db", "postgresql://eiha:secret@127.0.0.1/study"});
  EXPECT_EQ(withPassword.exitCode, 1);
  EXPECT_NE(withPassword.err.find("'postgresql://eiha:secret@127.0.0.1/study'"), std::string::npos) << withPassword.err;
  EXPECT_NE(withPassword.err.find("~/.pgpass or PGPASSWORD"), std::string::npos) << withPassword.err;
  auto noName = runEiha({"copy", "--from", "postgresql://127.0.0.1", "--to", QString::fromStdString(path("x.sqlite"))});
  EXPECT_EQ(noName.exitCode, 1);
  EXPECT_NE(noName.err.find("'postgresql://127.0.0.1': no database name"), std::string::npos) << noName.err;
}
