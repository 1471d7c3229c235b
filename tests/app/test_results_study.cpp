// The results of a study database built by the test with known outcomes
// (tests/app/support_results_study.h): every number worked out by hand or by
// enumeration in this file; coders, consensus, exclusions, agreement, the
// CSV tables and the command line; and a simulated experiment analysed from
// its recorded logs the same way.

#include <gtest/gtest.h>

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <cmath>

#include "app/runtime/experiment.h"
#include "app/runtime/outcome.h"
#include "app/runtime/results_source.h"
#include "app/runtime/results_tables.h"
#include "app/runtime/text_format.h"
#include "sessions/annotation_dao.h"
#include "sessions/csv_table.h"
#include "sessions/database.h"
#include "sessions/event_dao.h"
#include "sessions/trial_dao.h"
#include "tests/app/support_results_study.h"

namespace {

using namespace eiha;
using app::ResultsRequest;
using app::ResultsSource;
using core::Behaviour;

/// Exact two-sided permutation p of mean(y) - mean(x) by enumerating every
/// split of the pooled values (bit masks), independent of core::statistics.
double enumeratedP(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> pooled(x);
  pooled.insert(pooled.end(), y.begin(), y.end());
  double sx = 0, sy = 0;
  for (double v : x) sx += v;
  for (double v : y) sy += v;
  const double observed = sy / y.size() - sx / x.size();
  const int n = static_cast<int>(pooled.size());
  int extreme = 0, all = 0;
  for (int mask = 0; mask < (1 << n); ++mask) {
    if (__builtin_popcount(static_cast<unsigned>(mask)) != static_cast<int>(x.size())) continue;
    double a = 0, b = 0;
    for (int i = 0; i < n; ++i) ((mask >> i) & 1 ? a : b) += pooled[static_cast<size_t>(i)];
    if (std::fabs(b / y.size() - a / x.size()) >= std::fabs(observed) - 1e-9) ++extreme;
    ++all;
  }
  return static_cast<double>(extreme) / all;
}

/// Within 4 standard errors of a randomised p with `samples` draws (plus its 1/(samples+1) offset).
void expectNearExact(double p, double exact, int samples) {
  const double se = std::sqrt(exact * (1 - exact) / samples);
  EXPECT_NEAR(p, exact, 4 * se + 1.0 / (samples + 1)) << "exact " << exact;
}

class ResultsStudy : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    path_ = dir_.filePath("study.sqlite").toStdString();
    app::testing::buildResultsStudy(path_);
    db_.openOrThrow(path_);
  }
  app::StudyReport report(const std::string& source, const std::string& reference = "stm") {
    ResultsRequest request;
    request.source = ResultsSource::parse(source);
    request.study.reference = reference;
    return app::buildStudyReport(db_, request);
  }
  QTemporaryDir dir_;
  std::string path_;
  sessions::Database db_;
};

