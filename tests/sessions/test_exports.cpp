// Exports and imports of a recorded trial: CSV (frames, events, annotations,
// experiences), ELAN .eaf, BORIS .boris and Pupil Player gaze_positions.csv,
// with round trips and malformed input (a clear error, nothing half-imported).

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlQuery>
#include <QUrl>
#include <set>
#include <tuple>

#include "sessions/annotation_dao.h"
#include "sessions/boris_export.h"
#include "sessions/boris_import.h"
#include "sessions/coding_dao.h"
#include "sessions/csv_table.h"
#include "sessions/database.h"
#include "sessions/eaf_file.h"
#include "sessions/event_dao.h"
#include "sessions/pupil_gaze_import.h"
#include "sessions/recorder.h"
#include "sessions/trial_csv.h"
#include "sessions/trial_dao.h"
#include "sessions/trial_tracks.h"
#include "tests/sessions/support_store.h"
#include "tests/sessions/support_synthetic.h"

using namespace eiha::sessions;
using eiha::core::SensorLayout;
using eiha::testing::errorOf;
using eiha::testing::readFileBytes;
using eiha::testing::scalar;
using eiha::testing::syntheticRaw;
using eiha::testing::syntheticSnapshot;
using eiha::testing::writeFileBytes;

namespace {

const std::string kData = std::string(EIHA_TEST_DATA_DIR) + "/sessions/";

using AnnotationKey = std::tuple<std::string, std::string, std::string, int64_t, int64_t, std::string>;

std::multiset<AnnotationKey> keys(const std::vector<AnnotationRow>& rows, bool withSource = true) {
  std::multiset<AnnotationKey> out;
  for (const auto& a : rows) out.insert({a.tier, a.coder, a.label, a.start_ms, a.end_ms, withSource ? a.source : ""});
  return out;
}

class ExportTest : public eiha::testing::BackendTest {
 protected:
  void SetUp() override {
    BackendTest::SetUp();
    if (IsSkipped()) return;
    file_ = store();
    mediaFolder_ = onPostgresql() ? "media" : "study.sqlite-media";
    {
      Recorder::Options options;
      options.store = storeOptions();
      Recorder recorder(file_, options);
      trial_ = recorder.startTrial({"exports", "P03", "stm", "{}", 11, "{}", ""}, layout_);
      for (int64_t step = 0; step < 80; ++step) recorder.step(syntheticSnapshot(layout_, step));
      recorder.event({1200, "beat", 0.5, R"({"source":"midi","note":38})"});
      recorder.event({2000, "face_lost", 0, ""});
      recorder.event({3500, "face_found", 0, ""});
      recorder.event({4100, "beat", 0.9, ""});
      for (int i = 0; i < 20; ++i)
        recorder.videoFrame("robot_camera", 40 * i, VideoImage{32, 24, std::vector<uint8_t>(32 * 24 * 3, uint8_t(i))});
      recorder.endTrial({"complete", R"({"peekaboo":{"learned":false,"learning_time_s":null}})", 8000});
    }
    ASSERT_TRUE(db_.open(file_).ok());
    other_ = TrialDao(db_.connection()).insert({"exports", "P04", "none", "{}", 12, "{}", ""}, "");
    AnnotationDao annotations(db_.connection());
    annotations.insert({0, trial_, "anna", "turns", "robot hides", 1500, 2990, "manual", "", ""});
    annotations.insert({0, trial_, "anna", "turns", "partner <looks> & \"smiles\"", 3001, 3999, "manual", "", ""});
    annotations.insert({0, trial_, "ben", "turns", "robot hides", 1510, 3002, "manual", "", ""});
    annotations.insert({0, trial_, "", "notes", "comma, and\nnewline", 100, 7001, "manual", "", ""});
    annotations.insert({0, trial_, "analysis", "turns", "turn", 1400, 3100, "proposed", "", ""});
  }
  /// An SQLite study file (on either back end), for the imports that must refuse one.
  std::string sqliteFile() {
    const std::string file = path("other.sqlite");
    Database db;
    db.openOrThrow(file);
    return file;
  }
  /// A linked video's path as stored: relative to the database file's folder on
  /// SQLite, absolute on PostgreSQL (which has no folder).
  std::string linkPath(const std::string& relative) const { return onPostgresql() ? path(relative) : relative; }
  int64_t annotationCount(int64_t trial) {
    return static_cast<int64_t>(AnnotationDao(db_.connection()).annotations(trial).size());
  }

  SensorLayout layout_ = SensorLayout::paperDefault();
  std::string file_;
  std::string mediaFolder_;  ///< where the recorder put the video, relative to the temporary folder
  int64_t trial_ = 0, other_ = 0;
  Database db_;
};

}  // namespace

TEST_P(ExportTest, FramesCsvHasOneColumnPerVariableWithTheRawValues) {
  const std::string out = path("frames.csv");
  EXPECT_EQ(TrialCsv(db_).exportFrames(trial_, out), 80);
  const CsvTable table = CsvTable::read(out);
  ASSERT_EQ(table.header.size(), 8u + 107u);
  EXPECT_EQ(table.header[0], "step");
  EXPECT_EQ(table.header[8], "image_00");
  EXPECT_EQ(table.header[8 + 64], "head_0");
  EXPECT_EQ(table.header.back(), "hide_score");
  ASSERT_EQ(table.rows.size(), 80u);
  const auto& row = table.rows[42];
  EXPECT_EQ(row[0], "42");
  EXPECT_EQ(row[1], "4200");
  EXPECT_EQ(row[2], "no-op");  // action index 42 / 15 = 2
  for (size_t v = 0; v < 107; ++v)
    ASSERT_EQ(CsvTable::parseNumber(row[8 + v], out, 0, table.header[8 + v]),
              static_cast<double>(static_cast<float>(syntheticRaw(layout_, 42, v))));
}

