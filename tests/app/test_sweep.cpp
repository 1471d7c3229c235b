// Parameter sweeps: one dotted parameter replaced, every value one condition, table, CSV and plot;
// recorded into a study database, sharded, and read back from the (merged) database.
#include <gtest/gtest.h>

#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <sstream>

#include "app/runtime/parameters_json.h"
#include "app/runtime/sweep.h"
#include "sessions/database.h"
#include "sessions/study_merge.h"
#include "sessions/trial_dao.h"

using namespace eiha::app;

namespace {

eiha::core::EngineParameters stm() { return *eiha::core::EngineParameters::preset("stm"); }

/// The message of the std::runtime_error `f` throws ("" when it does not throw).
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

QJsonObject jsonOf(const std::string& text) {
  return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

bool isPng(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return false;
  return file.size() > 0 && file.read(8) == QByteArray("\x89PNG\r\n\x1a\n", 8);
}

/// 2 values (stm.mem_length_s 1, 2.5) x 2 trials x 1.5 min (one of the two learns peek-a-boo), seed 7,
/// recorded into `db` ("" = not recorded).
SweepConfig smallSweep(const std::string& db) {
  SweepConfig config;
  config.parameter = "stm.mem_length_s";
  config.values = {"1", "2.5"};
  config.trials = 2;
  config.minutes = 1.5;
  config.seed = 7;
  config.dbPath = db;
  return config;
}

/// What a trial gave, as one text: the fields a run and a database both have.
std::string trialText(const TrialResult& t) {
  return t.condition + "|" + std::to_string(t.trial) + "|" + std::to_string(t.seed) + "|" + t.status + "|" +
         t.outcomeJson + "|" + std::to_string(t.steps) + "|" + t.parametersJson;
}

}  // namespace

TEST(Sweep, WithParameterReplacesExactlyOneKey) {
  const auto base = stm();
  auto p = withParameter(base, "stm.mem_length_s", "2");
  EXPECT_EQ(p.stm.memLength_s, 2.0);
  p.stm.memLength_s = base.stm.memLength_s;
  EXPECT_EQ(p, base);  // nothing else changed

  EXPECT_FALSE(withParameter(base, "selector.behaviour_sets", "false").selector.behaviourSets);
  EXPECT_EQ(withParameter(base, "selector.initial_temperature", "10").selector.initialTemperature, 10.0);
  EXPECT_EQ(withParameter(base, "experience.value_decay_per", "frame").experience.valueDecayClock,
            eiha::core::DecayClock::Frame);  // a bare word is a string
  EXPECT_EQ(withParameter(base, "experience.value_decay_per", "\"experience\"").experience.valueDecayClock,
            eiha::core::DecayClock::Experience);
  EXPECT_EQ(withParameter(base, "frame_rate_hz", "10").frameRate_hz, 10.0);  // a top-level key
}

TEST(Sweep, UnknownKeysAndBadValuesAreNamed) {
  const auto base = stm();
  const std::string unknown = errorOf([&] { withParameter(base, "stm.mem_lenght_s", "2"); });
  EXPECT_NE(unknown.find("unknown parameter 'stm.mem_lenght_s'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("stm.mem_length_s"), std::string::npos) << unknown;  // the known keys are listed
  EXPECT_NE(errorOf([&] { withParameter(base, "nosuchgroup.x", "1"); }).find("nosuchgroup.x"), std::string::npos);
  EXPECT_NE(errorOf([&] { withParameter(base, "stm", "1"); }).find("unknown parameter 'stm'"), std::string::npos);

  const std::string word = errorOf([&] { withParameter(base, "stm.mem_length_s", "abc"); });
  EXPECT_NE(word.find("bad value 'abc' for stm.mem_length_s"), std::string::npos) << word;
  const std::string fraction = errorOf([&] { withParameter(base, "layout.bins", "2.5"); });
  EXPECT_NE(fraction.find("'2.5' for layout.bins"), std::string::npos) << fraction;
  const std::string negative = errorOf([&] { withParameter(base, "stm.mem_length_s", "-1"); });
  EXPECT_NE(negative.find("bad value '-1' for stm.mem_length_s"), std::string::npos) << negative;

  SweepConfig config;
  config.parameter = "stm.nope";
  config.values = {"1"};
  EXPECT_NE(errorOf([&] { runSweep(config); }).find("stm.nope"), std::string::npos);  // before any trial
  config.parameter = "stm.mem_length_s";
  config.base = "nosuchpreset";
  EXPECT_NE(errorOf([&] { runSweep(config); }).find("nosuchpreset"), std::string::npos);
}

// 2 values x 1 trial x 0.3 min.
TEST(Sweep, TinySweepRunsEveryValueWithTheSameSeeds) {
  SweepConfig config = smallSweep("");
  config.trials = 1;
  config.minutes = 0.3;
  const SweepResults results = runSweep(config);

  ASSERT_EQ(results.points.size(), 2u);
  ASSERT_EQ(results.experiment.trials.size(), 2u);
  const double expected[] = {1.0, 2.5};
  for (size_t k = 0; k < 2; ++k) {
    const TrialResult& t = results.experiment.trials[k];
    // The value reached the trial: its recorded parameters, and only that key differs from the base.
    const QJsonObject json = jsonOf(t.parametersJson);
    EXPECT_EQ(json["stm"].toObject()["mem_length_s"].toDouble(), expected[k]);
    auto p = parametersFromJson(json);
    EXPECT_EQ(p.stm.memLength_s, expected[k]);
    p.stm.memLength_s = stm().stm.memLength_s;
    EXPECT_EQ(p, stm());
    EXPECT_EQ(t.seed, eiha::core::deriveSeed(7, 0));  // trial 0 of every value
    EXPECT_EQ(t.duration_s, 18.0);                    // 0.3 min

    const SweepPoint& point = results.points[k];
    EXPECT_EQ(point.value, config.values[k]);
    EXPECT_EQ(point.number, expected[k]);
    EXPECT_EQ(point.trials, 1);
    for (size_t g = 0; g < 2; ++g) EXPECT_EQ(point.learned[g], t.outcomes[g].learned ? 1 : 0);
  }

  // Table: title, header, one row per value with learned/trials and the percentage.
  const auto rows = lines(formatSweepTable(results));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], "Sweep of stm.mem_length_s (base stm): 1 trials per value, 0.3 min, seed 7");
  EXPECT_EQ(rows[1].rfind("value", 0), 0u);
  for (size_t k = 0; k < 2; ++k) {
    const TrialResult& t = results.experiment.trials[k];
    const bool peekaboo = t.outcomes[0].learned, drumming = t.outcomes[1].learned;
    std::string expectedStart = config.values[k];
    expectedStart += std::string(8 - expectedStart.size(), ' ');
    expectedStart += std::string(peekaboo ? "1/1       100%  " : "0/1       0%    ");
    expectedStart += std::string(drumming ? "1/1       100%  " : "0/1       0%    ");
    EXPECT_EQ(rows[2 + k].substr(0, expectedStart.size()), expectedStart) << rows[2 + k];
  }

  const auto csv = lines(sweepCsv(results));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0].rfind("parameter,value,trials,peekaboo_learned,peekaboo_percent,", 0), 0u);
  EXPECT_EQ(csv[1].rfind("stm.mem_length_s,1,1,", 0), 0u);
  EXPECT_EQ(csv[2].rfind("stm.mem_length_s,2.5,1,", 0), 0u);

  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString png = dir.filePath("sweep.png");
  saveSweepPlot(results, png, 640, 400);
  EXPECT_TRUE(isPng(png));
  const QImage image(png);
  EXPECT_EQ(image.width(), 640);
  EXPECT_EQ(image.height(), 400);
}