TEST_F(ResultsStudy, CoderAnnaGivesThePapersTables) {
  const app::StudyReport r = report("coder:anna");
  ASSERT_EQ(r.results.conditions, (std::vector<std::string>{"stm", "truncated", "none"}));
  ASSERT_EQ(r.results.trials.size(), 15u);
  ASSERT_EQ(r.excluded.size(), 1u);
  EXPECT_EQ(r.excluded[0].trialId, 16);
  EXPECT_EQ(r.excluded[0].reason, "status aborted");

  // Peek-a-boo. stm 5/5: 20 30 40 50 60 s, mean 40, SD sqrt((400+100+0+100+400)/4) = sqrt(250).
  const auto& pStm = r.results.summary(Behaviour::Peekaboo, "stm");
  EXPECT_EQ(pStm.successes, 5);
  EXPECT_EQ(pStm.trials, 5);
  EXPECT_DOUBLE_EQ(pStm.percent, 100.0);
  EXPECT_NEAR(*pStm.meanTime_s, 40.0, 1e-9);
  EXPECT_NEAR(*pStm.sdTime_s, std::sqrt(250.0), 1e-9);
  EXPECT_FALSE(pStm.fisher);
  // truncated 4/5: 25 35 45 55, mean 40, SD sqrt((225+25+25+225)/3). Fisher [5,0; 4,1]:
  // successes 9, P(4) = P(5) = 1/2: one-sided (stm more) 0.5, two-sided 1.
  const auto& pTrunc = r.results.summary(Behaviour::Peekaboo, "truncated");
  EXPECT_EQ(pTrunc.successes, 4);
  EXPECT_DOUBLE_EQ(pTrunc.percent, 80.0);
  EXPECT_NEAR(*pTrunc.meanTime_s, 40.0, 1e-9);
  EXPECT_NEAR(*pTrunc.sdTime_s, std::sqrt(500.0 / 3.0), 1e-9);
  EXPECT_NEAR(pTrunc.fisher->greater, 0.5, 1e-12);
  EXPECT_NEAR(pTrunc.fisher->twoSided, 1.0, 1e-12);
  ASSERT_EQ(pTrunc.times_s.size(), 5u);
  EXPECT_FALSE(pTrunc.times_s[3]);  // trial 9: X
  // Equal means: every relabelling is at least as extreme as 0, p = (1 + 1000) / 1001 = 1.
  EXPECT_NEAR(pTrunc.permutation->meanDifference, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(pTrunc.permutation->pTwoSided, 1.0);
  EXPECT_EQ(pTrunc.permutation->samples, 1000);
  // none 5/5 at 30 s: mean 30, SD 0, diff -10; Fisher [5,0; 5,0] = 1.
  const auto& pNone = r.results.summary(Behaviour::Peekaboo, "none");
  EXPECT_NEAR(*pNone.sdTime_s, 0.0, 1e-9);
  EXPECT_NEAR(pNone.fisher->greater, 1.0, 1e-12);
  EXPECT_NEAR(pNone.permutation->meanDifference, -10.0, 1e-9);
  expectNearExact(pNone.permutation->pTwoSided, enumeratedP({20, 30, 40, 50, 60}, {30, 30, 30, 30, 30}), 1000);

  // Drumming. stm 4/5: 100 120 140 160, mean 130, SD sqrt(2000/3).
  const auto& dStm = r.results.summary(Behaviour::Drumming, "stm");
  EXPECT_EQ(dStm.successes, 4);
  EXPECT_NEAR(*dStm.meanTime_s, 130.0, 1e-9);
  EXPECT_NEAR(*dStm.sdTime_s, std::sqrt(2000.0 / 3.0), 1e-9);
  // truncated 3/5: 300 320 340, mean 320, SD 20. Fisher [4,1; 3,2]: successes 7,
  // P(x) = {10, 50, 50, 10}/120 for x = 2..5: one-sided P(x >= 4) = 0.5, two-sided 1;
  // P(observed) = 50/120 = 0.4167 is no p-value and appears in no table.
  const auto& dTrunc = r.results.summary(Behaviour::Drumming, "truncated");
  EXPECT_EQ(dTrunc.successes, 3);
  EXPECT_DOUBLE_EQ(dTrunc.percent, 60.0);
  EXPECT_NEAR(*dTrunc.sdTime_s, 20.0, 1e-9);
  EXPECT_NEAR(dTrunc.fisher->greater, 0.5, 1e-12);
  EXPECT_NEAR(dTrunc.fisher->twoSided, 1.0, 1e-12);
  // diff 190; with y the 3 truncated values, diff = (7 Sy - 4440) / 12, |diff| >= 190 only
  // for Sy = 960 (the observed split): exact p = 1 / C(7,3) = 1/35.
  EXPECT_NEAR(dTrunc.permutation->meanDifference, 190.0, 1e-9);
  EXPECT_NEAR(enumeratedP({100, 120, 140, 160}, {300, 320, 340}), 1.0 / 35.0, 1e-12);
  expectNearExact(dTrunc.permutation->pTwoSided, 1.0 / 35.0, 1000);
  // none 0/5: Fisher [4,1; 0,5]: P(x) = {5, 50, 100, 50, 5}/210: one-sided 5/210 = 0.0238
  // (the paper's 0.02), two-sided 10/210; no learning times to compare.
  const auto& dNone = r.results.summary(Behaviour::Drumming, "none");
  EXPECT_EQ(dNone.successes, 0);
  EXPECT_NEAR(dNone.fisher->greater, 5.0 / 210.0, 1e-12);
  EXPECT_NEAR(dNone.fisher->twoSided, 10.0 / 210.0, 1e-12);
  EXPECT_FALSE(dNone.permutation);
  EXPECT_FALSE(dNone.meanTime_s);

  // Per trial: trial 1 learns both (3 answered of 4 robot turns each, 3 + 3 human
  // turns); trial 5 misses drumming (2 answered of 3, 3 + 2 human turns).
  const auto& t1 = r.results.trials[0];
  EXPECT_EQ(t1.trialId, 1);
  EXPECT_EQ(t1.humanTurns, 6);
  EXPECT_NEAR(*t1.behaviours[0].learningTime_s, 20.0, 1e-9);
  EXPECT_EQ(t1.behaviours[0].robotTurns, 4);
  EXPECT_EQ(t1.behaviours[0].answeredTurns, 3);
  const auto& t5 = r.results.trials[4];
  EXPECT_EQ(t5.humanTurns, 5);
  EXPECT_FALSE(t5.behaviours[1].learned);
  EXPECT_EQ(t5.behaviours[1].robotTurns, 3);
  EXPECT_EQ(t5.behaviours[1].answeredTurns, 2);
}

TEST_F(ResultsStudy, TablesLabelTheTestsAndNeverShowThePointProbability) {
  const std::string text = app::formatStudyReport(report("coder:anna"));
  EXPECT_NE(text.find("one-sided (H1: stm learns more often)"), std::string::npos) << text;
  EXPECT_NE(text.find("two-sided, 1000 samples, seed 1"), std::string::npos) << text;
  EXPECT_NE(text.find("drumming  none        0/5      0%       0.024               0.048"), std::string::npos) << text;
  EXPECT_NE(text.find("drumming  truncated   3/5      60%      0.500               1.000"), std::string::npos) << text;
  EXPECT_NE(text.find("300.0 320.0 X 340.0 X"), std::string::npos) << text;
  EXPECT_EQ(text.find("0.417"), std::string::npos) << text;
  EXPECT_EQ(text.find("0.42"), std::string::npos) << text;
  EXPECT_NE(text.find("16     stm         status aborted"), std::string::npos) << text;

  const auto summary = app::studySummaryCsv(report("coder:anna").results);
  ASSERT_EQ(summary.rows.size(), 6u);
  const size_t one = summary.requireColumn("fisher_p_one_sided_reference_more", "summary");
  const size_t samples = summary.requireColumn("permutation_samples", "summary");
  EXPECT_EQ(summary.rows[5][0], "drumming");
  EXPECT_EQ(summary.rows[5][1], "none");
  EXPECT_NEAR(std::stod(summary.rows[5][one]), 5.0 / 210.0, 1e-12);
  EXPECT_EQ(summary.rows[4][samples], "1000");
  const auto trials = app::studyTrialsCsv(report("coder:anna").results);
  ASSERT_EQ(trials.rows.size(), 15u);
  EXPECT_EQ(trials.rows[8][trials.requireColumn("peekaboo_learned", "trials")], "false");
  EXPECT_EQ(trials.rows[8][trials.requireColumn("peekaboo_learning_time_s", "trials")], "");
  EXPECT_EQ(trials.rows[5][trials.requireColumn("drumming_learning_time_s", "trials")], "300");
}

TEST_F(ResultsStudy, OtherCodersConsensusAndReference) {
  // ben coded the stm trials only, 200 ms after anna: the same learning times.
  const app::StudyReport ben = report("coder:ben");
  EXPECT_EQ(ben.results.conditions, (std::vector<std::string>{"stm"}));
  EXPECT_EQ(ben.results.trials.size(), 5u);
  EXPECT_EQ(ben.excluded.size(), 11u);
  EXPECT_EQ(ben.excluded[0].reason, "not coded by ben");
  EXPECT_NEAR(*ben.results.summary(Behaviour::Drumming, "stm").meanTime_s, 130.0, 1e-9);
  // Consensus: every event pairs (200 ms apart), the mean of each pair is anna + 100 ms.
  const app::StudyReport both = report("consensus:anna,ben");
  EXPECT_EQ(both.results.trials.size(), 5u);
  EXPECT_NEAR(*both.results.trials[0].behaviours[0].learningTime_s, 20.0, 1e-9);
  EXPECT_NEAR(*both.results.summary(Behaviour::Peekaboo, "stm").meanTime_s, 40.0, 1e-9);
  // Truncated as the reference: [4,1; 5,0] for peek-a-boo: P(x >= 4) = 1.
  const app::StudyReport truncated = report("coder:anna", "truncated");
  EXPECT_EQ(truncated.results.conditions.front(), "truncated");
  EXPECT_NEAR(truncated.results.summary(Behaviour::Peekaboo, "stm").fisher->greater, 1.0, 1e-12);
  EXPECT_THROW(report("coder:anna", "long-stm"), std::invalid_argument);
  EXPECT_THROW(ResultsSource::parse("coder:"), std::invalid_argument);
  EXPECT_THROW(ResultsSource::parse("consensus:anna"), std::invalid_argument);
  EXPECT_EQ(ResultsSource::parse("consensus:anna,ben").text(), "consensus:anna,ben");
  EXPECT_EQ(app::codersOf(db_), (std::vector<std::string>{"anna", "ben"}));
}

// The hand case of the core tests as two coders of one 1 s trial:
// anna: robot [0,400), human [600,1000); ben: robot [0,300), human [500,1000).
// Categories sorted: human, robot, (none); confusion rows anna, columns ben:
// human (4,0,0), robot (0,3,1), none (1,0,1); kappa 0.44 / 0.64 = 0.6875.
TEST(ResultsAgreement, TwoCodersOfOneTrialByHand) {
  QTemporaryDir dir;
  const std::string path = dir.filePath("agreement.sqlite").toStdString();
  sessions::Database db;
  db.openOrThrow(path);
  sessions::TrialDao trials(db.connection());
  const int64_t id = trials.insert({"agreement", "P02", "stm", "{}", 1, "{}", ""}, "");
  trials.finish(id, {"complete", "", 1000});
  sessions::AnnotationDao annotations(db.connection());
  const std::string robot = "robot peek-a-boo turn", human = "human peek-a-boo turn";
  annotations.insert({0, id, "anna", "turns", robot, 0, 400, "manual", "", ""});
  annotations.insert({0, id, "anna", "turns", human, 600, 1000, "manual", "", ""});
  annotations.insert({0, id, "ben", "turns", robot, 0, 300, "manual", "", ""});
  annotations.insert({0, id, "ben", "turns", human, 500, 1000, "manual", "", ""});
  const app::TrialAgreement a = app::trialAgreement(db, id, "anna", "ben");
  EXPECT_EQ(a.grid.categories, (std::vector<std::string>{human, robot, "(none)"}));
  EXPECT_EQ(a.grid.confusion, (std::vector<std::vector<int64_t>>{{4, 0, 0}, {0, 3, 1}, {1, 0, 1}}));
  EXPECT_NEAR(*a.grid.overall.kappa, 0.6875, 1e-12);
  // Both labels match within 500 ms (ends 100 apart, starts 100 apart): F1 1; not within 50 ms.
  EXPECT_NEAR(*a.events.overall.f1, 1.0, 1e-12);
  EXPECT_NEAR(*app::trialAgreement(db, id, "anna", "ben", 100, 50).events.overall.f1, 0.0, 1e-12);
  const std::string text = app::formatAgreement(a);
  EXPECT_NE(text.find("Cohen's kappa overall 0.688 (100 ms grid)"), std::string::npos) << text;
  const auto csv = app::agreementCsv(a);
  EXPECT_EQ(csv.rows.back()[0], "(all)");
  EXPECT_EQ(csv.rows.back()[csv.requireColumn("grid_ms", "agreement")], "100");
  try {
    app::trialAgreement(db, id, "anna", "carl");
    FAIL() << "no error for a coder without events";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("coder 'carl' has no coded events in trial 1"), std::string::npos) << e.what();
  }
}