TEST_P(ExportTest, EventsCsvRoundTrip) {
  const std::string out = path("events.csv");
  EXPECT_EQ(TrialCsv(db_).exportEvents(trial_, out), 4);
  EXPECT_EQ(TrialCsv(db_).importEvents(other_, out), 4);
  const auto a = EventDao(db_.connection()).events(trial_);
  const auto b = EventDao(db_.connection()).events(other_);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t_ms, b[i].t_ms);
    EXPECT_EQ(a[i].kind, b[i].kind);
    EXPECT_EQ(a[i].value, b[i].value);
    EXPECT_EQ(a[i].detailJson, b[i].detailJson);
  }
  EXPECT_EQ(b[0].detailJson, R"({"source":"midi","note":38})");
}

TEST_P(ExportTest, AnnotationsCsvRoundTripKeepsTextWithCommasQuotesAndNewlines) {
  const std::string out = path("annotations.csv");
  EXPECT_EQ(TrialCsv(db_).exportAnnotations(trial_, out), 5);
  EXPECT_EQ(TrialCsv(db_).importAnnotations(other_, out).imported, 5);
  EXPECT_EQ(keys(AnnotationDao(db_.connection()).annotations(other_), false),
            keys(AnnotationDao(db_.connection()).annotations(trial_), false));
  for (const auto& a : AnnotationDao(db_.connection()).annotations(other_)) EXPECT_EQ(a.source, "imported");
}

TEST_P(ExportTest, ExperiencesCsv) {
  const std::string out = path("experiences.csv");
  // Steps 0..79 create experiences 1..31 (step 20 -> 1, step 78 -> 30 ... 79/2-9 = 30).
  EXPECT_EQ(TrialCsv(db_).exportExperiences(trial_, out), 30);
  const CsvTable table = CsvTable::read(out);
  EXPECT_EQ(table.header[8], "count_home");
  EXPECT_EQ(table.header.back(), "count_start-drum");
  // Experience 3 (created step 24) was merged into 2 at step 64.
  const auto& three = table.rows[2];
  EXPECT_EQ(three[0], "3");
  EXPECT_EQ(three[1], "24");
  EXPECT_EQ(three[5], "2");
  EXPECT_EQ(three[6], "64");
  EXPECT_EQ(three[7], "");
}

TEST_P(ExportTest, MalformedCsvNamesTheLineAndImportsNothing) {
  const std::string bad = path("bad.csv");
  writeFileBytes(bad, "tier,label,start_ms,end_ms\nturns,a,100,200\nturns,b,3x0,400\n");
  try {
    TrialCsv(db_).importAnnotations(other_, bad);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ": line 3: column start_ms: '3x0'"), std::string::npos) << e.what();
  }
  writeFileBytes(bad, "tier,label,start_ms,end_ms\nturns,a,100,200\nturns,b,300\n");
  EXPECT_THROW(TrialCsv(db_).importAnnotations(other_, bad), std::runtime_error);
  writeFileBytes(bad, "tier,label,start_ms\nturns,a,100\n");
  try {
    TrialCsv(db_).importAnnotations(other_, bad);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'end_ms'"), std::string::npos) << e.what();
  }
  // A SQLite file is not CSV.
  EXPECT_THROW(TrialCsv(db_).importAnnotations(other_, sqliteFile()), std::runtime_error);
  EXPECT_EQ(annotationCount(other_), 0);
}

TEST_P(ExportTest, EafRoundTripKeepsEveryAnnotation) {
  const std::string out = path("trial.eaf");
  EXPECT_EQ(EafFile(db_).exportTrial(trial_, out).written, 5);
  const std::string xml = readFileBytes(out);
  EXPECT_NE(xml.find("<ANNOTATION_DOCUMENT"), std::string::npos);
  EXPECT_NE(xml.find("FORMAT=\"3.0\""), std::string::npos);
  EXPECT_NE(xml.find("xsi:noNamespaceSchemaLocation=\"http://www.mpi.nl/tools/elan/EAFv3.0.xsd\""), std::string::npos);
  EXPECT_NE(xml.find("TIME_UNITS=\"milliseconds\""), std::string::npos);
  EXPECT_NE(
      xml.find("RELATIVE_MEDIA_URL=\"./" + mediaFolder_ + "/trial-" + std::to_string(trial_) + "-robot_camera.avi\""),
      std::string::npos);
  // HEADER before TIME_ORDER before the first TIER before LINGUISTIC_TYPE before CONSTRAINT.
  EXPECT_LT(xml.find("<HEADER"), xml.find("<TIME_ORDER"));
  EXPECT_LT(xml.find("<TIME_ORDER"), xml.find("<TIER"));
  EXPECT_LT(xml.rfind("<TIER"), xml.find("<LINGUISTIC_TYPE"));
  EXPECT_LT(xml.rfind("<LINGUISTIC_TYPE"), xml.find("<CONSTRAINT"));

  const auto parsed = EafFile::parse(out);
  std::vector<AnnotationRow> original = AnnotationDao(db_.connection()).annotations(trial_);
  for (auto& a : original)
    if (a.source != "proposed") a.source = "imported";
  EXPECT_EQ(keys(parsed), keys(original));

  EXPECT_EQ(EafFile(db_).importInto(other_, out).imported, 5);
  EXPECT_EQ(keys(AnnotationDao(db_.connection()).annotations(other_)), keys(original));
}

