// eiha annotations and eiha export --with-media, end to end with the built eiha
// binary on a study database the test builds with known coded events: the rows
// printed (times as m:ss.mmm, lengths, sources, comments) worked out by hand,
// the --coder filter, and a copy that would overwrite another file refused.

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <sstream>
#include <string>
#include <vector>

#include "sessions/coding_dao.h"
#include "sessions/database.h"
#include "sessions/trial_dao.h"
#include "tests/app/support_cluster.h"

namespace {

using eiha::testing::runEiha;

/// The lines of `text`, trailing spaces removed.
std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    line.erase(line.find_last_not_of(' ') + 1);
    lines.push_back(line);
  }
  return lines;
}

class CliCoding : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    database_ = dir_.filePath("study.sqlite");
    eiha::sessions::Database db;
    db.openOrThrow(database_.toStdString());
    trial_ = eiha::sessions::TrialDao(db.connection()).insert({"cli", "P01", "stm", "{}", 7, "{}", ""}, "");
    eiha::sessions::CodingDao dao(db);
    auto add = [&](const char* coder, const char* label, int64_t start, int64_t end, const char* comment) {
      return dao.insertEvent({.trialId = trial_,
                              .coder = coder,
                              .label = label,
                              .start_ms = start,
                              .end_ms = end,
                              .comment = comment});
    };
    ids_ = {add("anna", "robot peek-a-boo turn", 1500, 3000, ""), add("ben", "note", 61234, 61234, "partner laughs"),
            add("anna", "human peek-a-boo turn", 2040, 3520, "")};
  }
  QTemporaryDir dir_;
  QString database_;
  int64_t trial_ = 0;
  std::vector<int64_t> ids_;
};

const char* kHeader =
    "id     coder        label                         start        end length_ms  source            comment";

}  // namespace

TEST_F(CliCoding, AnnotationsListsEveryCodersEventsByTime) {
  ASSERT_EQ(ids_, (std::vector<int64_t>{1, 2, 3}));  // a new database numbers them from 1
  const auto run = runEiha({"annotations", "--db", database_, "--trial", QString::number(trial_)});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  // By start time; m:ss.mmm; length = end - start; a point event lasts 0.
  EXPECT_EQ(linesOf(run.out),
            (std::vector<std::string>{
                kHeader,
                "1      anna         robot peek-a-boo turn      0:01.500   0:03.000      1500  manual",
                "3      anna         human peek-a-boo turn      0:02.040   0:03.520      1480  manual",
                "2      ben          note                       1:01.234   1:01.234         0  manual            "
                "partner laughs"}));
}

TEST_F(CliCoding, AnnotationsCoderFilterShowsThatCoderOnly) {
  const QString trial = QString::number(trial_);
  const auto ben = runEiha({"annotations", "--db", database_, "--trial", trial, "--coder", "ben"});
  ASSERT_EQ(ben.exitCode, 0) << ben.err;
  EXPECT_EQ(linesOf(ben.out),
            (std::vector<std::string>{kHeader,
                                      "2      ben          note                       1:01.234   1:01.234         0  "
                                      "manual            partner laughs"}));
  const auto nobody = runEiha({"annotations", "--db", database_, "--trial", trial, "--coder", "zoe"});
  ASSERT_EQ(nobody.exitCode, 0) << nobody.err;
  EXPECT_EQ(linesOf(nobody.out),
            (std::vector<std::string>{kHeader, "(no coded events in trial " + trial.toStdString() + " by zoe)"}));
  // A trial that does not exist is an error naming it.
  const auto missing = runEiha({"annotations", "--db", database_, "--trial", "99"});
  EXPECT_NE(missing.exitCode, 0);
  EXPECT_NE(missing.err.find("99"), std::string::npos) << missing.err;
}

TEST_F(CliCoding, ExportWithMediaRefusesToOverwriteAnotherFileOfTheSameName) {
  {
    eiha::sessions::Database db;
    db.openOrThrow(database_.toStdString());
    eiha::sessions::CodingDao(db).insertVideoLink({0, trial_, "room/cam.mp4", -500, "room camera"});
  }
  ASSERT_TRUE(QDir(dir_.path()).mkpath("room") && QDir(dir_.path()).mkpath("pack"));
  auto write = [](const QString& path, const QByteArray& bytes) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes);
  };
  write(dir_.filePath("room/cam.mp4"), "the room camera");
  write(dir_.filePath("pack/cam.mp4"), "another camera!");  // same size, other bytes
  const QStringList args = {"export", "--db", database_, "--trial", QString::number(trial_), "--format",
                            "boris",  "--out", dir_.filePath("pack/trial.boris"), "--with-media"};
  const auto refused = runEiha(args);
  EXPECT_NE(refused.exitCode, 0);
  EXPECT_NE(refused.err.find(dir_.filePath("room/cam.mp4").toStdString()), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find(dir_.filePath("pack/cam.mp4").toStdString() + " is a different file of the same name"),
            std::string::npos)
      << refused.err;
  QFile kept(dir_.filePath("pack/cam.mp4"));
  ASSERT_TRUE(kept.open(QIODevice::ReadOnly));
  EXPECT_EQ(kept.readAll(), "another camera!");
  EXPECT_FALSE(QFile::exists(dir_.filePath("pack/trial.boris")));
  // Out of the way, the export copies the video and names it beside the project.
  ASSERT_TRUE(QFile::remove(dir_.filePath("pack/cam.mp4")));
  const auto copied = runEiha(args);
  ASSERT_EQ(copied.exitCode, 0) << copied.err;
  QFile copy(dir_.filePath("pack/cam.mp4"));
  ASSERT_TRUE(copy.open(QIODevice::ReadOnly));
  EXPECT_EQ(copy.readAll(), "the room camera");
}