// A coder against the turns proposed from a trial's recorded log ('proposed'
// as coder B). The log (5 s trial): hide-face 1000..2000, home 2000..3000, the
// partner hides 2200..3800: proposals robot peek-a-boo turn [1000,3000) and
// human peek-a-boo turn [2200,3800). anna coded the robot turn exactly, the
// human turn as [2500,4000) and one more human turn [4200,4600); her row with
// source "proposed" is a proposal, not her coding, and is left out.
//
// Grid 100 ms, 50 cells (centres 50..4950); categories human, human + robot,
// robot, (none). Cells 0-9 none/none, 10-21 r/r, 22-24 r/(h + r), 25-29
// (h + r)/(h + r), 30-37 h/h, 38-39 h/none, 40-41 none/none, 42-45 h/none,
// 46-49 none/none. Confusion rows anna, columns proposed:
//   h: 8 0 0 6   h + r: 0 5 0 0   r: 0 3 12 0   none: 0 0 0 16
// p_o = 41/50 = 0.82; rows (14,5,15,16), columns (8,8,12,22):
// p_e = (112 + 40 + 180 + 352) / 2500 = 0.2736; kappa = 0.5464 / 0.7264 = 683/908.
// Label human: both 13 (25-37), only anna 6, only proposed 3 (22-24), neither 28:
// p_e = .38 * .32 + .62 * .68 = 0.5432, kappa = 0.2768 / 0.4568 = 346/571.
// Label robot: the same 20 cells: kappa 1.
// Events (500 ms): robot matches (0, 0); anna's [2500,4000) matches the proposed
// human turn (starts 300, ends 200 apart), [4200,4600) does not: human P 1/1, R 1/2,
// F1 2/3; overall anna 3, proposed 2, matched 2: P 1, R 2/3, F1 4/5. At 250 ms the
// human turns no longer match: matched 1, F1 2/5.
TEST(ResultsAgreement, CoderAgainstTheProposedTurnsOfARecordedTrial) {
  QTemporaryDir dir;
  sessions::Database db;
  db.openOrThrow(dir.filePath("proposed.sqlite").toStdString());
  sessions::TrialDao trials(db.connection());
  const int64_t id = trials.insert({"agreement", "P03", "stm", "{}", 1, "{}", ""}, "");
  sessions::EventDao events(db.connection());
  events.insert(id, 1000, "action_start", 0, R"({"action":"hide-face"})");
  events.insert(id, 2000, "action_end", 0, R"({"action":"hide-face"})");
  events.insert(id, 2000, "action_start", 0, R"({"action":"home"})");
  events.insert(id, 2200, "partner_hide_start", 0, "{}");
  events.insert(id, 3000, "action_end", 0, R"({"action":"home"})");
  events.insert(id, 3800, "partner_hide_end", 0, "{}");
  trials.finish(id, {"complete", "", 5000});
  sessions::AnnotationDao annotations(db.connection());
  const std::string robot = "robot peek-a-boo turn", human = "human peek-a-boo turn";
  annotations.insert({0, id, "anna", "turns", robot, 1000, 3000, "manual", "", ""});
  annotations.insert({0, id, "anna", "turns", human, 2500, 4000, "manual", "", ""});
  annotations.insert({0, id, "anna", "turns", human, 4200, 4600, "manual", "", ""});
  annotations.insert({0, id, "anna", "turns", robot, 4000, 4900, "proposed", "", ""});

  const app::TrialAgreement a = app::trialAgreement(db, id, "anna", app::kProposedCoder);
  EXPECT_EQ(a.coderB, "proposed");
  EXPECT_EQ(a.grid.span_ms, 5000);
  EXPECT_EQ(a.grid.categories, (std::vector<std::string>{human, human + " + " + robot, robot, "(none)"}));
  EXPECT_EQ(a.grid.confusion,
            (std::vector<std::vector<int64_t>>{{8, 0, 0, 6}, {0, 5, 0, 0}, {0, 3, 12, 0}, {0, 0, 0, 16}}));
  EXPECT_NEAR(a.grid.overall.observedAgreement, 0.82, 1e-12);
  EXPECT_NEAR(a.grid.overall.chanceAgreement, 0.2736, 1e-12);
  EXPECT_NEAR(*a.grid.overall.kappa, 683.0 / 908.0, 1e-12);
  EXPECT_NEAR(*a.grid.kappaOf(human).kappa, 346.0 / 571.0, 1e-12);
  EXPECT_NEAR(*a.grid.kappaOf(robot).kappa, 1.0, 1e-12);
  ASSERT_EQ(a.events.labels.size(), 2u);
  const core::LabelEventAgreement& h = a.events.labels[0];
  EXPECT_EQ(h.label, human);
  EXPECT_EQ(h.eventsA, 2);
  EXPECT_EQ(h.eventsB, 1);
  EXPECT_EQ(h.matched, 1);
  EXPECT_NEAR(*h.precision, 1.0, 1e-12);
  EXPECT_NEAR(*h.recall, 0.5, 1e-12);
  EXPECT_NEAR(*h.f1, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(*a.events.labels[1].f1, 1.0, 1e-12);
  EXPECT_EQ(a.events.overall.eventsA, 3);
  EXPECT_EQ(a.events.overall.eventsB, 2);
  EXPECT_NEAR(*a.events.overall.precision, 1.0, 1e-12);
  EXPECT_NEAR(*a.events.overall.recall, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(*a.events.overall.f1, 0.8, 1e-12);
  EXPECT_NEAR(*app::trialAgreement(db, id, "anna", app::kProposedCoder, 100, 250).events.overall.f1, 0.4, 1e-12);
  const std::string text = app::formatAgreement(a);
  EXPECT_NE(text.find("Cohen's kappa overall 0.752 (100 ms grid), observed agreement 0.8200, chance 0.2736"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("human peek-a-boo turn     0.606      2    1    1        1.000      0.500   0.667"),
            std::string::npos)
      << text;
  // The proposals as coder A: precision and recall swap.
  EXPECT_NEAR(*app::trialAgreement(db, id, app::kProposedCoder, "anna").events.overall.recall, 1.0, 1e-12);
}

// A simulated study recorded by the experiment runner is analysed from its
// logs the same way: the outcome of every trial equals what the experiment
// computed while it ran (3 conditions x 1 trial x 3 simulated minutes).
TEST(ResultsSimulated, ExperimentDatabaseFromTheLogs) {
  QTemporaryDir dir;
  app::ExperimentConfig config;
  config.trials = 1;
  config.minutes = 3.0;
  config.seed = 5;
  config.dbPath = dir.filePath("sim.sqlite").toStdString();
  const app::ExperimentResults experiment = app::runExperiment(config);
  sessions::Database db;
  db.openOrThrow(config.dbPath);
  ResultsRequest request;
  const app::StudyReport logs = app::buildStudyReport(db, request);
  ASSERT_EQ(logs.results.trials.size(), experiment.trials.size());
  EXPECT_TRUE(logs.excluded.empty());
  for (const auto& trial : experiment.trials) {
    const auto row = std::find_if(logs.results.trials.begin(), logs.results.trials.end(),
                                  [&](const core::TrialResultRow& r) { return r.trialId == *trial.trialId; });
    ASSERT_NE(row, logs.results.trials.end());
    EXPECT_EQ(row->condition, trial.condition);
    for (int b = 0; b < core::kBehaviourCount; ++b) {
      EXPECT_EQ(row->behaviours[b].learned, trial.outcomes[b].learned) << trial.condition << " " << b;
      EXPECT_EQ(row->behaviours[b].learningTime_s, trial.outcomes[b].learningTime_s);
      EXPECT_EQ(row->behaviours[b].robotTurns, trial.outcomes[b].robotTurns);
    }
  }
  // The turns Code mode proposes, taken as coded, give the logs' verdict trial by trial.
  request.source = ResultsSource::parse("proposed");
  const app::StudyReport proposed = app::buildStudyReport(db, request);
  ASSERT_EQ(proposed.results.trials.size(), 3u);
  for (const auto& row : proposed.results.trials) {
    const auto fromLogs = std::find_if(logs.results.trials.begin(), logs.results.trials.end(),
                                       [&](const core::TrialResultRow& r) { return r.trialId == row.trialId; });
    ASSERT_NE(fromLogs, logs.results.trials.end());
    for (int b = 0; b < core::kBehaviourCount; ++b)
      EXPECT_EQ(row.behaviours[b].learned, fromLogs->behaviours[b].learned) << "trial " << row.trialId << " " << b;
  }
}

// `eiha experiment` and `eiha results` on the database the experiment recorded
// (2 jobs: trial ids in the order trials were recorded, not the trial order):
// the counts, Fisher p and mean learning times always agree; the permutation p
// agrees when the times are pooled in the same order. 3 trials x 5 min of the
// fast robot, seed 2 (some trials learn; the values are whatever the run gives,
// the test compares the two paths).
TEST(ResultsSimulated, ExperimentAndResultsAgreeOnFisherAndOutcomes) {
  using app::text::fmt;
  using app::text::pad;
  QTemporaryDir dir;
  app::ExperimentConfig config;
  config.trials = 3;
  config.minutes = 5.0;
  config.seed = 2;
  config.jobs = 2;
  config.robotProfile = "fast";
  config.dbPath = dir.filePath("sim.sqlite").toStdString();
  const app::ExperimentResults experiment = app::runExperiment(config);
  const std::string tables = app::formatExperimentTables(experiment, 1000, config.seed);
  // The heading names the samples and the seed the permutation tests used.
  EXPECT_NE(tables.find("randomised permutation test, 1000 samples, seed 2, two-sided)"), std::string::npos) << tables;

  sessions::Database db;
  db.openOrThrow(config.dbPath);
  ResultsRequest request;
  request.study.seed = config.seed;
  const app::StudyReport report = app::buildStudyReport(db, request);
  ASSERT_EQ(report.results.conditions, config.conditions);
  int learned = 0;
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    const std::string name(core::ActionRepertoire::behaviourName(b));
    for (const auto& s : report.results.summaries[static_cast<size_t>(b)]) {
      learned += s.successes;
      std::string row = pad(name, 10) + pad(s.condition, 11) +
                        pad(std::to_string(s.successes) + "/" + std::to_string(s.trials), 9) +
                        pad(fmt("%.0f%%", s.percent), 9);
      row += s.fisher ? pad(fmt("%.3f", s.fisher->greater), 42) + fmt("%.3f", s.fisher->twoSided) : pad("-", 42) + "-";
      EXPECT_NE(tables.find(row + "\n"), std::string::npos) << row << "\n" << tables;
      const std::string mean = s.meanTime_s ? fmt("%.1f", *s.meanTime_s) : "-";
      EXPECT_NE(tables.find(" mean " + mean + "\n"), std::string::npos) << name << " " << s.condition << " " << mean;
    }
  }
  EXPECT_GT(learned, 0) << tables;
  // Every trial's outcome as the experiment computed it while it ran, learning time
  // included. (Truncated trial 2 of this run learns both games and stops at 250.8 s
  // with the robot's closing home still moving: that turn ends at the trial's end,
  // 250.8 s, not at the last logged event, 250.73 s.)
  for (const auto& trial : experiment.trials) {
    const auto row = std::find_if(report.results.trials.begin(), report.results.trials.end(),
                                  [&](const core::TrialResultRow& r) { return r.trialId == *trial.trialId; });
    ASSERT_NE(row, report.results.trials.end());
    for (int b = 0; b < core::kBehaviourCount; ++b) {
      EXPECT_EQ(row->behaviours[b].learned, trial.outcomes[b].learned) << "trial " << row->trialId << " " << b;
      EXPECT_EQ(row->behaviours[b].learningTime_s, trial.outcomes[b].learningTime_s) << "trial " << row->trialId;
    }
  }

  // The experiment's trials in its own order (condition-major, trial index) as
  // the rows, numbered so: the results' permutation p equals the experiment's.
  std::vector<core::TrialResultRow> inTrialOrder;
  for (const auto& trial : experiment.trials) {
    core::TrialResultRow row;
    row.trialId = static_cast<int64_t>(inTrialOrder.size()) + 1;
    row.condition = trial.condition;
    for (int b = 0; b < core::kBehaviourCount; ++b)
      row.behaviours[b] = {trial.outcomes[b].learned, trial.outcomes[b].learningTime_s, trial.outcomes[b].robotTurns,
                           trial.outcomes[b].answeredTurns, trial.outcomes[b].longestRun};
    inTrialOrder.push_back(row);
  }
  const core::StudyResults ordered = core::buildStudyResults(inTrialOrder, request.study);
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming})
    for (const auto& s : ordered.summaries[static_cast<size_t>(b)]) {
      if (s.condition == "stm") continue;
      const std::string row =
          pad(std::string(core::ActionRepertoire::behaviourName(b)), 10) + pad(s.condition, 11) +
          (s.permutation ? pad(fmt("%.1f", s.permutation->meanDifference), 14) + fmt("%.3f", s.permutation->pTwoSided)
                         : pad("--", 14) + "--");
      EXPECT_NE(tables.find(row + "\n"), std::string::npos) << row << "\n" << tables;
    }
}