TEST_P(ExportTest, EafLogTiersHoldActionsFaceAndBeats) {
  const std::string out = path("trial.eaf");
  EafFile(db_).exportTrial(trial_, out);
  std::vector<AnnotationRow> logs;
  for (const auto& a : EafFile::parse(out, true))
    if (a.source == "imported" && (a.tier == "robot actions" || a.tier == "partner face hidden" || a.tier == "beats"))
      logs.push_back(a);
  // Actions change every 15 steps (1.5 s): home 0-1500, hide-face 1500-3000, no-op 3000-4500,
  // right-arm-up 4500-6000, left-arm-up 6000-7500, right-arm-down 7500-8000 (last frame 7900 + 100).
  std::vector<std::tuple<std::string, int64_t, int64_t>> actions, beats, hidden;
  for (const auto& a : logs) {
    auto& target = a.tier == "robot actions" ? actions : a.tier == "beats" ? beats : hidden;
    target.emplace_back(a.label, a.start_ms, a.end_ms);
  }
  std::sort(actions.begin(), actions.end(), [](auto& a, auto& b) { return std::get<1>(a) < std::get<1>(b); });
  ASSERT_EQ(actions.size(), 6u);
  EXPECT_EQ(actions[0], std::make_tuple(std::string("home"), int64_t(0), int64_t(1500)));
  EXPECT_EQ(actions[1], std::make_tuple(std::string("hide-face"), int64_t(1500), int64_t(3000)));
  EXPECT_EQ(actions[5], std::make_tuple(std::string("right-arm-down"), int64_t(7500), int64_t(8000)));
  ASSERT_EQ(hidden.size(), 1u);
  EXPECT_EQ(hidden[0], std::make_tuple(std::string("face hidden"), int64_t(2000), int64_t(3500)));
  // Beats last one video frame: the video's first interval is 40 ms -> 25 fps -> 40 ms.
  ASSERT_EQ(beats.size(), 2u);
  EXPECT_EQ(beats[0], std::make_tuple(std::string("beat"), int64_t(1200), int64_t(1240)));
}

TEST_P(ExportTest, EafWrittenByElanImports) {
  EXPECT_EQ(EafFile(db_).importInto(other_, kData + "coded_by_elan.eaf").imported, 3);
  const auto rows = AnnotationDao(db_.connection()).annotations(other_);
  std::multiset<AnnotationKey> expected = {
      {"partner turns", "", "hide", 1250, 2980, "imported"},
      {"partner turns", "", "drum & look", 4001, 6517, "imported"},
      {"comments", "", "laughs", 4001, 6517, "imported"},  // a reference annotation takes its parent's times
  };
  EXPECT_EQ(keys(rows), expected);
}

TEST_P(ExportTest, MalformedEafNamesFileAndLineAndImportsNothing) {
  const std::string bad = path("bad.eaf");
  const std::string good = readFileBytes(kData + "coded_by_elan.eaf");
  auto expectError = [&](const std::string& content, const std::string& needle) {
    writeFileBytes(bad, content);
    try {
      EafFile(db_).importInto(other_, bad);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  std::string missingSlot = good;
  missingSlot.replace(missingSlot.find("TIME_SLOT_REF2=\"ts4\""), 20, "TIME_SLOT_REF2=\"ts9\"");  // line 20 (a2)
  expectError(missingSlot, ":20: annotation a2 refers to time slot 'ts9'");
  std::string truncated = good.substr(0, good.size() / 2);
  expectError(truncated, "malformed XML");
  expectError("<?xml version=\"1.0\"?><html><body/></html>", "not an ELAN .eaf file (root element <html>");
  std::string unaligned = good;
  unaligned.replace(unaligned.find("TIME_VALUE=\"2980\""), 17, "");
  expectError(unaligned, "time slot ts2 has no TIME_VALUE");
  std::string badTime = good;
  badTime.replace(badTime.find("TIME_VALUE=\"2980\""), 17, "TIME_VALUE=\"soon\"");
  expectError(badTime, ":9: <TIME_SLOT ts2>: TIME_VALUE 'soon'");
  // A SQLite database is not an EAF file.
  expectError(readFileBytes(sqliteFile()), "is an SQLite database, not an ELAN .eaf file");
  EXPECT_EQ(annotationCount(other_), 0);
}

TEST_P(ExportTest, BorisProjectHasTheVideoAndCodedEvents) {
  const std::string out = path("trial.boris");
  // 5 coded events; with the log: 6 action runs x 2 + face start/stop 2 + 2 beats + 5 annotations x 2 = 26.
  EXPECT_EQ(BorisExport(db_).exportTrial(trial_, out).written, 5);
  QFile f(QString::fromStdString(out));
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QJsonObject project = QJsonDocument::fromJson(f.readAll()).object();
  EXPECT_EQ(project["project_format_version"].toString(), "7.0");
  const QJsonObject observation = project["observations"].toObject()[QString("trial-%1").arg(trial_)].toObject();
  EXPECT_EQ(observation["type"].toString(), "MEDIA");
  const QJsonArray files = observation["file"].toObject()["1"].toArray();
  ASSERT_EQ(files.size(), 1);
  // Relative to the project's folder (the temporary folder), where BORIS resolves it.
  EXPECT_EQ(files[0].toString(),
            QString("%1/trial-%2-robot_camera.avi").arg(QString::fromStdString(mediaFolder_)).arg(trial_));
  const QJsonArray events = observation["events"].toArray();
  ASSERT_EQ(events.size(), 26);
  double previous = -1;
  bool sawBeat = false;
  for (const auto& value : events) {
    const QJsonArray e = value.toArray();
    ASSERT_EQ(e.size(), 6);  // time_s, subject, code, modifier, comment, frame_index
    EXPECT_GE(e[0].toDouble(), previous);
    previous = e[0].toDouble();
    if (e[2].toString() == "beat" && e[0].toDouble() == 1.2) {
      sawBeat = true;
      EXPECT_EQ(e[1].toString(), "partner");
      EXPECT_EQ(e[5].toInt(), 19);  // video frames every 40 ms from 0: the last is 760 ms, index 19
    }
  }
  EXPECT_TRUE(sawBeat);
  bool hideFace = false;
  for (const auto& b : project["behaviors_conf"].toObject())
    if (b.toObject()["code"].toString() == "hide-face") hideFace = b.toObject()["type"].toString() == "State event";
  EXPECT_TRUE(hideFace);
}

TEST_P(ExportTest, PupilGazeImportPlacesSamplesOnTheTrialClock) {
  PupilGazeImport::Options options;
  options.pupilTimeAtTrialStart_s = 5012.0;
  const auto result = PupilGazeImport(db_).importInto(other_, kData + "gaze_positions.csv", options);
  // 6 samples: one below confidence 0.6 (0.40), one before the trial start (5011.9 s).
  EXPECT_EQ(result.imported, 4);
  EXPECT_EQ(result.skippedLowConfidence, 1);
  EXPECT_EQ(result.skippedBeforeStart, 1);
  const auto gaze = EventDao(db_.connection()).events(other_, "gaze");
  ASSERT_EQ(gaze.size(), 4u);
  // (5012.25 - 5012) s = 250 ms; 258 ms; 1000 ms; 1500.5 ms -> 1501 (rounded).
  EXPECT_EQ(gaze[0].t_ms, 250);
  EXPECT_EQ(gaze[1].t_ms, 258);
  EXPECT_EQ(gaze[2].t_ms, 1000);
  EXPECT_EQ(gaze[3].t_ms, 1501);
  EXPECT_DOUBLE_EQ(gaze[2].value, 0.6);
  const QJsonObject detail = QJsonDocument::fromJson(QByteArray::fromStdString(gaze[2].detailJson)).object();
  EXPECT_DOUBLE_EQ(detail["y"].toDouble(), 0.25);
  EXPECT_DOUBLE_EQ(detail["confidence"].toDouble(), 0.91);
  EXPECT_EQ(detail["world_index"].toInt(), 22);

  // Round trip through the events CSV into a third trial.
  const std::string out = path("events.csv");
  TrialCsv(db_).exportEvents(other_, out);
  const int64_t third = TrialDao(db_.connection()).insert({"exports", "P05", "none", "{}", 13, "{}", ""}, "");
  EXPECT_EQ(TrialCsv(db_).importEvents(third, out), 4);
  const auto copied = EventDao(db_.connection()).events(third, "gaze");
  ASSERT_EQ(copied.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(copied[i].t_ms, gaze[i].t_ms);
    EXPECT_EQ(copied[i].detailJson, gaze[i].detailJson);
  }
}

TEST_P(ExportTest, PupilGazeUsesTheSyncEventWhenNoStartIsGiven) {
  // The eye tracker logged Pupil time 5013.0 s at trial time 1000 ms: trial start = 5012.0 s.
  EventDao(db_.connection()).insert(other_, 1000, "pupil_sync", 0, R"({"pupil_time_s":5013.0})");
  const auto result = PupilGazeImport(db_).importInto(other_, kData + "gaze_positions.csv", {});
  EXPECT_EQ(result.imported, 4);
  EXPECT_EQ(EventDao(db_.connection()).events(other_, "gaze")[0].t_ms, 250);
}

TEST_P(ExportTest, MalformedPupilFileImportsNothing) {
  const std::string bad = path("gaze_positions.csv");
  writeFileBytes(
      bad,
      "gaze_timestamp,world_index,confidence,norm_pos_x,norm_pos_y\n5012.3,0,0.9,0.5,0.5\n5012.4,1,high,0.5,0.5\n");
  PupilGazeImport::Options options;
  options.pupilTimeAtTrialStart_s = 5012.0;
  try {
    PupilGazeImport(db_).importInto(other_, bad, options);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ": line 3: column confidence: 'high'"), std::string::npos) << e.what();
  }
  writeFileBytes(bad, "timestamp,x,y\n1,2,3\n");
  EXPECT_THROW(PupilGazeImport(db_).importInto(other_, bad, options), std::runtime_error);
  EXPECT_THROW(PupilGazeImport(db_).importInto(other_, bad, {}), std::runtime_error);  // no sync, no start
  EXPECT_TRUE(EventDao(db_.connection()).events(other_, "gaze").empty());
}

