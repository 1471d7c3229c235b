// Opening a study database: every outcome of the schema migrations, file
// permissions, and files that are not (valid) SQLite databases.

#include <gtest/gtest.h>

#include <QSqlQuery>

#include "sessions/database.h"
#include "sessions/schema_manager.h"
#include "tests/sessions/support_store.h"

using namespace eiha::sessions;
using eiha::testing::permissions;
using eiha::testing::readFileBytes;
using eiha::testing::scalar;
using eiha::testing::writeFileBytes;

namespace {

class DatabaseOpenTest : public eiha::testing::StoreTest {};

std::vector<Migration> withExtra(const std::string& sql, const std::string& name = "extra") {
  auto migrations = SchemaManager::builtInMigrations();
  migrations.push_back({kSchemaVersion + 1, name, sql});
  return migrations;
}

std::string schemaText(Database& db) {
  QSqlQuery q(db.connection());
  q.exec("SELECT type || ' ' || name || ' ' || coalesce(sql, '') FROM sqlite_master ORDER BY name");
  std::string all;
  while (q.next()) all += q.value(0).toString().toStdString() + "\n";
  return all;
}

}  // namespace

TEST(SchemaManagerTest, SplitsStatementsOutsideQuotesAndComments) {
  const auto statements = SchemaManager::splitStatements(
      "-- a comment; with a semicolon\nCREATE TABLE a(x TEXT DEFAULT ';');\n/* block; */ INSERT INTO a VALUES "
      "('it''s; here');\n  \nSELECT \"odd;name\" FROM a");
  ASSERT_EQ(statements.size(), 3u);
  EXPECT_EQ(statements[0], "CREATE TABLE a(x TEXT DEFAULT ';')");
  EXPECT_EQ(statements[1], "INSERT INTO a VALUES ('it''s; here')");
  EXPECT_EQ(statements[2], "SELECT \"odd;name\" FROM a");
}

TEST(SchemaManagerTest, BuiltInMigrationsReachTheCodesVersion) {
  const auto migrations = SchemaManager::builtInMigrations();
  ASSERT_EQ(static_cast<int>(migrations.size()), kSchemaVersion);
  EXPECT_EQ(migrations.front().version, 1);
  EXPECT_EQ(migrations.front().name, "initial");
}

TEST_F(DatabaseOpenTest, NewFileIsCreatedOwnerOnlyWithWalAndForeignKeys) {
  const std::string file = path("study.sqlite");
  Database db;
  const OpenResult result = db.open(file);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(result.outcome, SchemaOutcome::Created);
  EXPECT_EQ(result.fromVersion, 0);
  EXPECT_EQ(result.toVersion, kSchemaVersion);
  EXPECT_EQ(scalar(db, "PRAGMA user_version").toInt(), kSchemaVersion);
  EXPECT_EQ(scalar(db, "PRAGMA journal_mode").toString(), "wal");
  EXPECT_EQ(scalar(db, "PRAGMA foreign_keys").toInt(), 1);
  EXPECT_EQ(scalar(db, "SELECT name FROM schema_migration WHERE version = 1").toString(), "initial");
  for (const char* table :
       {"trial", "sensor", "frame", "neighbour", "experience", "event", "media", "media_frame", "annotation"})
    EXPECT_EQ(scalar(db, std::string("SELECT count(*) FROM sqlite_master WHERE type='table' AND name='") + table + "'")
                  .toInt(),
              1)
        << table;
  EXPECT_EQ(permissions(file), 0600u);
  // WAL side files take the database's permissions.
  EXPECT_EQ(permissions(file + "-wal"), 0600u);
}

TEST_F(DatabaseOpenTest, ReopeningIsCurrent) {
  const std::string file = path("study.sqlite");
  {
    Database db;
    ASSERT_EQ(db.open(file).outcome, SchemaOutcome::Created);
  }
  Database db;
  const OpenResult result = db.open(file);
  EXPECT_EQ(result.outcome, SchemaOutcome::Current);
  EXPECT_EQ(result.fromVersion, kSchemaVersion);
  EXPECT_TRUE(result.ok());
}

TEST_F(DatabaseOpenTest, OlderSchemaIsUpgradedKeepingData) {
  const std::string file = path("study.sqlite");
  {
    Database db;
    ASSERT_TRUE(db.open(file).ok());
    QSqlQuery(db.connection()).exec("INSERT INTO trial(study, started_at) VALUES ('kept', '2026-01-01T00:00:00.000Z')");
  }
  StoreOptions options;
  options.migrations = withExtra("ALTER TABLE trial ADD COLUMN room TEXT; CREATE TABLE extra_table(x INTEGER)");
  Database db;
  const OpenResult result = db.open(file, options);
  ASSERT_EQ(result.outcome, SchemaOutcome::Upgraded) << result.message;
  EXPECT_EQ(result.fromVersion, kSchemaVersion);
  EXPECT_EQ(result.toVersion, kSchemaVersion + 1);
  EXPECT_EQ(scalar(db, "PRAGMA user_version").toInt(), kSchemaVersion + 1);
  EXPECT_EQ(scalar(db, "SELECT study FROM trial").toString(), "kept");
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM pragma_table_info('trial') WHERE name = 'room'").toInt(), 1);
  EXPECT_EQ(scalar(db, "SELECT name FROM schema_migration WHERE version = 2").toString(), "extra");
}

