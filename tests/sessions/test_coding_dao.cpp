// The coding store of Code mode: study coding schemes, coders, coded events,
// external video links and proposed turns, on real SQLite files and on a real
// PostgreSQL server; a coder's events survive the process being killed.

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDir>
#include <QProcess>
#include <QProcessEnvironment>
#include <QSqlQuery>
#include <iostream>
#include <thread>

#include "sessions/annotation_dao.h"
#include "sessions/coding_dao.h"
#include "sessions/database.h"
#include "sessions/event_dao.h"
#include "sessions/trial_dao.h"
#include "tests/sessions/support_store.h"

using namespace eiha::sessions;
using eiha::testing::errorOf;
using eiha::testing::scalar;

namespace {

class CodingDaoTest : public eiha::testing::BackendTest {
 protected:
  void SetUp() override {
    BackendTest::SetUp();
    if (IsSkipped()) return;
    ASSERT_TRUE(db_.open(store()).ok());
    trial_ = TrialDao(db_.connection()).insert({"turn-taking", "P01", "stm", "{}", 1, "{}", ""}, "");
    other_ = TrialDao(db_.connection()).insert({"turn-taking", "P02", "stm", "{}", 2, "{}", ""}, "");
  }
  CodedEvent event(const std::string& coder, const std::string& label, int64_t start, int64_t end) const {
    CodedEvent e;
    e.trialId = trial_;
    e.coder = coder;
    e.label = label;
    e.start_ms = start;
    e.end_ms = end;
    return e;
  }
  Database db_;
  int64_t trial_ = 0, other_ = 0;
};

}  // namespace

TEST_P(CodingDaoTest, DefaultSchemeIsTheExperimentsSixCodesCreatedOncePerStudy) {
  CodingDao dao(db_);
  EXPECT_TRUE(dao.codes("turn-taking").empty());
  const std::vector<Code> scheme = dao.ensureScheme("turn-taking");
  ASSERT_EQ(scheme.size(), 6u);
  const char* names[] = {"robot peek-a-boo turn", "human peek-a-boo turn", "robot drumming turn",
                         "human drumming turn",   "other robot action",    "note"};
  const char* keys[] = {"R", "H", "D", "B", "O", "N"};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(scheme[i].name, names[i]);
    EXPECT_EQ(scheme[i].key, keys[i]);
    EXPECT_EQ(scheme[i].study, "turn-taking");
    EXPECT_EQ(scheme[i].kind, i == 5 ? CodeKind::Point : CodeKind::State) << names[i];
    EXPECT_GT(scheme[i].id, 0);
    EXPECT_EQ(scheme[i].colour.size(), 7u);
  }
  EXPECT_EQ(dao.ensureScheme("turn-taking"), scheme);
  EXPECT_EQ(scalar(db_, "SELECT count(*) FROM coding_code").toInt(), 6);
  EXPECT_EQ(dao.ensureScheme("pilot").size(), 6u);
  EXPECT_EQ(scalar(db_, "SELECT count(*) FROM coding_code").toInt(), 12);
  // A study whose codes were edited keeps them: ensureScheme adds nothing to a non-empty scheme.
  for (const Code& c : dao.codes("pilot"))
    if (c.name != "note") dao.removeCode(c.id);
  ASSERT_EQ(dao.ensureScheme("pilot").size(), 1u);
  EXPECT_EQ(dao.codes("pilot").front().name, "note");
}

