// Several coders on one study database at once: each coder's events are theirs
// (the store refuses another coder's edits on both back ends, and PostgreSQL
// itself refuses them too), and a window sees another's new events within 2 s
// (NOTIFY on PostgreSQL, PRAGMA data_version polling on SQLite), and edits made
// while the server is down are kept and resent when it is back.

#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QSqlError>
#include <QSqlQuery>
#include <iostream>

#include "sessions/annotation_watcher.h"
#include "sessions/coding_dao.h"
#include "sessions/coding_outbox.h"
#include "sessions/database.h"
#include "sessions/trial_dao.h"
#include "tests/sessions/support_store.h"
#include "tests/support/postgres_server.h"

using namespace eiha::sessions;
using eiha::testing::errorOf;

namespace {

class SharedStudyTest : public eiha::testing::BackendTest {
 protected:
  void SetUp() override {
    BackendTest::SetUp();
    if (IsSkipped()) return;
    ASSERT_TRUE(anna_.open(store()).ok());
    ASSERT_TRUE(ben_.open(store()).ok());
    trial_ = TrialDao(anna_.connection()).insert({"turn-taking", "P01", "stm", "{}", 1, "{}", ""}, "");
    anna_.setActingCoder("anna");
    ben_.setActingCoder("ben");
  }
  CodedEvent event(const std::string& coder, int64_t start, int64_t end) const {
    CodedEvent e;
    e.trialId = trial_;
    e.coder = coder;
    e.label = "robot peek-a-boo turn";
    e.start_ms = start;
    e.end_ms = end;
    return e;
  }
  /// The error of one SQL statement run directly on `db` ("" when it succeeds).
  static std::string sqlError(Database& db, const std::string& sql) {
    QSqlQuery q(db.connection());
    return q.exec(QString::fromStdString(sql)) ? "" : q.lastError().text().toStdString();
  }
  Database anna_, ben_;  // two coders' windows: two connections
  int64_t trial_ = 0;
};

}  // namespace

TEST_P(SharedStudyTest, ACoderCannotChangeOrDeleteAnotherCodersEvents) {
  const int64_t annas = CodingDao(anna_).insertEvent(event("anna", 1000, 2000));
  const int64_t bens = CodingDao(ben_).insertEvent(event("ben", 1100, 2100));
  const std::string refusal =
      "coded event " + std::to_string(annas) + " belongs to coder 'anna'; 'ben' cannot change or delete it";

  CodedEvent changed = *CodingDao(ben_).event(annas);
  changed.end_ms = 2500;
  EXPECT_EQ(errorOf([&] { CodingDao(ben_).updateEvent(changed); }), refusal);
  EXPECT_EQ(errorOf([&] { CodingDao(ben_).removeEvent(annas); }), refusal);
  // Anna's event is as she coded it.
  const CodedEvent stored = *CodingDao(anna_).event(annas);
  EXPECT_EQ(stored.end_ms, 2000);
  EXPECT_EQ(stored.coder, "anna");

  // Each changes and deletes their own.
  CodingDao(anna_).updateEvent(changed);
  EXPECT_EQ(CodingDao(ben_).event(annas)->end_ms, 2500);
  CodingDao(ben_).removeEvent(bens);
  EXPECT_FALSE(CodingDao(anna_).event(bens));

  // A connection acting for nobody (imports, eiha copy, tools) may edit any coder's events.
  Database tool;
  ASSERT_TRUE(tool.open(store()).ok());
  CodingDao(tool).removeEvent(annas);
  EXPECT_FALSE(CodingDao(anna_).event(annas));
}

TEST_P(SharedStudyTest, PostgresqlItselfRefusesAnotherCodersEdits) {
  if (!onPostgresql()) GTEST_SKIP() << "PostgreSQL only: an SQLite file has no users; the store's check guards it";
  const int64_t annas = CodingDao(anna_).insertEvent(event("anna", 1000, 2000));
  const std::string id = std::to_string(annas);
  // Straight SQL from Ben's connection, past the store's own check.
  std::string error = sqlError(ben_, "UPDATE annotation SET end_ms = 9000 WHERE id = " + id);
  EXPECT_NE(error.find("coded event " + id + " belongs to coder 'anna'; 'ben' cannot change or delete it"),
            std::string::npos)
      << error;
  error = sqlError(ben_, "DELETE FROM annotation WHERE id = " + id);
  EXPECT_NE(error.find("belongs to coder 'anna'"), std::string::npos) << error;
  // Nor can Anna hand her event to Ben.
  error = sqlError(anna_, "UPDATE annotation SET coder = 'ben' WHERE id = " + id);
  EXPECT_NE(error.find("coder 'anna' cannot give coded event " + id + " to coder 'ben'"), std::string::npos) << error;
  EXPECT_EQ(CodingDao(anna_).event(annas)->end_ms, 2000);
  EXPECT_EQ(CodingDao(anna_).event(annas)->coder, "anna");
  EXPECT_EQ(sqlError(anna_, "UPDATE annotation SET end_ms = 2200 WHERE id = " + id), "");
  EXPECT_EQ(CodingDao(ben_).event(annas)->end_ms, 2200);
}