// The command line on the study: the table, the CSV pair and the plots as PNG and PDF.
TEST_F(ResultsStudy, ResultsAndAgreementCommands) {
  const QString eiha = QStringLiteral(EIHA_BINARY_DIR "/app/eiha");
  if (!QFile::exists(eiha)) GTEST_SKIP() << "eiha not built";
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY"}) env.remove(name);
  QProcess process;
  process.setProcessEnvironment(env);
  const QString csv = dir_.filePath("out.csv"), plots = dir_.filePath("plots");
  process.start(eiha, {"results", "--db", QString::fromStdString(path_), "--source", "coder:anna", "--csv", csv,
                       "--plots", plots});
  ASSERT_TRUE(process.waitForFinished(60000));
  const std::string out = process.readAllStandardOutput().toStdString();
  EXPECT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
  EXPECT_NE(out.find("drumming  none        0/5      0%       0.024"), std::string::npos) << out;
  EXPECT_EQ(sessions::CsvTable::read(csv.toStdString()).rows.size(), 6u);
  EXPECT_EQ(sessions::CsvTable::read(dir_.filePath("out-trials.csv").toStdString()).rows.size(), 15u);
  for (const char* name : {"success", "learning-time-peekaboo", "learning-time-drumming"}) {
    QFile png(plots + "/" + name + ".png"), pdf(plots + "/" + name + ".pdf");
    ASSERT_TRUE(png.open(QIODevice::ReadOnly)) << name;
    EXPECT_TRUE(png.read(8).startsWith("\x89PNG")) << name;
    ASSERT_TRUE(pdf.open(QIODevice::ReadOnly)) << name;
    EXPECT_TRUE(pdf.read(5).startsWith("%PDF-")) << name;
  }
  process.start(eiha, {"results", "--db", QString::fromStdString(path_), "--source", "coder"});
  ASSERT_TRUE(process.waitForFinished(20000));
  EXPECT_NE(process.exitCode(), 0);
  EXPECT_NE(process.readAllStandardError().toStdString().find("unknown results source 'coder'"), std::string::npos);
  process.start(eiha, {"agreement", "--db", QString::fromStdString(path_), "--trial", "1", "--coders", "anna,ben"});
  ASSERT_TRUE(process.waitForFinished(20000));
  EXPECT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
  // Every event of ben is 200 ms after anna's: all match at 500 ms (P = R = F1 = 1).
  // 6000 cells of 100 ms. Per label, each 1 s human turn covers 10 cells, ben's 8 of
  // them: human (either game, 3 turns) both 24, one only 6 + 6, neither 5964:
  // p_o 0.998, p_e = 0.005^2 + 0.995^2 = 0.99005, kappa 0.00795 / 0.00995 = 0.799.
  // Robot (4 turns of 20 cells, 18 shared) both 72, 8 + 8, neither 5912: p_o 5984/6000,
  // p_e = (80/6000)^2 + (5920/6000)^2 = 0.97369, kappa 0.899. Overall: per game 4 cells
  // apart at the unanswered turn and 6 at each answered one (A robot / B none, A human /
  // B robot, A none / B human): 44 of 6000, p_o 0.99267; p_e from the margins 0.92842.
  const std::string agreementOut = process.readAllStandardOutput().toStdString();
  EXPECT_NE(agreementOut.find("Cohen's kappa overall 0.898 (100 ms grid), observed agreement 0.9927, chance 0.9284"),
            std::string::npos)
      << agreementOut;
  for (const char* row : {"human drumming turn       0.799      3    3    3        1.000      1.000   1.000",
                          "human peek-a-boo turn     0.799      3    3    3        1.000      1.000   1.000",
                          "robot drumming turn       0.899      4    4    4        1.000      1.000   1.000",
                          "robot peek-a-boo turn     0.899      4    4    4        1.000      1.000   1.000",
                          "(all)                     0.898      14   14   14       1.000      1.000   1.000"})
    EXPECT_NE(agreementOut.find(row), std::string::npos) << row << "\n" << agreementOut;
  // A coding against itself is refused, as the window does.
  for (const char* same : {"anna,anna", "proposed,proposed"}) {
    process.start(eiha, {"agreement", "--db", QString::fromStdString(path_), "--trial", "1", "--coders", same});
    ASSERT_TRUE(process.waitForFinished(20000));
    EXPECT_NE(process.exitCode(), 0) << same;
    const std::string err = process.readAllStandardError().toStdString();
    EXPECT_NE(err.find(std::string("--coders '") + same + "': the same coding twice"), std::string::npos) << err;
  }
}

}  // namespace