// --- Coded tracks, media references, duplicate imports, BORIS import ---------

namespace {

using CodedKey =
    std::tuple<std::string, std::string, int64_t, int64_t, std::string>;  // coder, label, start, end, comment

std::multiset<CodedKey> codedKeys(const std::vector<CodedEvent>& events, bool withComment = true) {
  std::multiset<CodedKey> out;
  for (const auto& e : events) out.insert({e.coder, e.label, e.start_ms, e.end_ms, withComment ? e.comment : ""});
  return out;
}

QJsonObject readJson(const std::string& file) {
  QFile f(QString::fromStdString(file));
  EXPECT_TRUE(f.open(QIODevice::ReadOnly));
  return QJsonDocument::fromJson(f.readAll()).object();
}

class CodedTrackTest : public ExportTest {
 protected:
  void SetUp() override {
    ExportTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    QSqlQuery(db_.connection()).exec("DELETE FROM annotation");
    CodingDao dao(db_);
    auto add = [&](const std::string& coder, const std::string& label, int64_t s, int64_t e,
                   const std::string& comment = "") {
      CodedEvent event;
      event.trialId = trial_;
      event.coder = coder;
      event.label = label;
      event.start_ms = s;
      event.end_ms = e;
      event.comment = comment;
      dao.insertEvent(event);
    };
    add("anna", "robot peek-a-boo turn", 1500, 3000);
    add("anna", "human peek-a-boo turn", 2040, 3520);
    add("anna", "note", 2600, 2600, "partner laughs");
    add("ben", "robot peek-a-boo turn", 1520, 2960);
    add("ben", "note", 400, 400, "late start");
    third_ = TrialDao(db_.connection()).insert({"exports", "P05", "none", "{}", 13, "{}", ""}, "");
  }
  std::string video() const {
    return QDir::cleanPath(
               QString::fromStdString(path(mediaFolder_ + "/trial-" + std::to_string(trial_) + "-robot_camera.avi")))
        .toStdString();
  }
  int64_t third_ = 0;
};

}  // namespace