TEST_P(CodingDaoTest, CodesAreEditedWithTheirNameAndKeyUniqueInTheStudy) {
  CodingDao dao(db_);
  const int64_t gaze = dao.insertCode({0, "turn-taking", "G", "gaze at robot", "#00ff00", CodeKind::State, 2});
  const int64_t laugh = dao.insertCode({0, "turn-taking", "Shift+L", "laugh", "#AA00cc", CodeKind::Point, 1});
  auto codes = dao.codes("turn-taking");
  ASSERT_EQ(codes.size(), 2u);
  EXPECT_EQ(codes[0], (Code{laugh, "turn-taking", "Shift+L", "laugh", "#AA00cc", CodeKind::Point, 1}));
  EXPECT_EQ(codes[1].id, gaze);

  EXPECT_EQ(errorOf([&] {
              dao.insertCode({0, "turn-taking", "X", "laugh", "#000000", CodeKind::State, 0});
            }),
            "the study 'turn-taking' already has a code named 'laugh'");
  EXPECT_EQ(errorOf([&] {
              dao.insertCode({0, "turn-taking", "G", "grin", "#000000", CodeKind::State, 0});
            }),
            "the key 'G' is already bound to another code of the study 'turn-taking'");
  EXPECT_EQ(errorOf([&] {
              dao.insertCode({0, "turn-taking", "", "grin", "green", CodeKind::State, 0});
            }),
            "the colour of code 'grin' must be #rrggbb, not 'green'");
  EXPECT_EQ(errorOf([&] {
              dao.insertCode({0, "turn-taking", "", "", "#000000", CodeKind::State, 0});
            }),
            "a code needs a name");
  // The same name and key in another study is another code.
  EXPECT_GT(dao.insertCode({0, "pilot", "G", "gaze at robot", "#00ff00", CodeKind::State, 0}), 0);

  dao.updateCode({gaze, "ignored", "K", "gaze", "#123456", CodeKind::Point, 0});
  codes = dao.codes("turn-taking");
  EXPECT_EQ(codes[0], (Code{gaze, "turn-taking", "K", "gaze", "#123456", CodeKind::Point, 0}));
  EXPECT_EQ(errorOf([&] {
              dao.updateCode({gaze, "", "Shift+L", "gaze", "#123456", CodeKind::Point, 0});
            }),
            "the key 'Shift+L' is already bound to another code of the study 'turn-taking'");
  EXPECT_EQ(errorOf([&] { dao.updateCode({999, "", "", "x", "#123456", CodeKind::Point, 0}); }), "no code 999");
  dao.removeCode(laugh);
  EXPECT_EQ(dao.codes("turn-taking").size(), 1u);
}

TEST_P(CodingDaoTest, CodedEventsAreListedPerCoderAndEditedInPlace) {
  CodingDao dao(db_);
  const int64_t a1 = dao.insertEvent(event("anna", "robot peek-a-boo turn", 1200, 3400));
  const int64_t b1 = dao.insertEvent(event("ben", "robot peek-a-boo turn", 1233, 3367));
  CodedEvent note = event("anna", "note", 500, 500);
  note.comment = "partner sneezes";
  const int64_t a2 = dao.insertEvent(note);
  CodedEvent accepted = event("anna", "human peek-a-boo turn", 3500, 4800);
  accepted.source = CodedEventSource::ProposedAccepted;
  const int64_t a3 = dao.insertEvent(accepted);

  const auto anna = dao.events(trial_, std::string("anna"));
  ASSERT_EQ(anna.size(), 3u);
  EXPECT_EQ(anna[0].id, a2);
  EXPECT_TRUE(anna[0].isPoint());
  EXPECT_EQ(anna[0].comment, "partner sneezes");
  EXPECT_EQ(anna[0].tier, "note");
  EXPECT_EQ(anna[1].id, a1);
  EXPECT_EQ(anna[1].source, CodedEventSource::Manual);
  EXPECT_EQ(anna[2].id, a3);
  EXPECT_EQ(anna[2].source, CodedEventSource::ProposedAccepted);
  EXPECT_FALSE(anna[1].createdAt.empty());
  const auto all = dao.events(trial_);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[2].id, b1);  // by start: 500, 1200, 1233, 3500
  EXPECT_TRUE(dao.events(other_).empty());
  EXPECT_EQ(scalar(db_, "SELECT source FROM annotation WHERE id = " + std::to_string(a3)).toString(),
            "proposed-accepted");

  // The results code reads coder and label through AnnotationDao.
  const auto rows = AnnotationDao(db_.connection()).annotations(trial_);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].tier, "human peek-a-boo turn");
  EXPECT_EQ(rows[0].coder, "anna");

  CodedEvent moved = *dao.event(a1);
  moved.start_ms = 1166;
  moved.end_ms = 3433;
  moved.label = "robot drumming turn";
  moved.comment = "arm hidden by the table";
  moved.coder = "mallory";  // coder, tier and source are not changed by an update
  moved.source = CodedEventSource::Imported;
  dao.updateEvent(moved);
  const CodedEvent stored = *dao.event(a1);
  EXPECT_EQ(stored.start_ms, 1166);
  EXPECT_EQ(stored.end_ms, 3433);
  EXPECT_EQ(stored.label, "robot drumming turn");
  EXPECT_EQ(stored.tier, "robot drumming turn");
  EXPECT_EQ(stored.comment, "arm hidden by the table");
  EXPECT_EQ(stored.coder, "anna");
  EXPECT_EQ(stored.source, CodedEventSource::Manual);

  EXPECT_EQ(errorOf([&] { dao.insertEvent(event("anna", "note", 900, 800)); }),
            "coded event 'note' ends (800 ms) before it starts (900 ms)");
  EXPECT_EQ(errorOf([&] { dao.insertEvent(event("", "note", 900, 900)); }), "a coded event needs a coder");
  EXPECT_EQ(errorOf([&] {
              CodedEvent e = event("anna", "note", 1, 1);
              e.trialId = 77;
              dao.insertEvent(e);
            }),
            "no trial 77 in " + store());
  moved.id = 12345;
  EXPECT_EQ(errorOf([&] { dao.updateEvent(moved); }), "no coded event 12345 (deleted meanwhile?)");

  dao.removeEvent(b1);
  EXPECT_FALSE(dao.event(b1));
  EXPECT_EQ(dao.events(trial_).size(), 3u);
  EXPECT_EQ(dao.codersOfTrial(trial_), (std::vector<std::string>{"anna"}));
}