TEST_P(SharedStudyTest, AnotherWindowsNewEventsArriveWithinTwoSeconds) {
  AnnotationWatcher watcher(anna_);
  EXPECT_EQ(watcher.notified(), onPostgresql());
  QSignalSpy changed(&watcher, &AnnotationWatcher::annotationsChanged);

  // Anna's own edits are not news to her window.
  CodingDao(anna_).insertEvent(event("anna", 100, 200));
  EXPECT_FALSE(changed.wait(700));

  QElapsedTimer clock;
  clock.start();
  const int64_t bens = CodingDao(ben_).insertEvent(event("ben", 1100, 2100));
  ASSERT_TRUE(changed.wait(2000)) << "no change seen within 2 s";
  const qint64 seen_ms = clock.elapsed();
  EXPECT_LE(seen_ms, 2000);
  // PostgreSQL names the trial; SQLite's data_version cannot (-1).
  EXPECT_EQ(changed.takeFirst().at(0).toLongLong(), onPostgresql() ? trial_ : -1);
  ASSERT_EQ(CodingDao(anna_).events(trial_, std::string("ben")).size(), 1u);
  std::cout << "[ info ] " << (onPostgresql() ? "NOTIFY" : "data_version poll") << ": seen after " << seen_ms
            << " ms\n";

  changed.clear();
  CodedEvent moved = *CodingDao(ben_).event(bens);
  moved.start_ms = 1200;
  CodingDao(ben_).updateEvent(moved);
  ASSERT_TRUE(changed.wait(2000)) << "no change seen within 2 s";
  EXPECT_EQ(CodingDao(anna_).event(bens)->start_ms, 1200);

  changed.clear();
  CodingDao(ben_).removeEvent(bens);
  ASSERT_TRUE(changed.wait(2000)) << "no change seen within 2 s";
  EXPECT_FALSE(CodingDao(anna_).event(bens));
}

EIHA_ON_EVERY_BACKEND(SharedStudyTest);

namespace {

/// A coder's window on the test's PostgreSQL server, which the test stops and starts.
class LostConnectionTest : public SharedStudyTest {
 protected:
  void TearDown() override {
    if (auto* server = eiha::testing::PostgresServer::shared(); server && !server->running()) server->start();
    SharedStudyTest::TearDown();
  }
};

}  // namespace

TEST_P(LostConnectionTest, EditsMadeWhileTheServerIsDownAreKeptAndResentOnce) {
  if (!onPostgresql())
    GTEST_SKIP() << "PostgreSQL only: an SQLite file is opened in place and has no connection to lose";
  eiha::testing::PostgresServer& server = *eiha::testing::PostgresServer::shared();
  CodingOutbox outbox(anna_);
  const int64_t stored = outbox.insert(event("anna", 1000, 2000));
  const int64_t doomed = outbox.insert(event("anna", 3000, 4000));
  ASSERT_GT(stored, 0);
  ASSERT_EQ(outbox.pending(), 0u);
  ASSERT_EQ(outbox.events(trial_).size(), 2u);  // what the window shows before the server goes

  ASSERT_EQ(server.stop(), "");
  // Four edits while the server is down: a new event, a change of it, a change of
  // a stored one, the removal of another stored one.
  const int64_t offline = outbox.insert(event("anna", 5000, 6000));
  EXPECT_LT(offline, 0);
  CodedEvent longer = event("anna", 5000, 6500);
  outbox.update(offline, longer);
  CodedEvent moved = event("anna", 1100, 2000);
  outbox.update(stored, moved);
  outbox.remove(doomed);
  EXPECT_EQ(outbox.pending(), 4u);
  EXPECT_FALSE(outbox.resend());
  // The coder sees the edits although nothing is stored yet.
  std::vector<CodedEvent> shown = outbox.events(trial_);
  ASSERT_EQ(shown.size(), 2u);
  EXPECT_EQ(shown[0].id, stored);
  EXPECT_EQ(shown[0].start_ms, 1100);
  EXPECT_EQ(shown[1].id, offline);
  EXPECT_EQ(shown[1].end_ms, 6500);
  // Refusals that have nothing to do with the connection still come at once.
  EXPECT_NE(errorOf([&] { outbox.insert(event("anna", 900, 800)); }).find("ends (800 ms) before it starts"),
            std::string::npos);
  EXPECT_EQ(outbox.pending(), 4u);

  ASSERT_EQ(server.start(), "");
  ASSERT_TRUE(outbox.resend()) << "kept edits not sent after the server came back";
  EXPECT_EQ(outbox.pending(), 0u);
  EXPECT_TRUE(outbox.failures().empty());
  ASSERT_TRUE(outbox.rowOf(offline));
  // Read back through a fresh connection: exactly the coder's four edits, each once.
  Database reader;
  ASSERT_TRUE(reader.open(store()).ok());
  const auto events = CodingDao(reader).events(trial_);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].id, stored);
  EXPECT_EQ(events[0].start_ms, 1100);
  EXPECT_EQ(events[1].id, *outbox.rowOf(offline));
  EXPECT_EQ(events[1].start_ms, 5000);
  EXPECT_EQ(events[1].end_ms, 6500);
  EXPECT_FALSE(CodingDao(reader).event(doomed));
  // The reconnected window still edits as Anna: Ben's events stay out of reach.
  const int64_t bens = CodingDao(reader).insertEvent(event("ben", 7000, 7100));
  const std::string refused = errorOf([&] { outbox.remove(bens); });
  EXPECT_NE(refused.find("belongs to coder 'ben'"), std::string::npos) << refused;
}

EIHA_ON_EVERY_BACKEND(LostConnectionTest);