TEST(TrialTracks, ActionRunsAndFaceHiddenIntervalsWorkedByHand) {
  std::vector<FrameRow> frames(6);
  const char* actions[] = {"home", "home", "home", "hide-face", "hide-face", "home"};
  for (int i = 0; i < 6; ++i) {
    frames[i].step = i;
    frames[i].t_ms = 100 * i;
    frames[i].action = actions[i];
  }
  EXPECT_EQ(actionRuns(frames),
            (std::vector<TrackInterval>{{0, 300, "home"}, {300, 500, "hide-face"}, {500, 600, "home"}}));
  EXPECT_TRUE(actionRuns({}).empty());
  const std::vector<EventRow> events = {{0, 200, "face_lost", 0, "{}"},
                                        {0, 250, "face_lost", 0, "{}"},
                                        {0, 900, "face_found", 0, "{}"},
                                        {0, 1000, "beat", 1, "{}"},
                                        {0, 1400, "face_lost", 0, "{}"}};
  EXPECT_EQ(faceHiddenIntervals(events, 2000),
            (std::vector<TrackInterval>{{200, 900, "face hidden"}, {1400, 2000, "face hidden"}}));
  EXPECT_EQ(recordEnd_ms(frames, events), 1400);
}

TEST_P(CodedTrackTest, EafRoundTripOfCodedTracksKeepsCodersLabelsTimesInstantsAndComments) {
  const std::string out = path("coded.eaf");
  EXPECT_EQ(EafFile(db_).exportTrial(trial_, out).written, 5);
  const std::string xml = readFileBytes(out);
  // One tier per label group and coder; the notes are instants, on a point tier, their text on a child tier.
  for (const char* tier : {"robot peek-a-boo turn@anna", "human peek-a-boo turn@anna", "note@anna",
                           "robot peek-a-boo turn@ben", "note@ben"})
    EXPECT_NE(xml.find(std::string("TIER_ID=\"") + tier + "\""), std::string::npos) << tier;
  EXPECT_NE(xml.find("LINGUISTIC_TYPE_REF=\"eiha-point\" ANNOTATOR=\"anna\" TIER_ID=\"note@anna\""), std::string::npos);
  // The instant at 2600 ms is one video frame long in the file (40 ms at 25 fps): a slot at 2640.
  EXPECT_NE(xml.find("TIME_VALUE=\"2640\""), std::string::npos);

  const ImportResult imported = EafFile(db_).importInto(third_, out);
  EXPECT_EQ(imported.imported, 5);
  CodingDao dao(db_);
  const std::multiset<CodedKey> expected = {{"anna", "robot peek-a-boo turn", 1500, 3000, ""},
                                            {"anna", "human peek-a-boo turn", 2040, 3520, ""},
                                            {"anna", "note", 2600, 2600, "partner laughs"},
                                            {"ben", "robot peek-a-boo turn", 1520, 2960, ""},
                                            {"ben", "note", 400, 400, "late start"}};
  EXPECT_EQ(codedKeys(dao.events(third_)), expected);
  // The comments' child tier refers to the notes' annotations.
  EXPECT_NE(xml.find("LINGUISTIC_TYPE_REF=\"eiha-comment\" ANNOTATOR=\"anna\" PARENT_REF=\"note@anna\" "
                     "TIER_ID=\"note@anna comments\""),
            std::string::npos);
  for (const CodedEvent& e : dao.events(third_)) {
    EXPECT_EQ(e.source, CodedEventSource::Imported);
    EXPECT_EQ(e.tier, e.label);
  }
}

TEST_P(CodedTrackTest, EafReferencesTheVideosRelativelyOrCopiesThemWithMedia) {
  // An external room video that started 2.5 s before the trial, and one that is missing.
  QDir(QString::fromStdString(path(""))).mkpath("room");
  writeFileBytes(path("room/cam.mp4"), "not really a video");
  CodingDao(db_).insertVideoLink({0, trial_, linkPath("room/cam.mp4"), -2500, "room camera"});
  CodingDao(db_).insertVideoLink({0, trial_, linkPath("gone.mp4"), 0, ""});
  // Another video of the same name, from another folder.
  QDir(QString::fromStdString(path(""))).mkpath("hall");
  writeFileBytes(path("hall/cam.mp4"), "another camera");
  CodingDao(db_).insertVideoLink({0, trial_, linkPath("hall/cam.mp4"), 0, "hall"});
  QDir(QString::fromStdString(path(""))).mkpath("exports");
  const std::string out = path("exports/trial.eaf");
  const ExportResult referenced = EafFile(db_).exportTrial(trial_, out);
  ASSERT_EQ(referenced.mediaFiles.size(), 4u);
  EXPECT_EQ(referenced.mediaFiles[0], video());
  ASSERT_EQ(referenced.warnings.size(), 1u);
  EXPECT_NE(referenced.warnings[0].find(path("gone.mp4") + " does not exist"), std::string::npos);
  std::string xml = readFileBytes(out);
  const std::string name = "trial-" + std::to_string(trial_) + "-robot_camera.avi";
  EXPECT_NE(xml.find("RELATIVE_MEDIA_URL=\"../" + mediaFolder_ + "/" + name + "\""), std::string::npos);
  EXPECT_NE(xml.find("MEDIA_URL=\"" + QUrl::fromLocalFile(QString::fromStdString(video())).toString().toStdString()),
            std::string::npos);
  EXPECT_NE(xml.find("RELATIVE_MEDIA_URL=\"../room/cam.mp4\" TIME_ORIGIN=\"2500\""), std::string::npos) << xml;

  QDir(QString::fromStdString(path(""))).mkpath("pack");
  ExportOptions withMedia;
  withMedia.withMedia = true;
  std::vector<std::pair<int64_t, int64_t>> progress;
  withMedia.progress = [&](int64_t done, int64_t total) { progress.emplace_back(done, total); };
  const ExportResult copied = EafFile(db_).exportTrial(trial_, path("pack/trial.eaf"), withMedia);
  EXPECT_EQ(copied.mediaFiles[0], path("pack/" + name));
  EXPECT_EQ(readFileBytes(path("pack/" + name)), readFileBytes(video()));
  EXPECT_EQ(readFileBytes(path("pack/cam.mp4")), "not really a video");
  EXPECT_EQ(copied.mediaFiles[3], path("pack/cam-2.mp4"));
  EXPECT_EQ(readFileBytes(path("pack/cam-2.mp4")), "another camera");
  xml = readFileBytes(path("pack/trial.eaf"));
  EXPECT_NE(xml.find("RELATIVE_MEDIA_URL=\"./" + name + "\""), std::string::npos);
  EXPECT_NE(xml.find("RELATIVE_MEDIA_URL=\"./cam.mp4\" TIME_ORIGIN=\"2500\""), std::string::npos);
  EXPECT_EQ(progress.front(), std::make_pair(int64_t(0), int64_t(5)));
  EXPECT_EQ(progress.back(), std::make_pair(int64_t(5), int64_t(5)));
}