TEST(Sweep, PlotOfNonNumericValuesUsesTheirNames) {
  SweepResults results;
  results.config.parameter = "experience.value_decay_per";
  for (const char* v : {"frame", "experience"}) {
    SweepPoint p;
    p.value = v;
    p.trials = 4;
    p.learned = {1, 0};
    results.points.push_back(p);
  }
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  saveSweepPlot(results, dir.filePath("words.png"));
  EXPECT_TRUE(isPng(dir.filePath("words.png")));
  EXPECT_NE(errorOf([&] { saveSweepPlot(results, "/nonexistent-dir/x.png"); }).find("/nonexistent-dir/x.png"),
            std::string::npos);
}

// The CLI without a display and without QT_QPA_PLATFORM (1 value x 1 trial x 0.1 min), when eiha is built.
TEST(Sweep, SweepCommandPlotsWithoutADisplay) {
  const QString eiha = QStringLiteral(EIHA_BINARY_DIR "/app/eiha");
  if (!QFile::exists(eiha)) GTEST_SKIP() << "eiha not built";
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY"}) env.remove(name);
  QProcess process;
  process.setProcessEnvironment(env);
  process.start(eiha, {"sweep", "--parameter", "selector.initial_temperature", "--values", "3", "--trials", "1",
                       "--minutes", "0.1", "--png", dir.filePath("t.png"), "--csv", dir.filePath("t.csv")});
  ASSERT_TRUE(process.waitForFinished(120000));
  EXPECT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
  EXPECT_NE(process.readAllStandardOutput().toStdString().find("Sweep of selector.initial_temperature"),
            std::string::npos);
  EXPECT_TRUE(isPng(dir.filePath("t.png")));
  EXPECT_TRUE(QFile::exists(dir.filePath("t.csv")));

  process.start(eiha, {"sweep", "--parameter", "stm.nope", "--values", "1"});
  ASSERT_TRUE(process.waitForFinished(20000));
  EXPECT_EQ(process.exitCode(), 1);
  EXPECT_NE(process.readAllStandardError().toStdString().find("unknown parameter 'stm.nope'"), std::string::npos);
}

