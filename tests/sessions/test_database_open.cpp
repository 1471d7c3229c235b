// Opening a study database: every outcome of the schema migrations (on SQLite
// and on PostgreSQL), file permissions, and files that are not (valid) SQLite
// databases.

#include <gtest/gtest.h>

#include <QSqlQuery>
#include <QSqlRecord>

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

/// The schema outcomes, once per back end.
class SchemaOutcomeTest : public eiha::testing::BackendTest {
 protected:
  /// The built-in migrations of this back end and one more.
  std::vector<Migration> withExtra(const std::string& sql, const std::string& name = "extra") const {
    auto migrations = SchemaManager::builtInMigrations(SqlDialect::of(GetParam()).migrationFolder());
    migrations.push_back({kSchemaVersion + 1, name, sql});
    return migrations;
  }
};

/// The tables and their columns, one line per table, sorted (either back end).
std::string tablesAndColumns(Database& db) {
  QStringList tables = db.connection().tables();
  tables.sort();
  std::string all;
  for (const QString& table : tables) {
    const QSqlRecord record = db.connection().record(table);
    all += table.toStdString() + ":";
    for (int i = 0; i < record.count(); ++i) all += " " + record.fieldName(i).toStdString();
    all += "\n";
  }
  return all;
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

TEST(SchemaManagerTest, KeepsDollarQuotedFunctionBodiesWhole) {
  const auto statements = SchemaManager::splitStatements(
      "CREATE FUNCTION f() RETURNS trigger LANGUAGE plpgsql AS $$\nBEGIN\n  RAISE EXCEPTION 'no; never';\n  "
      "RETURN NULL;\nEND\n$$;\nCREATE TRIGGER t AFTER INSERT ON a FOR EACH ROW EXECUTE FUNCTION f()");
  ASSERT_EQ(statements.size(), 2u);
  EXPECT_EQ(statements[0],
            "CREATE FUNCTION f() RETURNS trigger LANGUAGE plpgsql AS $$\nBEGIN\n  RAISE EXCEPTION 'no; never';\n  "
            "RETURN NULL;\nEND\n$$");
  EXPECT_EQ(statements[1], "CREATE TRIGGER t AFTER INSERT ON a FOR EACH ROW EXECUTE FUNCTION f()");
}

TEST(SchemaManagerTest, PostgresqlMigrationsHaveTheSameNumbersAndNames) {
  const auto sqlite = SchemaManager::builtInMigrations();
  const auto postgresql = SchemaManager::builtInMigrations(SqlDialect::postgresql().migrationFolder());
  ASSERT_EQ(postgresql.size(), sqlite.size());
  for (size_t i = 0; i < sqlite.size(); ++i) {
    EXPECT_EQ(postgresql[i].version, sqlite[i].version);
    EXPECT_EQ(postgresql[i].name, sqlite[i].name);
  }
}

TEST(SchemaManagerTest, BuiltInMigrationsReachTheCodesVersion) {
  const auto migrations = SchemaManager::builtInMigrations();
  ASSERT_EQ(static_cast<int>(migrations.size()), kSchemaVersion);
  EXPECT_EQ(migrations.front().version, 1);
  EXPECT_EQ(migrations.front().name, "initial");
  EXPECT_EQ(migrations.at(1).name, "coding");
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

TEST_P(SchemaOutcomeTest, ReopeningIsCurrent) {
  const std::string file = store();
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

TEST_P(SchemaOutcomeTest, OlderSchemaIsUpgradedKeepingData) {
  const std::string file = store();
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
  EXPECT_EQ(SchemaManager::version(db.connection()), kSchemaVersion + 1);
  if (!onPostgresql()) EXPECT_EQ(scalar(db, "PRAGMA user_version").toInt(), kSchemaVersion + 1);
  EXPECT_EQ(scalar(db, "SELECT study FROM trial").toString(), "kept");
  EXPECT_TRUE(db.connection().record("trial").contains("room"));
  EXPECT_TRUE(db.connection().tables().contains("extra_table"));
  EXPECT_EQ(
      scalar(db, "SELECT name FROM schema_migration WHERE version = " + std::to_string(kSchemaVersion + 1)).toString(),
      "extra");
}

TEST_P(SchemaOutcomeTest, NewerSchemaIsRefusedAndNotTouched) {
  const std::string file = store();
  std::string schemaBefore;
  {
    StoreOptions options;
    options.migrations = withExtra("CREATE TABLE from_the_future(x INTEGER)");
    Database db;
    ASSERT_TRUE(db.open(file, options).ok());
    schemaBefore = tablesAndColumns(db);
  }
  const std::string before = onPostgresql() ? "" : readFileBytes(file);
  Database db;
  const OpenResult result = db.open(file);
  EXPECT_EQ(result.outcome, SchemaOutcome::NewerIncompatible);
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(result.fromVersion, kSchemaVersion + 1);
  EXPECT_NE(result.message.find(file), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("newer"), std::string::npos) << result.message;
  EXPECT_FALSE(db.isOpen());
  if (!onPostgresql()) EXPECT_EQ(readFileBytes(file), before);
  StoreOptions future;
  future.migrations = withExtra("CREATE TABLE from_the_future(x INTEGER)");
  ASSERT_EQ(db.open(file, future).outcome, SchemaOutcome::Current);
  EXPECT_EQ(tablesAndColumns(db), schemaBefore);
}

TEST_P(SchemaOutcomeTest, MigrationFailingHalfwayLeavesTheFileAsItWas) {
  const std::string file = store();
  std::string schemaBefore;
  {
    Database db;
    ASSERT_TRUE(db.open(file).ok());
    QSqlQuery(db.connection()).exec("INSERT INTO trial(study, started_at) VALUES ('kept', '2026-01-01T00:00:00.000Z')");
    schemaBefore = onPostgresql() ? tablesAndColumns(db) : schemaText(db);
  }
  const std::string bytesBefore = onPostgresql() ? "" : readFileBytes(file);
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
    EXPECT_NE(result.message.find("migration " + std::to_string(kSchemaVersion + 1) + " (broken)"), std::string::npos)
        << result.message;
    EXPECT_NE(result.message.find("statement 3"), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("no_such_table"), std::string::npos) << result.message;
  }
  if (!onPostgresql()) EXPECT_EQ(readFileBytes(file), bytesBefore);
  Database db;
  ASSERT_EQ(db.open(file).outcome, SchemaOutcome::Current);
  EXPECT_EQ(onPostgresql() ? tablesAndColumns(db) : schemaText(db), schemaBefore);
  EXPECT_EQ(SchemaManager::version(db.connection()), kSchemaVersion);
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

// Migration 2 (coding): outcomes on real version-1 files.

namespace {

/// Only the initial migration, to write a file as the version-1 program did.
StoreOptions versionOne() {
  StoreOptions options;
  options.migrations = {SchemaManager::builtInMigrations().front()};
  return options;
}

/// A version-1 file with one trial and two annotations as that schema stored them.
void writeVersionOneFile(const std::string& file) {
  Database db;
  ASSERT_TRUE(db.open(file, versionOne()).ok());
  ASSERT_EQ(scalar(db, "PRAGMA user_version").toInt(), 1);
  QSqlQuery q(db.connection());
  ASSERT_TRUE(q.exec("INSERT INTO trial(id, study, started_at) VALUES (4, 'pilot', '2026-01-01T00:00:00.000Z')"));
  ASSERT_TRUE(
      q.exec("INSERT INTO annotation(id, trial_id, coder, tier, label, start_ms, end_ms, source, created_at, "
             "modified_at) VALUES (7, 4, 'anna', 'turns', 'robot peek-a-boo turn', 1200, 3400, 'manual', "
             "'2026-01-02T10:00:00.000Z', '2026-01-02T10:05:00.000Z'), (9, 4, 'ben', 'notes', 'odd', 50, 50, "
             "'imported', '2026-01-03T10:00:00.000Z', '2026-01-03T10:00:00.000Z')"));
}

}  // namespace

TEST_F(DatabaseOpenTest, CodingMigrationUpgradesAVersionOneFileKeepingItsAnnotations) {
  const std::string file = path("study.sqlite");
  writeVersionOneFile(file);
  Database db;
  const OpenResult result = db.open(file);
  ASSERT_EQ(result.outcome, SchemaOutcome::Upgraded) << result.message;
  EXPECT_EQ(result.fromVersion, 1);
  EXPECT_EQ(result.toVersion, 2);
  EXPECT_EQ(scalar(db, "SELECT name FROM schema_migration WHERE version = 2").toString(), "coding");
  // Every column of both rows as written by the version-1 schema, the new ones at their defaults.
  EXPECT_EQ(scalar(db,
                   "SELECT group_concat(id || '|' || trial_id || '|' || coder || '|' || tier || '|' || label || '|' "
                   "|| start_ms || '|' || end_ms || '|' || source || '|' || created_at || '|' || modified_at || '|' "
                   "|| comment || '|' || coalesce(import_id, 'null'), ';') FROM (SELECT * FROM annotation ORDER BY id)")
                .toString()
                .toStdString(),
            "7|4|anna|turns|robot peek-a-boo turn|1200|3400|manual|2026-01-02T10:00:00.000Z|2026-01-02T10:05:00.000Z||"
            "null;9|4|ben|notes|odd|50|50|imported|2026-01-03T10:00:00.000Z|2026-01-03T10:00:00.000Z||null");
  for (const char* table : {"coding_code", "coder", "video_link", "annotation_import"})
    EXPECT_EQ(scalar(db, std::string("SELECT count(*) FROM sqlite_master WHERE type='table' AND name='") + table + "'")
                  .toInt(),
              1)
        << table;
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM sqlite_master WHERE name = 'annotation_v2'").toInt(), 0);
  // The new source is accepted, an unknown one still refused, and ids continue after the kept rows.
  QSqlQuery q(db.connection());
  EXPECT_TRUE(
      q.exec("INSERT INTO annotation(trial_id, tier, label, start_ms, end_ms, source, created_at, modified_at) "
             "VALUES (4, 't', 'l', 0, 1, 'proposed-accepted', 'x', 'x')"));
  EXPECT_EQ(q.lastInsertId().toLongLong(), 10);
  EXPECT_FALSE(
      q.exec("INSERT INTO annotation(trial_id, tier, label, start_ms, end_ms, source, created_at, modified_at) "
             "VALUES (4, 't', 'l', 0, 1, 'guessed', 'x', 'x')"));
  // Deleting the trial still removes its annotations (the rebuilt table kept its foreign key).
  ASSERT_TRUE(q.exec("DELETE FROM trial WHERE id = 4"));
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM annotation").toInt(), 0);
  EXPECT_EQ(db.integrityCheck(), "ok");
}

TEST_F(DatabaseOpenTest, CodingMigrationCreatesTheCodingTablesInAnEmptyFile) {
  Database db;
  const OpenResult result = db.open(path("new.sqlite"));
  ASSERT_EQ(result.outcome, SchemaOutcome::Created) << result.message;
  EXPECT_EQ(result.toVersion, 2);
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM schema_migration").toInt(), 2);
  EXPECT_EQ(
      scalar(db, "SELECT count(*) FROM pragma_table_info('annotation') WHERE name IN ('comment', 'import_id')").toInt(),
      2);
  // The CHECKs of coding_code: a colour must be #rrggbb, a kind state or point, keys unique per study.
  auto insertCode = [&](const std::string& values) {
    return QSqlQuery(db.connection())
        .exec(
            QString::fromStdString("INSERT INTO coding_code(study, key, name, colour, kind) VALUES (" + values + ")"));
  };
  EXPECT_TRUE(insertCode("'s', 'P', 'a', '#00aaFF', 'state'"));
  EXPECT_FALSE(insertCode("'s', 'Q', 'b', 'red', 'state'"));
  EXPECT_FALSE(insertCode("'s', 'Q', 'b', '#000000', 'x'"));
  EXPECT_FALSE(insertCode("'s', 'P', 'b', '#000000', 'point'"));
  EXPECT_TRUE(insertCode("'t', 'P', 'a', '#000000', 'point'"));
  EXPECT_TRUE(insertCode("'s', '', 'c', '#000000', 'point'"));
  EXPECT_TRUE(insertCode("'s', '', 'd', '#000000', 'point'"));
}

TEST_F(DatabaseOpenTest, CodingMigrationFailingIsRolledBackLeavingTheVersionOneFile) {
  const std::string file = path("study.sqlite");
  writeVersionOneFile(file);
  {
    // A table of the same name as one migration 2 creates third: its first two statements succeed, then it fails.
    Database db;
    ASSERT_TRUE(db.open(file, versionOne()).ok());
    ASSERT_TRUE(QSqlQuery(db.connection()).exec("CREATE TABLE coder(x INTEGER)"));
  }
  const std::string bytesBefore = readFileBytes(file);
  {
    Database db;
    const OpenResult result = db.open(file);
    EXPECT_EQ(result.outcome, SchemaOutcome::Failed);
    EXPECT_NE(result.message.find("migration 2 (coding)"), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("statement 3"), std::string::npos) << result.message;
  }
  EXPECT_EQ(readFileBytes(file), bytesBefore);
  Database db;
  ASSERT_TRUE(db.open(file, versionOne()).ok());
  EXPECT_EQ(scalar(db, "PRAGMA user_version").toInt(), 1);
  EXPECT_EQ(
      scalar(db, "SELECT count(*) FROM sqlite_master WHERE name IN ('coding_code', 'coding_code_by_key')").toInt(), 0);
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM pragma_table_info('annotation') WHERE name = 'comment'").toInt(), 0);
  EXPECT_EQ(scalar(db, "SELECT group_concat(id) FROM (SELECT id FROM annotation ORDER BY id)").toString(), "7,9");
}

EIHA_ON_EVERY_BACKEND(SchemaOutcomeTest);