TEST_P(CodedTrackTest, ImportingTheSameFileTwiceIsRefusedOrReplacesOnRequest) {
  const std::string out = path("coded.eaf");
  EafFile(db_).exportTrial(trial_, out);
  EXPECT_EQ(EafFile(db_).importInto(third_, out).imported, 5);
  const std::string refused = errorOf([&] { EafFile(db_).importInto(third_, out); });
  EXPECT_NE(refused.find(out + " was already imported into trial " + std::to_string(third_)), std::string::npos)
      << refused;
  EXPECT_NE(refused.find("(5 annotations, from " + out + ", same content)"), std::string::npos) << refused;
  EXPECT_THROW(EafFile(db_).importInto(third_, out), DuplicateImportError);
  EXPECT_EQ(annotationCount(third_), 5);
  // The same content under another name is the same file.
  writeFileBytes(path("copy.eaf"), readFileBytes(out));
  EXPECT_THROW(EafFile(db_).importInto(third_, path("copy.eaf")), DuplicateImportError);
  // Another trial may import it.
  EXPECT_EQ(EafFile(db_).importInto(other_, out).imported, 5);

  // A hand edit of the coded track made in the workbench beside the import stays.
  CodedEvent own;
  own.trialId = third_;
  own.coder = "cleo";
  own.label = "note";
  CodingDao(db_).insertEvent(own);
  ImportOptions replace;
  replace.replace = true;
  const ImportResult again = EafFile(db_).importInto(third_, out, replace);
  EXPECT_EQ(again.replaced, 5);
  EXPECT_EQ(again.imported, 5);
  EXPECT_EQ(annotationCount(third_), 6);
  EXPECT_EQ(scalar(db_, "SELECT count(*) FROM annotation_import WHERE trial_id = " + std::to_string(third_)).toInt(),
            1);

  // The file changed since (more coding in ELAN): still refused by its path, replaced on request.
  QSqlQuery(db_.connection()).exec("DELETE FROM annotation WHERE coder = 'ben'");
  EafFile(db_).exportTrial(trial_, out);
  const std::string changed = errorOf([&] { EafFile(db_).importInto(third_, out); });
  EXPECT_NE(changed.find("content changed since"), std::string::npos) << changed;
  // ben's two imported events were deleted meanwhile: the three of anna's remain to replace.
  EXPECT_EQ(EafFile(db_).importInto(third_, out, replace).replaced, 3);
  EXPECT_EQ(annotationCount(third_), 1 + 3);

  // The same check for CSV.
  const std::string csv = path("coded.csv");
  int64_t reported = -1;
  TrialCsv(db_).exportAnnotations(trial_, csv,
                                  [&](int64_t done, int64_t total) { reported = done == total ? done : -1; });
  EXPECT_EQ(reported, 3);
  EXPECT_EQ(TrialCsv(db_).importAnnotations(third_, csv).imported, 3);
  EXPECT_THROW(TrialCsv(db_).importAnnotations(third_, csv), DuplicateImportError);
  EXPECT_EQ(TrialCsv(db_).importAnnotations(third_, csv, replace).replaced, 3);
}

TEST_P(CodedTrackTest, CsvImportTakesCommentsAndDefaultsTierAndCoder) {
  const std::string csv = path("hand.csv");
  writeFileBytes(csv, "label,start_ms,end_ms,comment\nhuman drumming turn,4100,5200,\"loud, fast\"\nnote,300,300,\n");
  ImportOptions options;
  options.coder = "dora";
  options.shift_ms = 1000;
  EXPECT_EQ(TrialCsv(db_).importAnnotations(third_, csv, options).imported, 2);
  const std::multiset<CodedKey> expected = {{"dora", "human drumming turn", 5100, 6200, "loud, fast"},
                                            {"dora", "note", 1300, 1300, ""}};
  EXPECT_EQ(codedKeys(CodingDao(db_).events(third_)), expected);
  writeFileBytes(path("bad.csv"), "label,start_ms,end_ms\nnote,300,200\n");
  EXPECT_EQ(errorOf([&] { TrialCsv(db_).importAnnotations(third_, path("bad.csv")); }),
            path("bad.csv") + ":2: end_ms 200 before start_ms 300 (or negative time)");
}