TEST_F(DatabaseOpenTest, NewerSchemaIsRefusedAndNotTouched) {
  const std::string file = path("study.sqlite");
  {
    StoreOptions options;
    options.migrations = withExtra("CREATE TABLE from_the_future(x INTEGER)");
    Database db;
    ASSERT_TRUE(db.open(file, options).ok());
  }
  const std::string before = readFileBytes(file);
  Database db;
  const OpenResult result = db.open(file);
  EXPECT_EQ(result.outcome, SchemaOutcome::NewerIncompatible);
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(result.fromVersion, kSchemaVersion + 1);
  EXPECT_NE(result.message.find(file), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("newer"), std::string::npos) << result.message;
  EXPECT_FALSE(db.isOpen());
  EXPECT_EQ(readFileBytes(file), before);
}

TEST_F(DatabaseOpenTest, MigrationFailingHalfwayLeavesTheFileAsItWas) {
  const std::string file = path("study.sqlite");
  std::string schemaBefore;
  {
    Database db;
    ASSERT_TRUE(db.open(file).ok());
    QSqlQuery(db.connection()).exec("INSERT INTO trial(study, started_at) VALUES ('kept', '2026-01-01T00:00:00.000Z')");
    schemaBefore = schemaText(db);
  }
  const std::string bytesBefore = readFileBytes(file);
  StoreOptions options;
  // The first two statements succeed, the third fails: all three must be undone.
  options.migrations = withExtra(
      "CREATE TABLE half_done(x INTEGER); UPDATE trial SET study = 'changed'; INSERT INTO no_such_table VALUES (1)",
      "broken");
  {
    Database db;
    const OpenResult result = db.open(file, options);
    EXPECT_EQ(result.outcome, SchemaOutcome::Failed);
    EXPECT_FALSE(result.ok());
    EXPECT_NE(result.message.find("migration 2 (broken)"), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("statement 3"), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("no_such_table"), std::string::npos) << result.message;
  }
  EXPECT_EQ(readFileBytes(file), bytesBefore);
  Database db;
  ASSERT_EQ(db.open(file).outcome, SchemaOutcome::Current);
  EXPECT_EQ(schemaText(db), schemaBefore);
  EXPECT_EQ(scalar(db, "PRAGMA user_version").toInt(), kSchemaVersion);
  EXPECT_EQ(scalar(db, "SELECT study FROM trial").toString(), "kept");
}

TEST_F(DatabaseOpenTest, NonSqliteFileIsRefusedByName) {
  const std::string file = path("notes.sqlite");
  writeFileBytes(file, "participant notes, not a database\n");
  Database db;
  const OpenResult result = db.open(file);
  EXPECT_EQ(result.outcome, SchemaOutcome::Failed);
  EXPECT_NE(result.message.find(file), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("not an SQLite database"), std::string::npos) << result.message;
  EXPECT_EQ(readFileBytes(file), "participant notes, not a database\n");
}

TEST_F(DatabaseOpenTest, TruncatedDatabaseIsDetectedAndLeftUntouched) {
  const std::string file = path("study.sqlite");
  {
    Database db;
    ASSERT_TRUE(db.open(file).ok());
    QSqlQuery q(db.connection());
    q.exec("BEGIN");
    for (int i = 0; i < 2000; ++i)
      q.exec(QString("INSERT INTO event(trial_id, t_ms, kind) VALUES (NULL, %1, 'marker')").arg(i));
    q.exec("COMMIT");
  }
  // The trial_id foreign key is NULL above (allowed); the table spans many pages.
  std::string bytes = readFileBytes(file);
  ASSERT_GT(bytes.size(), 8u * 4096);
  bytes.resize(bytes.size() / 2);
  writeFileBytes(file, bytes);
  Database db;
  const OpenResult result = db.open(file);
  EXPECT_EQ(result.outcome, SchemaOutcome::Failed);
  EXPECT_NE(result.message.find(file), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("corrupt"), std::string::npos) << result.message;
  EXPECT_EQ(readFileBytes(file), bytes);
}

TEST_F(DatabaseOpenTest, CorruptPagesAreDetectedAndLeftUntouched) {
  const std::string file = path("study.sqlite");
  {
    Database db;
    ASSERT_TRUE(db.open(file).ok());
    QSqlQuery q(db.connection());
    q.exec("BEGIN");
    for (int i = 0; i < 2000; ++i)
      q.exec(QString("INSERT INTO event(trial_id, t_ms, kind, detail) VALUES (NULL, %1, 'marker', '{}')").arg(i));
    q.exec("COMMIT");
  }
  std::string bytes = readFileBytes(file);
  ASSERT_GT(bytes.size(), 8u * 4096);
  // Overwrite the middle of the file (b-tree pages) with garbage, keep the header page.
  for (size_t i = 4096 * 3; i < 4096 * 6; ++i) bytes[i] = static_cast<char>(0xA5 ^ (i & 0xff));
  writeFileBytes(file, bytes);
  Database db;
  const OpenResult result = db.open(file);
  EXPECT_EQ(result.outcome, SchemaOutcome::Failed);
  EXPECT_NE(result.message.find("corrupt"), std::string::npos) << result.message;
  EXPECT_EQ(readFileBytes(file), bytes);
}