// A sweep's conditions are long ("KEY=VALUE"): the condition column widens to the
// longest name, so every row's next column starts where its header does.
TEST(ResultsTables, TheConditionColumnFitsTheLongestName) {
  auto row = [](int64_t id, const char* condition) {
    core::TrialResultRow r;
    r.trialId = id;
    r.condition = condition;
    return r;
  };
  app::StudyReport report;
  report.databasePath = "study.sqlite";
  core::StudyOptions options;
  options.reference = "stm.mem_length_s=1";
  report.results = core::buildStudyResults({row(1, "stm.mem_length_s=1"), row(2, "stm.mem_length_s=12.5")}, options);
  const std::string text = app::formatStudyReport(report);
  // The longest name has 21 characters: the column is 23 wide, after the 10 of "behaviour ".
  const std::string header = "behaviour condition              learned  ";
  EXPECT_NE(text.find(header), std::string::npos) << text;
  EXPECT_NE(text.find("peekaboo  stm.mem_length_s=12.5  0/1      "), std::string::npos) << text;
  EXPECT_NE(text.find("peekaboo  stm.mem_length_s=1     0/1      "), std::string::npos) << text;
}

// Observed and chance agreement never read as a perfect 1 unless they are.
TEST(ResultsTables, AgreementSharesAreNotRoundedUpToOne) {
  EXPECT_EQ(app::formatShare(0.82), "0.8200");
  EXPECT_EQ(app::formatShare(0.99967), "0.9997");
  EXPECT_EQ(app::formatShare(0.99996), "0.99996");
  EXPECT_EQ(app::formatShare(5999.0 / 6000.0), "0.9998");
  EXPECT_EQ(app::formatShare(1.0 - 1e-12), "0.999999999");
  EXPECT_EQ(app::formatShare(1.0), "1.0000");
  EXPECT_EQ(app::formatShare(0.0), "0.0000");
}