TEST_P(CodedTrackTest, BorisExportNamesTheVideoAndCarriesTheCodedEvents) {
  CodingDao(db_).ensureScheme("exports");
  const std::string out = path("coded.boris");
  EXPECT_EQ(BorisExport(db_).exportTrial(trial_, out).written, 5);
  QJsonObject project = readJson(out);
  QJsonObject observation = project["observations"].toObject()[QString("trial-%1").arg(trial_)].toObject();
  EXPECT_EQ(observation["type"].toString(), "MEDIA");
  // The video by its path from the project's folder (path("")), as BORIS resolves it.
  const QString relative = QString::fromStdString(mediaFolder_ + "/trial-" + std::to_string(trial_) + "-robot_camera.avi");
  EXPECT_EQ(observation["file"].toObject()["1"].toArray()[0].toString(), relative);
  EXPECT_DOUBLE_EQ(observation["media_info"].toObject()["length"].toObject()[relative].toDouble(),
                   0.76);  // 20 frames every 40 ms
  // From another folder: up and down again.
  QDir(QString::fromStdString(path(""))).mkpath("exports/boris");
  BorisExport(db_).exportTrial(trial_, path("exports/boris/coded.boris"));
  EXPECT_EQ(readJson(path("exports/boris/coded.boris"))["observations"]
                .toObject()[QString("trial-%1").arg(trial_)]
                .toObject()["file"]
                .toObject()["1"]
                .toArray()[0]
                .toString(),
            "../../" + relative);
  // The scheme's keys and colours; the note a point event.
  bool sawScheme = false;
  for (const auto& b : project["behaviors_conf"].toObject()) {
    const QJsonObject o = b.toObject();
    if (o["code"].toString() == "note") {
      sawScheme = true;
      EXPECT_EQ(o["type"].toString(), "Point event");
      EXPECT_EQ(o["key"].toString(), "N");
    }
  }
  EXPECT_TRUE(sawScheme);
  // anna's events: the robot turn's start and stop, the note once with its comment.
  std::vector<std::tuple<double, std::string, std::string>> anna;
  for (const auto& value : observation["events"].toArray()) {
    const QJsonArray e = value.toArray();
    if (e[1].toString() == "anna")
      anna.emplace_back(e[0].toDouble(), e[2].toString().toStdString(), e[4].toString().toStdString());
  }
  EXPECT_EQ(anna, (std::vector<std::tuple<double, std::string, std::string>>{{1.5, "robot peek-a-boo turn", ""},
                                                                             {2.04, "human peek-a-boo turn", ""},
                                                                             {2.6, "note", "partner laughs"},
                                                                             {3.0, "robot peek-a-boo turn", ""},
                                                                             {3.52, "human peek-a-boo turn", ""}}));

  ExportOptions withMedia;
  withMedia.withMedia = true;
  QDir(QString::fromStdString(path(""))).mkpath("pack");
  BorisExport(db_).exportTrial(trial_, path("pack/coded.boris"), withMedia);
  observation =
      readJson(path("pack/coded.boris"))["observations"].toObject()[QString("trial-%1").arg(trial_)].toObject();
  const std::string name = "trial-" + std::to_string(trial_) + "-robot_camera.avi";
  EXPECT_EQ(observation["file"].toObject()["1"].toArray()[0].toString().toStdString(), name);
  EXPECT_EQ(readFileBytes(path("pack/" + name)), readFileBytes(video()));

  // A trial without video is a live observation.
  BorisExport(db_).exportTrial(other_, path("live.boris"));
  observation = readJson(path("live.boris"))["observations"].toObject()[QString("trial-%1").arg(other_)].toObject();
  EXPECT_EQ(observation["type"].toString(), "LIVE");
}

TEST_P(CodedTrackTest, BorisRoundTripImportsTheCodedEventsWithoutTheLog) {
  const std::string out = path("coded.boris");
  BorisExport(db_).exportTrial(trial_, out);
  EXPECT_EQ(BorisImport(db_).importInto(third_, out).imported, 5);
  EXPECT_EQ(codedKeys(CodingDao(db_).events(third_)), codedKeys(CodingDao(db_).events(trial_)));
  EXPECT_THROW(BorisImport(db_).importInto(third_, out), DuplicateImportError);
}

TEST_P(CodedTrackTest, ABorisProjectCodedElsewhereImportsAsACodersTrack) {
  const std::string file = path("lab.boris");
  const std::string head = R"({"project_format_version": "7.0",
 "behaviors_conf": {"0": {"code": "peek", "type": "State event", "key": "p"},
                    "1": {"code": "laugh", "type": "Point event", "key": "l"}},
 "observations": {"session 3": {"type": "MEDIA", "time offset": 0, "events": [
)";
  writeFileBytes(file, head + R"(  [1.25, "child", "peek", "", "first", 31],
  [2.5, "", "laugh", "", "", 62],
  [3.0, "child", "peek", "", "", 75],
  [4.0, "", "peek", "", "", 100],
  [4.75, "", "peek", "", "", 118]]}}})");
  ImportOptions options;
  options.coder = "eve";
  options.shift_ms = -250;  // the room video started 250 ms before the trial
  EXPECT_EQ(BorisImport(db_).importInto(third_, file, options).imported, 3);
  EXPECT_EQ(codedKeys(CodingDao(db_).events(third_)), (std::multiset<CodedKey>{{"eve", "peek", 1000, 2750, "first"},
                                                                               {"eve", "laugh", 2250, 2250, ""},
                                                                               {"eve", "peek", 3750, 4500, ""}}));

  auto expectError = [&](const std::string& content, const std::string& message) {
    writeFileBytes(path("bad.boris"), content);
    EXPECT_EQ(errorOf([&] { BorisImport(db_).importInto(other_, path("bad.boris")); }), path("bad.boris") + message);
  };
  expectError(head + R"(  [1.25, "child", "peek", "", "", 31]]}}})",
              ": observation 'session 3': state event 'peek' of 'child' started at 1.250000 s is never stopped");
  expectError(head + R"(  [1.25, "child", "jump", "", "", 31]]}}})",
              ": observation 'session 3', event 0: behaviour 'jump' is not in behaviors_conf");
  expectError(head + "  [1.25, \"child\",\n \"peek\" \"\"]]}}}",
              ":6: not a BORIS project (JSON: missing value separator)");
  expectError(R"({"observations": {"a": {}, "b": {}}})",
              ": the project has 2 observations; name the one to import (a, b)");
  EXPECT_EQ(annotationCount(other_), 0);
}