// The sweep whole, recorded, and as 3 shards merged: 4 trials in 3 parts
// [4*0/3, 4*1/3) = [0, 1), [1, 2), [2, 4).
TEST(SweepDatabase, ShardsMergedGiveTheWholeSweepsTablesTrialByTrial) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const std::string wholeDb = dir.filePath("whole.sqlite").toStdString();
  const SweepResults whole = runSweep(smallSweep(wholeDb));
  ASSERT_EQ(whole.experiment.trials.size(), 4u);
  ASSERT_EQ(whole.points.size(), 2u);
  EXPECT_GT(whole.points[0].learned[0] + whole.points[1].learned[0], 0) << "the tables compared have learning times";

  // Every trial records its value and its place in the sweep (written out by hand).
  eiha::sessions::Database database;
  database.openOrThrow(wholeDb);
  const std::vector<eiha::sessions::TrialRow> rows = eiha::sessions::TrialDao(database.connection()).all();
  ASSERT_EQ(rows.size(), 4u);
  const char* conditions[] = {"stm.mem_length_s=1", "stm.mem_length_s=1", "stm.mem_length_s=2.5",
                              "stm.mem_length_s=2.5"};
  const char* notes[] = {
      R"({"sweep":{"base":"stm","minutes":1.5,"parameter":"stm.mem_length_s","seed":"7","trial":0,"trials":2,"value":"1","value_index":0,"values":["1","2.5"]}})",
      R"({"sweep":{"base":"stm","minutes":1.5,"parameter":"stm.mem_length_s","seed":"7","trial":1,"trials":2,"value":"1","value_index":0,"values":["1","2.5"]}})",
      R"({"sweep":{"base":"stm","minutes":1.5,"parameter":"stm.mem_length_s","seed":"7","trial":0,"trials":2,"value":"2.5","value_index":1,"values":["1","2.5"]}})",
      R"({"sweep":{"base":"stm","minutes":1.5,"parameter":"stm.mem_length_s","seed":"7","trial":1,"trials":2,"value":"2.5","value_index":1,"values":["1","2.5"]}})"};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[i].condition, conditions[i]) << "trial " << i + 1;
    EXPECT_EQ(rows[i].notes, notes[i]) << "trial " << i + 1;
    EXPECT_EQ(rows[i].seed, eiha::core::deriveSeed(7, i % 2)) << "trial " << i + 1;
    EXPECT_EQ(rows[i].status, "complete");
    EXPECT_EQ(whole.experiment.trials[i].condition, conditions[i]);
    EXPECT_EQ(whole.experiment.trials[i].trialId, rows[i].id);
  }
  database.close();

  const size_t expectedSizes[] = {1, 1, 2};
  std::vector<std::string> shardTrials;
  eiha::sessions::Database merged;
  merged.openOrThrow(dir.filePath("merged.sqlite").toStdString());
  for (int i = 1; i <= 3; ++i) {
    const std::string shardDb = dir.filePath(QStringLiteral("shard-%1.sqlite").arg(i)).toStdString();
    SweepConfig config = smallSweep(shardDb);
    config.shard = TrialShard::parse(std::to_string(i) + "/3");
    const SweepResults shard = runSweep(config);
    ASSERT_EQ(shard.experiment.trials.size(), expectedSizes[i - 1]) << "shard " << i;
    for (const TrialResult& t : shard.experiment.trials) shardTrials.push_back(trialText(t));
    EXPECT_EQ(
        lines(formatSweepTable(shard))[0],
        "Sweep of stm.mem_length_s (base stm): 2 trials per value, 1.5 min, seed 7, shard " + std::to_string(i) + "/3");
    EXPECT_EQ(eiha::sessions::mergeStudy(merged, shardDb).copied, static_cast<int>(expectedSizes[i - 1]));
  }
  merged.close();

  // The shards ran the whole sweep's trials, in its order.
  ASSERT_EQ(shardTrials.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(shardTrials[i], trialText(whole.experiment.trials[i])) << "trial " << i + 1;

  for (const std::string& db : {dir.filePath("merged.sqlite").toStdString(), wholeDb}) {
    const SweepResults recorded = sweepFromDatabase(db);
    ASSERT_EQ(recorded.experiment.trials.size(), 4u) << db;
    for (size_t i = 0; i < 4; ++i)
      EXPECT_EQ(trialText(recorded.experiment.trials[i]), trialText(whole.experiment.trials[i]))
          << db << " trial " << i + 1;
    ASSERT_EQ(recorded.points.size(), 2u);
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(recorded.points[k].value, whole.points[k].value);
      EXPECT_EQ(recorded.points[k].number, whole.points[k].number);
      EXPECT_EQ(recorded.points[k].trials, 2);
      EXPECT_EQ(recorded.points[k].learned, whole.points[k].learned);
      EXPECT_EQ(recorded.points[k].learningTimes_s, whole.points[k].learningTimes_s);
    }
    EXPECT_EQ(formatSweepTable(recorded), formatSweepTable(whole)) << db;
    EXPECT_EQ(sweepCsv(recorded), sweepCsv(whole)) << db;
    EXPECT_EQ(missingSweepTrials(recorded), "");
  }

  // One shard alone: the values it lacks are named.
  const SweepResults third = sweepFromDatabase(dir.filePath("shard-3.sqlite").toStdString());
  EXPECT_EQ(missingSweepTrials(third), "value 1: 0 of 2 trials recorded\n");
  EXPECT_EQ(third.points[1].trials, 2);
}