TEST_P(CodingDaoTest, CodersAreThoseAddedAndThoseWhoCoded) {
  CodingDao dao(db_);
  dao.addCoder("zoe");
  dao.addCoder("zoe");
  dao.insertEvent(event("anna", "note", 1, 1));
  EXPECT_EQ(dao.coders(), (std::vector<std::string>{"anna", "zoe"}));
  EXPECT_EQ(dao.codersOfTrial(trial_), (std::vector<std::string>{"anna"}));
  EXPECT_EQ(errorOf([&] { dao.addCoder(""); }), "a coder needs a name");
}

TEST_P(CodingDaoTest, VideoLinksKeepTheirOffsetAndResolveAgainstTheDatabaseFolder) {
  CodingDao dao(db_);
  const int64_t room = dao.insertVideoLink({0, trial_, "room/cam1.mp4", -2500, "room camera"});
  const int64_t top = dao.insertVideoLink({0, trial_, "/data/top.mkv", 400, ""});
  EXPECT_EQ(dao.videoLinks(trial_), (std::vector<VideoLink>{{room, trial_, "room/cam1.mp4", -2500, "room camera"},
                                                            {top, trial_, "/data/top.mkv", 400, ""}}));
  // PostgreSQL has no database folder: a relative path is taken from the current folder.
  const std::string folder = onPostgresql() ? QDir::currentPath().toStdString() : path("");
  EXPECT_EQ(dao.absoluteVideoPath(dao.videoLinks(trial_)[0]),
            QDir::cleanPath(QString::fromStdString(folder + "/room/cam1.mp4")).toStdString());
  EXPECT_EQ(dao.absoluteVideoPath(dao.videoLinks(trial_)[1]), "/data/top.mkv");
  dao.updateVideoLink({room, trial_, "room/cam1.mp4", -2466, "room camera"});
  EXPECT_EQ(dao.videoLinks(trial_)[0].offset_ms, -2466);
  dao.removeVideoLink(top);
  EXPECT_EQ(dao.videoLinks(trial_).size(), 1u);
  EXPECT_TRUE(dao.videoLinks(other_).empty());
  EXPECT_EQ(errorOf([&] { dao.insertVideoLink({0, trial_, "", 0, ""}); }), "a linked video needs a file path");
  QSqlQuery(db_.connection()).exec("DELETE FROM trial WHERE id = " + QString::number(trial_));
  EXPECT_EQ(scalar(db_, "SELECT count(*) FROM video_link").toInt(), 0);
}