TEST_P(CodedTrackTest, BorisExportGivesALinkedVideoItsOwnLengthAndFrameRate) {
  // Megamind.avi: its AVI header (read by hand) gives 270 frames at 2997/125 = 23.976 frames/s,
  // so 270 * 125 / 2997 = 11.261 s. Linked to a trial without recorded video, 1.5 s after its start.
  CodingDao dao(db_);
  dao.insertVideoLink({0, third_, linkPath("room/megamind.avi"), 1500, "room camera"});
  QDir(QString::fromStdString(path(""))).mkpath("room");
  ASSERT_TRUE(QFile::copy(EIHA_TEST_DATA_DIR "/video/Megamind.avi", QString::fromStdString(path("room/megamind.avi"))));
  CodedEvent event;
  event.trialId = third_;
  event.coder = "cleo";
  event.label = "note";
  event.start_ms = event.end_ms = 3500;  // 2.0 s into the video: frame floor(2.0 * 23.976) = 47
  dao.insertEvent(event);
  const ExportResult result = BorisExport(db_).exportTrial(third_, path("room.boris"));
  EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
  const QJsonObject observation =
      readJson(path("room.boris"))["observations"].toObject()[QString("trial-%1").arg(third_)].toObject();
  EXPECT_EQ(observation["file"].toObject()["1"].toArray()[0].toString(), "room/megamind.avi");
  const QJsonObject info = observation["media_info"].toObject();
  EXPECT_NEAR(info["length"].toObject()["room/megamind.avi"].toDouble(), 11.261, 0.001);
  EXPECT_NEAR(info["fps"].toObject()["room/megamind.avi"].toDouble(), 23.976, 0.001);
  EXPECT_DOUBLE_EQ(observation["time offset"].toDouble(), 1.5);
  bool sawNote = false;
  for (const auto& value : observation["events"].toArray()) {
    const QJsonArray e = value.toArray();
    if (e[1].toString() != "cleo") continue;
    sawNote = true;
    EXPECT_DOUBLE_EQ(e[0].toDouble(), 3.5);
    EXPECT_EQ(e[5].toInt(), 47);
  }
  EXPECT_TRUE(sawNote);

  // A file OpenCV cannot read keeps placeholders, and the export says so.
  writeFileBytes(path("room/fake.mp4"), "not really a video");
  dao.insertVideoLink({0, third_, linkPath("room/fake.mp4"), 0, "fake"});
  const ExportResult withFake = BorisExport(db_).exportTrial(third_, path("room.boris"));
  ASSERT_EQ(withFake.warnings.size(), 1u);
  EXPECT_NE(withFake.warnings[0].find("cannot read the frame count and rate of " + path("room/fake.mp4")),
            std::string::npos)
      << withFake.warnings[0];
}

TEST_P(CodedTrackTest, WithMediaNeverOverwritesADifferentFileOfTheSameName) {
  CodingDao(db_).insertVideoLink({0, trial_, linkPath("room/cam.mp4"), 0, "room camera"});
  QDir(QString::fromStdString(path(""))).mkpath("room");
  writeFileBytes(path("room/cam.mp4"), "room camera, take 1");
  QDir(QString::fromStdString(path(""))).mkpath("pack");
  ExportOptions withMedia;
  withMedia.withMedia = true;
  // Another file of the same name and the same size (19 bytes) is in the way.
  writeFileBytes(path("pack/cam.mp4"), "room camera, take 2");
  for (const bool boris : {true, false}) {
    const std::string out = path(boris ? "pack/trial.boris" : "pack/trial.eaf");
    const std::string error = errorOf([&] {
      if (boris)
        BorisExport(db_).exportTrial(trial_, out, withMedia);
      else
        EafFile(db_).exportTrial(trial_, out, withMedia);
    });
    EXPECT_EQ(error, "cannot copy the video " + path("room/cam.mp4") + " beside the export: " + path("pack/cam.mp4") +
                         " is a different file of the same name (nothing was overwritten); move or rename it, or "
                         "export into another folder");
    EXPECT_EQ(readFileBytes(path("pack/cam.mp4")), "room camera, take 2");
    EXPECT_FALSE(QFile::exists(QString::fromStdString(out)));
  }
  // The same content (an earlier export's copy) is kept and referenced.
  writeFileBytes(path("pack/cam.mp4"), "room camera, take 1");
  const ExportResult result = BorisExport(db_).exportTrial(trial_, path("pack/trial.boris"), withMedia);
  EXPECT_EQ(result.mediaFiles.back(), path("pack/cam.mp4"));
  EXPECT_EQ(readFileBytes(path("pack/cam.mp4")), "room camera, take 1");
  EXPECT_FALSE(QFile::exists(QString::fromStdString(path("pack/cam.mp4.part"))));
}

TEST_P(CodedTrackTest, EafTimeOriginIsTheMediaTimeAtTrialStart) {
  // trial_ms = video_ms + offset_ms. A room camera started 1234 ms before the trial
  // (offset -1234): trial time 0 is 1234 ms into it, TIME_ORIGIN="1234". One that
  // started 800 ms after the trial (offset +800) would need TIME_ORIGIN -800: none
  // is written, and the warning says how to code against it.
  QDir(QString::fromStdString(path(""))).mkpath("room");
  writeFileBytes(path("room/early.mp4"), "early");
  writeFileBytes(path("room/late.mp4"), "late");
  CodingDao(db_).insertVideoLink({0, trial_, linkPath("room/early.mp4"), -1234, "early"});
  CodingDao(db_).insertVideoLink({0, trial_, linkPath("room/late.mp4"), 800, "late"});
  const ExportResult result = EafFile(db_).exportTrial(trial_, path("origin.eaf"));
  const std::string xml = readFileBytes(path("origin.eaf"));
  EXPECT_NE(xml.find("RELATIVE_MEDIA_URL=\"./room/early.mp4\" TIME_ORIGIN=\"1234\""), std::string::npos) << xml;
  const size_t late = xml.find("RELATIVE_MEDIA_URL=\"./room/late.mp4\"");
  ASSERT_NE(late, std::string::npos);
  EXPECT_EQ(xml.substr(late, xml.find('>', late) - late).find("TIME_ORIGIN"), std::string::npos);
  ASSERT_EQ(result.warnings.size(), 1u);
  const std::string& warning = result.warnings[0];
  EXPECT_NE(warning.find(path("room/late.mp4") + " starts 800 ms after the trial"), std::string::npos) << warning;
  EXPECT_NE(warning.find("shift all annotations by -800 ms"), std::string::npos) << warning;
  EXPECT_NE(warning.find("eiha import --shift-ms 800"), std::string::npos) << warning;
}

EIHA_ON_EVERY_BACKEND(ExportTest);
EIHA_ON_EVERY_BACKEND(CodedTrackTest);
