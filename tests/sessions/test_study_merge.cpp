// Merging study databases: every table that belongs to a trial comes along with
// renumbered ids, media files are copied, the study-wide coding scheme and
// coders are added once, and a second merge of the same input adds nothing.
// Copying between an SQLite file and a real PostgreSQL server, both ways, the same.

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>

#include "sessions/coding_dao.h"
#include "sessions/database.h"
#include "sessions/frame_dao.h"
#include "sessions/media_dao.h"
#include "sessions/study_merge.h"
#include "sessions/trial_dao.h"
#include "tests/support/postgres_server.h"
#include "sessions/sql_util.h"
#include "tests/sessions/support_store.h"

using namespace eiha::sessions;
using eiha::testing::errorOf;
using eiha::testing::scalar;

namespace {

class StudyMergeTest : public eiha::testing::StoreTest {
 protected:
  /// An input in its own folder with two trials: 1 recorded (token, frames, events,
  /// a video, coded and imported annotations), 2 without token (imported long ago).
  std::string makeInput() {
    QDir().mkpath(QString::fromStdString(path("in")));
    const std::string file = path("in/study.sqlite");
    Database db;
    db.openOrThrow(file);
    for (const char* sql : {
             "INSERT INTO trial(id, study, condition, seed, started_at, ended_at, status, outcome, recorder_token) "
             "VALUES (1, 'pilot', 'stm', '18446744073709551615', '2026-03-02T09:15:00.000Z', "
             "'2026-03-02T09:25:00.000Z', 'complete', '{\"x\":1}', 'tok-1')",
             "INSERT INTO trial(id, study, condition, seed, started_at, status) VALUES "
             "(2, 'pilot', 'none', '5', '2026-03-02T10:00:00.000Z', 'aborted')",
             "INSERT INTO sensor VALUES (1, 0, 'face', 'vision', 0, 1, 3)",
             "INSERT INTO frame(trial_id, step, t_ms, raw, quantised, action, reward, attention, hide_score, "
             "drum_score) VALUES (1, 0, 0, x'0102', x'03', 'idle', 0.5, 1, 0, 0), "
             "(1, 1, 100, x'0405', x'06', 'hide-face', 0.25, 1, 0.5, 0)",
             "INSERT INTO experience(trial_id, id, created_step, value, value_step) VALUES (1, 4, 0, 0.5, 1)",
             "INSERT INTO neighbour VALUES (1, 1, 0, 4, 0.1, 0.5, 2)",
             "INSERT INTO event(id, trial_id, t_ms, kind, value) VALUES (10, 1, 100, 'beat', 0.8), "
             "(11, 2, 200, 'marker', 0)",
             "INSERT INTO media(id, trial_id, kind, path) VALUES (3, 1, 'robot_camera', "
             "'study.sqlite-media/trial-1-robot_camera.avi')",
             "INSERT INTO media_frame VALUES (3, 0, 0), (3, 1, 100)",
             "INSERT INTO video_link(trial_id, path, offset_ms) VALUES (1, 'scene.mp4', 250)",
             "INSERT INTO coder VALUES ('ana', '2026-03-02T11:00:00.000Z')",
             "INSERT INTO coding_code(study, key, name) VALUES ('pilot', 'h', 'hide')",
             "INSERT INTO annotation_import(id, trial_id, format, source_path, content_sha256, imported_at, "
             "annotations) VALUES (7, 1, 'eaf', '/x.eaf', 'abc', '2026-03-02T11:00:00.000Z', 1)",
             "INSERT INTO annotation(id, trial_id, coder, tier, start_ms, end_ms, source, import_id, created_at, "
             "modified_at) VALUES (20, 1, 'ana', 'hide', 0, 100, 'imported', 7, 'c', 'm'), "
             "(21, 1, 'ana', 'hide', 200, 300, 'manual', NULL, 'c', 'm')"})
      execOrThrow(db.connection(), sql);
    QDir().mkpath(QString::fromStdString(path("in/study.sqlite-media")));
    eiha::testing::writeFileBytes(path("in/study.sqlite-media/trial-1-robot_camera.avi"), "RIFF video bytes");
    return file;
  }
};

TEST_F(StudyMergeTest, CopiesEveryRowOfATrialWithNewIdsAndOnlyOnce) {
  const std::string input = makeInput();
  Database out;
  out.openOrThrow(path("out.sqlite"));
  // One trial already there, so the input's trials become 2 and 3.
  execOrThrow(out.connection(), "INSERT INTO trial(study, started_at, status) VALUES ('other', 'x', 'complete')");
  execOrThrow(out.connection(), "INSERT INTO coder VALUES ('ana', 'earlier')");

  const MergeReport first = mergeStudy(out, input);
  EXPECT_EQ(first.copied, 2);
  EXPECT_EQ(first.skipped, 0);
  EXPECT_TRUE(first.warnings.empty());
  EXPECT_EQ(scalar(out, "SELECT group_concat(id || ':' || condition || ':' || seed, ',') FROM trial WHERE id > 1")
                .toString(),
            "2:stm:18446744073709551615,3:none:5");
  EXPECT_EQ(scalar(out, "SELECT recorder_token FROM trial WHERE id = 2").toString(), "tok-1");
  EXPECT_EQ(scalar(out, "SELECT outcome FROM trial WHERE id = 2").toString(), "{\"x\":1}");
  EXPECT_EQ(scalar(out, "SELECT count(*) FROM sensor WHERE trial_id = 2").toInt(), 1);
  EXPECT_EQ(scalar(out, "SELECT group_concat(hex(raw), ',') FROM frame WHERE trial_id = 2").toString(), "0102,0405");
  EXPECT_EQ(scalar(out, "SELECT experience_id FROM neighbour WHERE trial_id = 2").toInt(), 4);
  EXPECT_EQ(scalar(out, "SELECT id FROM experience WHERE trial_id = 2").toInt(), 4);
  EXPECT_EQ(scalar(out, "SELECT kind FROM event WHERE trial_id = 2").toString(), "beat");
  EXPECT_EQ(scalar(out, "SELECT kind FROM event WHERE trial_id = 3").toString(), "marker");
  // The video file is copied beside the output under the new trial id.
  EXPECT_EQ(scalar(out, "SELECT path FROM media WHERE trial_id = 2").toString(),
            "out.sqlite-media/trial-2-robot_camera.avi");
  EXPECT_EQ(eiha::testing::readFileBytes(path("out.sqlite-media/trial-2-robot_camera.avi")), "RIFF video bytes");
  EXPECT_EQ(scalar(out, "SELECT count(*) FROM media_frame f JOIN media m ON m.id = f.media_id WHERE m.trial_id = 2")
                .toInt(),
            2);
  // A linked video relative to the input's folder keeps pointing at the same file.
  EXPECT_EQ(scalar(out, "SELECT path FROM video_link WHERE trial_id = 2").toString().toStdString(),
            path("in") + "/scene.mp4");
  // The imported annotation points at the copied import, the manual one at none.
  EXPECT_EQ(scalar(out, "SELECT count(*) FROM annotation a JOIN annotation_import i ON i.id = a.import_id "
                        "WHERE a.trial_id = 2 AND i.trial_id = 2 AND a.start_ms = 0")
                .toInt(),
            1);
  EXPECT_EQ(scalar(out, "SELECT count(*) FROM annotation WHERE trial_id = 2 AND import_id IS NULL").toInt(), 1);
  EXPECT_EQ(scalar(out, "SELECT created_at FROM coder WHERE name = 'ana'").toString(), "earlier");
  EXPECT_EQ(scalar(out, "SELECT count(*) FROM coding_code").toInt(), 1);

  const MergeReport second = mergeStudy(out, input);
  EXPECT_EQ(second.copied, 0);
  EXPECT_EQ(second.skipped, 2);
  EXPECT_EQ(scalar(out, "SELECT count(*) FROM trial").toInt(), 3);
  EXPECT_EQ(scalar(out, "SELECT count(*) FROM frame").toInt(), 2);
  EXPECT_EQ(scalar(out, "SELECT count(*) FROM annotation").toInt(), 2);
  EXPECT_EQ(scalar(out, "SELECT count(*) FROM coding_code").toInt(), 1);
}

TEST_F(StudyMergeTest, AMissingMediaFileIsReportedAndItsReferenceKept) {
  const std::string input = makeInput();
  QFile::remove(QString::fromStdString(path("in/study.sqlite-media/trial-1-robot_camera.avi")));
  Database out;
  out.openOrThrow(path("out.sqlite"));
  const MergeReport report = mergeStudy(out, input);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("trial-1-robot_camera.avi not found"), std::string::npos) << report.warnings[0];
  EXPECT_EQ(scalar(out, "SELECT path FROM media").toString().toStdString(),
            path("in") + "/study.sqlite-media/trial-1-robot_camera.avi");
}

