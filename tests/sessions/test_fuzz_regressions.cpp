// Inputs the fuzz targets (fuzz/, docs/reliability.md) found breaking the session
// importers, kept in tests/data/fuzz/, each through the same calls as its target:
// refused with an error naming the file and what is wrong, nothing stored.

#include <gtest/gtest.h>

#include <string>

#include "sessions/annotation_dao.h"
#include "sessions/boris_import.h"
#include "sessions/database.h"
#include "sessions/trial_dao.h"
#include "tests/sessions/support_store.h"

using namespace eiha::sessions;
using eiha::testing::errorOf;

namespace {

const std::string kFuzz = std::string(EIHA_TEST_DATA_DIR) + "/fuzz/";

class FuzzRegressionTest : public eiha::testing::StoreTest {
 protected:
  void SetUp() override {
    StoreTest::SetUp();
    db_.openOrThrow(path("study.sqlite"));
    trial_ = TrialDao(db_.connection()).insert({"fuzz", "P01", "stm", "{}", 1, "{}", ""}, "");
  }
  Database db_;
  int64_t trial_ = 0;
};

// A project the workbench exported, one of anna's "robot peek-a-boo turn" state
// events started at 1.5 s and stopped at 1.0 s (the stop's time edited). parse
// returned an annotation ending before its start, and the import failed on the
// database's CHECK (end_ms >= start_ms) with an SQL error naming no file.
TEST_F(FuzzRegressionTest, ABorisStateEventStoppedBeforeItsStartIsRefusedNamingTheEvent) {
  const std::string file = kFuzz + "boris-state-event-stopped-before-its-start";
  const std::string expected =
      file +
      ": observation 'trial-1', event 4: state event 'robot peek-a-boo turn' of 'anna' stopped at 1.000000 s, "
      "before its start at 1.500000 s (events must be in time order)";
  EXPECT_EQ(errorOf([&] { BorisImport::parse(file); }), expected);
  EXPECT_THROW(BorisImport(db_).importInto(trial_, file), ImportError);
  EXPECT_EQ(errorOf([&] { BorisImport(db_).importInto(trial_, file); }), expected);
  EXPECT_TRUE(AnnotationDao(db_.connection()).annotations(trial_).empty());
}

// The same project with the state event's stop at 1e300 s: finite and >= 0, so it passed the
// checks, and the conversion to milliseconds (llround) overflowed int64 (undefined behaviour;
// on x86-64 a negative time that then read as "stopped before its start").
TEST_F(FuzzRegressionTest, ABorisEventTimeBeyondInt64MillisecondsIsRefusedNamingTheEvent) {
  const std::string file = kFuzz + "boris-event-time-beyond-int64-milliseconds";
  const std::string expected =
      file + ": observation 'trial-1', event 4: expected [time_s from 0 to 1e9, subject, code, ...]";
  EXPECT_EQ(errorOf([&] { BorisImport::parse(file); }), expected);
  EXPECT_EQ(errorOf([&] { BorisImport(db_).importInto(trial_, file); }), expected);
  EXPECT_TRUE(AnnotationDao(db_.connection()).annotations(trial_).empty());
}

}  // namespace
