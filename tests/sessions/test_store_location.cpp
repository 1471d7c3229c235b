// Where a study lives: file paths and postgresql:// URLs as --db and the
// window's "Open study" take them, with the errors a user sees.

#include <gtest/gtest.h>

#include "sessions/database.h"
#include "sessions/store_location.h"
#include "tests/sessions/support_store.h"

using eiha::sessions::StoreBackend;
using eiha::sessions::StoreLocation;
using eiha::testing::errorOf;

TEST(StoreLocation, AFilePathIsSqlite) {
  const StoreLocation file = StoreLocation::parse("/data/lab/study.sqlite");
  EXPECT_EQ(file.backend, StoreBackend::Sqlite);
  EXPECT_EQ(file.text, "/data/lab/study.sqlite");
  EXPECT_EQ(file.describe(), "/data/lab/study.sqlite");
  EXPECT_EQ(StoreLocation::parse("relative/study.db").backend, StoreBackend::Sqlite);
}

TEST(StoreLocation, APostgresqlUrlNamesUserHostPortAndDatabase) {
  const StoreLocation url = StoreLocation::parse("postgresql://anna@db.lab.example:6543/turn_taking");
  EXPECT_EQ(url.backend, StoreBackend::Postgresql);
  EXPECT_EQ(url.user, "anna");
  EXPECT_EQ(url.host, "db.lab.example");
  EXPECT_EQ(url.port, 6543);
  EXPECT_EQ(url.database, "turn_taking");
  EXPECT_EQ(url.describe(), "postgresql://anna@db.lab.example:6543/turn_taking");

  const StoreLocation defaults = StoreLocation::parse("postgres://127.0.0.1/study");
  EXPECT_EQ(defaults.user, "");
  EXPECT_EQ(defaults.port, 5432);
  EXPECT_EQ(defaults.describe(), "postgresql://127.0.0.1:5432/study");

  // A unix socket folder, percent-encoded, and an encoded user name.
  const StoreLocation socket =
      StoreLocation::parse("postgresql://j%C3%B6rg@%2Fvar%2Frun%2Fpostgresql/study?sslmode=disable");
  EXPECT_EQ(socket.user, "jörg");
  EXPECT_EQ(socket.host, "/var/run/postgresql");
  EXPECT_EQ(socket.sslmode, "disable");
  EXPECT_EQ(StoreLocation::parse("postgresql://[::1]:7000/s").host, "::1");
  EXPECT_EQ(StoreLocation::parse("postgresql://[::1]:7000/s").port, 7000);
}

TEST(StoreLocation, APasswordInTheUrlIsRefusedNamingWhereItBelongs) {
  const std::string error = errorOf([] { StoreLocation::parse("postgresql://anna:secret@db/study"); });
  EXPECT_NE(error.find("'postgresql://anna:secret@db/study'"), std::string::npos) << error;
  EXPECT_NE(error.find("a password does not belong in the URL"), std::string::npos) << error;
  EXPECT_NE(error.find("~/.pgpass or PGPASSWORD"), std::string::npos) << error;
  EXPECT_NE(errorOf([] {
              StoreLocation::parse("postgresql://anna@db/study?password=x");
            }).find("a password does not belong in the URL"),
            std::string::npos);
}

TEST(StoreLocation, MalformedUrlsAreRefusedByName) {
  struct Case {
    const char* url;
    const char* why;
  } cases[] = {
      {"postgresql://anna@db", "no database name"},
      {"postgresql://anna@db/", "no database name"},
      {"postgresql://anna@/study", "no host"},
      {"postgresql://db:0/study", "the port '0' is not a number from 1 to 65535"},
      {"postgresql://db:65536/study", "the port '65536' is not a number from 1 to 65535"},
      {"postgresql://db:54x/study", "the port '54x' is not a number from 1 to 65535"},
      {"postgresql://db/study?application=eiha", "unknown parameter 'application'"},
      {"postgresql://db/study?sslmode=sometimes", "unknown sslmode 'sometimes'"},
      {"postgresql://db/a/b", "the database name contains '/'"},
      {"postgresql://@db/study", "empty user name"},
      {"postgresql://db/st%zzudy", "bad percent escape"},
  };
  for (const Case& c : cases) {
    const std::string error = errorOf([&] { StoreLocation::parse(c.url); });
    EXPECT_NE(error.find(std::string("'") + c.url + "'"), std::string::npos) << c.url << ": " << error;
    EXPECT_NE(error.find(c.why), std::string::npos) << c.url << ": " << error;
  }
  EXPECT_NE(
      errorOf([] { StoreLocation::parse("mysql://db/study"); }).find("unknown kind of database URL 'mysql://db/study'"),
      std::string::npos);
  EXPECT_NE(errorOf([] { StoreLocation::parse(""); }).find("no study database given"), std::string::npos);
}

TEST(StoreLocation, DatabaseOpenNamesABadUrl) {
  eiha::sessions::Database db;
  const auto result = db.open("postgresql://anna:pw@127.0.0.1/study");
  EXPECT_FALSE(result.ok());
  EXPECT_NE(result.message.find("'postgresql://anna:pw@127.0.0.1/study'"), std::string::npos) << result.message;
  EXPECT_FALSE(db.isOpen());
}