TEST(SweepDatabase, ADatabaseWithoutOrWithSeveralSweepsIsNamed) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const std::string db = dir.filePath("study.sqlite").toStdString();
  ExperimentConfig experiment;
  experiment.conditions = {"stm"};
  experiment.trials = 1;
  experiment.minutes = 0.1;
  experiment.dbPath = db;
  EXPECT_EQ(errorOf([&] { sweepFromDatabase(db); }), db + ": no such file");
  EXPECT_FALSE(QFile::exists(QString::fromStdString(db))) << "reading does not create it";
  runExperiment(experiment);
  EXPECT_EQ(errorOf([&] { sweepFromDatabase(db); }), db + " holds no ended sweep trials (recorded by eiha sweep --db)");

  SweepConfig one = smallSweep(db);
  one.values = {"1"};
  one.trials = 1;
  one.minutes = 0.1;
  runSweep(one);
  SweepConfig other = one;
  other.parameter = "selector.initial_temperature";
  other.values = {"3"};
  runSweep(other);
  EXPECT_EQ(errorOf([&] { sweepFromDatabase(db); }),
            db + " holds 2 sweeps (choose one with --parameter):\n"
                 "  selector.initial_temperature (base stm, 1 values, 1 trials per value, seed 7)\n"
                 "  stm.mem_length_s (base stm, 1 values, 1 trials per value, seed 7)");
  const SweepResults picked = sweepFromDatabase(db, std::string("selector.initial_temperature"));
  ASSERT_EQ(picked.points.size(), 1u);
  EXPECT_EQ(picked.points[0].value, "3");
  EXPECT_EQ(picked.experiment.trials.at(0).condition, "selector.initial_temperature=3");

  runSweep(one);  // the same sweep again into the same database
  const std::string repeated = errorOf([&] { sweepFromDatabase(db, std::string("stm.mem_length_s")); });
  EXPECT_NE(repeated.find(": trial 0 of value 1 of stm.mem_length_s is there twice (trials 2 and 4)"),
            std::string::npos)
      << repeated;
  SweepConfig twice = smallSweep("");
  twice.values = {"1", "2", "1"};
  EXPECT_EQ(errorOf([&] { runSweep(twice); }), "sweep of stm.mem_length_s: value '1' given twice");
}