TEST_P(CodingDaoTest, ProposedTurnsComeFromTheTrialsLoggedEvents) {
  EventDao events(db_.connection());
  // Peek-a-boo turn 1000..3000 (hide-face 1000..2000, home 2000..3000), the partner hides 2200..3800.
  events.insert(trial_, 1000, "action_start", 0, R"({"action":"hide-face"})");
  events.insert(trial_, 2000, "action_end", 0, R"({"action":"hide-face"})");
  events.insert(trial_, 2000, "action_start", 0, R"({"action":"home"})");
  events.insert(trial_, 2200, "partner_hide_start", 0, "{}");
  events.insert(trial_, 3000, "action_end", 0, R"({"action":"home"})");
  events.insert(trial_, 3800, "partner_hide_end", 0, "{}");
  const auto proposals = CodingDao(db_).proposedTurns(trial_);
  ASSERT_EQ(proposals.size(), 2u);
  EXPECT_EQ(proposals[0], (eiha::core::ProposedTurn{"robot peek-a-boo turn", 1000, 3000}));
  EXPECT_EQ(proposals[1], (eiha::core::ProposedTurn{"human peek-a-boo turn", 2200, 3800}));
  events.insert(other_, 10, "action_start", 0, R"({"action":"juggle"})");
  EXPECT_EQ(errorOf([&] { CodingDao(db_).proposedTurns(other_); }),
            "trial " + std::to_string(other_) + ": action_start event at 10 ms: unknown action 'juggle'");
}

// Run as a child process by the test below (skipped otherwise): codes events
// one call at a time, reports each id, then waits to be killed.
TEST(CodingDaoChild, CodeEventsThenWaitToBeKilled) {
  const QString file = qEnvironmentVariable("EIHA_CODING_CHILD_DB");
  if (file.isEmpty()) GTEST_SKIP() << "runs only as the child of KilledCoderLosesNothing";
  Database db;
  ASSERT_TRUE(db.open(file.toStdString()).ok());
  CodingDao dao(db);
  for (int i = 0; i < 5; ++i) {
    CodedEvent e;
    e.trialId = 1;
    e.coder = "kim";
    e.label = i % 2 ? "human drumming turn" : "robot drumming turn";
    e.start_ms = 1000 * i;
    e.end_ms = 1000 * i + 700;
    const int64_t id = dao.insertEvent(e);
    if (i == 4) {
      CodedEvent edited = *dao.event(id);
      edited.end_ms = 4999;
      dao.updateEvent(edited);
    }
    std::cout << "coded " << id << std::endl;
  }
  std::cout << "ready" << std::endl;
  std::this_thread::sleep_for(std::chrono::minutes(5));
}

TEST_P(CodingDaoTest, KilledCoderLosesNothing) {
  db_.close();
  QProcess child;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("EIHA_CODING_CHILD_DB", QString::fromStdString(store()));
  child.setProcessEnvironment(env);
  child.start(QCoreApplication::applicationFilePath(), {"--gtest_filter=CodingDaoChild.*"});
  ASSERT_TRUE(child.waitForStarted());
  QByteArray output;
  while (!output.contains("ready\n")) {
    ASSERT_TRUE(child.waitForReadyRead(60000)) << output.toStdString();
    output += child.readAllStandardOutput();
  }
  child.kill();  // SIGKILL: no destructor, no close
  ASSERT_TRUE(child.waitForFinished());
  EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);

  Database reopened;
  ASSERT_TRUE(reopened.open(store()).ok());
  const auto events = CodingDao(reopened).events(trial_, std::string("kim"));
  ASSERT_EQ(events.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(events[i].start_ms, 1000 * i);
    EXPECT_EQ(events[i].end_ms, i == 4 ? 4999 : 1000 * i + 700);
    EXPECT_EQ(events[i].label, i % 2 ? "human drumming turn" : "robot drumming turn");
    EXPECT_TRUE(output.contains("coded " + QByteArray::number(qlonglong(events[i].id)) + "\n"));
  }
}

EIHA_ON_EVERY_BACKEND(CodingDaoTest);