TEST_F(StudyMergeTest, RefusesANonDatabaseAndTheOutputItself) {
  Database out;
  out.openOrThrow(path("out.sqlite"));
  eiha::testing::writeFileBytes(path("notes.txt"), "not a database at all, just some text\n");
  EXPECT_NE(errorOf([&] { mergeStudy(out, path("notes.txt")); }).find("notes.txt"), std::string::npos);
  EXPECT_NE(errorOf([&] { mergeStudy(out, path("out.sqlite")); }).find("is the output database itself"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { mergeStudy(out, path("missing.sqlite")); }).find("missing.sqlite: no such file"),
            std::string::npos);
}

/// Copies between an SQLite file and the test's PostgreSQL server.
class StudyCopyTest : public StudyMergeTest {
 protected:
  void SetUp() override {
    StudyMergeTest::SetUp();
    server_ = eiha::testing::PostgresServer::shared();
    if (!server_) GTEST_SKIP() << "no PostgreSQL server for the test: " << eiha::testing::PostgresServer::sharedError();
    url_ = server_->createDatabase();
  }
  void TearDown() override {
    if (server_ && !url_.empty()) server_->dropDatabase(url_);
  }
  eiha::testing::PostgresServer* server_ = nullptr;
  std::string url_;
};

TEST_F(StudyCopyTest, CopiesWholeTrialsIntoPostgresqlAndBackWithoutDuplicating) {
  const std::string input = makeInput();
  Database lab;
  lab.openOrThrow(url_);
  // One trial already there, so the input's trials become 2 and 3.
  execOrThrow(lab.connection(), "INSERT INTO trial(study, started_at, status) VALUES ('other', 'x', 'complete')");

  const MergeReport first = copyStudy(input, lab);
  EXPECT_EQ(first.copied, 2);
  EXPECT_EQ(first.skipped, 0);
  EXPECT_TRUE(first.warnings.empty());
  const auto trials = TrialDao(lab.connection()).all();
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[1].id, 2);
  EXPECT_EQ(trials[1].condition, "stm");
  EXPECT_EQ(trials[1].seed, 18446744073709551615ull);
  EXPECT_EQ(trials[1].outcomeJson, "{\"x\":1}");
  EXPECT_EQ(trials[2].id, 3);
  EXPECT_EQ(trials[2].status, "aborted");
  EXPECT_EQ(scalar(lab, "SELECT recorder_token FROM trial WHERE id = 2").toString(), "tok-1");
  EXPECT_EQ(scalar(lab, "SELECT count(*) FROM sensor WHERE trial_id = 2").toInt(), 1);
  QSqlQuery raw(lab.connection());
  ASSERT_TRUE(raw.exec("SELECT raw, quantised FROM frame WHERE trial_id = 2 ORDER BY step"));
  ASSERT_TRUE(raw.next());
  EXPECT_EQ(raw.value(0).toByteArray(), QByteArray("\x01\x02", 2));
  EXPECT_EQ(raw.value(1).toByteArray(), QByteArray("\x03", 1));
  ASSERT_TRUE(raw.next());
  EXPECT_EQ(raw.value(0).toByteArray(), QByteArray("\x04\x05", 2));
  EXPECT_EQ(scalar(lab, "SELECT reward FROM frame WHERE trial_id = 2 AND step = 1").toDouble(), 0.25);
  EXPECT_EQ(scalar(lab, "SELECT experience_id FROM neighbour WHERE trial_id = 2").toInt(), 4);
  EXPECT_EQ(scalar(lab, "SELECT id FROM experience WHERE trial_id = 2").toInt(), 4);
  EXPECT_EQ(scalar(lab, "SELECT kind FROM event WHERE trial_id = 2").toString(), "beat");
  EXPECT_EQ(scalar(lab, "SELECT kind FROM event WHERE trial_id = 3").toString(), "marker");
  // PostgreSQL has no folder: the media file beside the input is referenced where it is.
  const std::string video = path("in") + "/study.sqlite-media/trial-1-robot_camera.avi";
  EXPECT_EQ(scalar(lab, "SELECT path FROM media WHERE trial_id = 2").toString().toStdString(), video);
  EXPECT_EQ(scalar(lab, "SELECT count(*) FROM media_frame f JOIN media m ON m.id = f.media_id WHERE m.trial_id = 2")
                .toInt(),
            2);
  EXPECT_EQ(scalar(lab, "SELECT path FROM video_link WHERE trial_id = 2").toString().toStdString(),
            path("in") + "/scene.mp4");
  EXPECT_EQ(scalar(lab, "SELECT count(*) FROM annotation a JOIN annotation_import i ON i.id = a.import_id "
                        "WHERE a.trial_id = 2 AND i.trial_id = 2 AND a.start_ms = 0")
                .toInt(),
            1);
  EXPECT_EQ(scalar(lab, "SELECT count(*) FROM annotation WHERE trial_id = 2 AND import_id IS NULL").toInt(), 1);
  EXPECT_EQ(CodingDao(lab).coders(), (std::vector<std::string>{"ana"}));
  EXPECT_EQ(CodingDao(lab).codes("pilot").size(), 1u);

  const MergeReport again = copyStudy(input, lab);
  EXPECT_EQ(again.copied, 0);
  EXPECT_EQ(again.skipped, 2);
  EXPECT_EQ(scalar(lab, "SELECT count(*) FROM trial").toInt(), 3);
  EXPECT_EQ(scalar(lab, "SELECT count(*) FROM frame").toInt(), 2);
  EXPECT_EQ(scalar(lab, "SELECT count(*) FROM annotation").toInt(), 2);

  // And back into a new file: all three trials, renumbered 1..3, the media reference kept.
  Database back;
  back.openOrThrow(path("back.sqlite"));
  const MergeReport home = copyStudy(lab, back);
  EXPECT_EQ(home.copied, 3);
  EXPECT_EQ(scalar(back, "SELECT group_concat(id || ':' || study || ':' || seed, ',') FROM trial").toString(),
            "1:other:0,2:pilot:18446744073709551615,3:pilot:5");
  EXPECT_EQ(scalar(back, "SELECT group_concat(hex(raw), ',') FROM frame WHERE trial_id = 2").toString(), "0102,0405");
  EXPECT_EQ(scalar(back, "SELECT path FROM media WHERE trial_id = 2").toString().toStdString(), video);
  EXPECT_EQ(MediaDao(back.connection()).frameTimes(scalar(back, "SELECT id FROM media").toLongLong()),
            (std::vector<int64_t>{0, 100}));
  EXPECT_EQ(scalar(back, "SELECT count(*) FROM annotation WHERE trial_id = 2").toInt(), 2);
  EXPECT_EQ(copyStudy(lab, back).copied, 0);
  EXPECT_EQ(copyStudy(url_, back).skipped, 3);
  EXPECT_EQ(scalar(back, "SELECT count(*) FROM trial").toInt(), 3);
}

TEST_F(StudyCopyTest, RefusesToCopyADatabaseIntoItself) {
  Database lab;
  lab.openOrThrow(url_);
  EXPECT_NE(errorOf([&] { copyStudy(url_, lab); }).find("is the output database itself"), std::string::npos);
  EXPECT_NE(errorOf([&] { copyStudy(path("missing.sqlite"), lab); }).find("missing.sqlite: no such file"),
            std::string::npos);
}

}  // namespace
