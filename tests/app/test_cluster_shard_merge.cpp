// An experiment run whole vs in shards merged with `eiha merge`: the same trials,
// row for row, and the same `eiha results` tables.
#include <gtest/gtest.h>

#include <QFile>
#include <QTemporaryDir>

#include "app/runtime/trial_shard.h"
#include "tests/app/support_cluster.h"

using namespace eiha::testing;
using eiha::app::TrialShard;

// 7 trials in 3 parts: [7*0/3, 7*1/3) = [0, 2), [2, 4), [4, 7), worked out by hand.
TEST(TrialShard, PartsAreContiguousDisjointAndCoverTheList) {
  const TrialShard a = TrialShard::parse("1/3"), b = TrialShard::parse("2/3"), c = TrialShard::parse("3/3");
  EXPECT_EQ(a.begin(7), 0u);
  EXPECT_EQ(a.end(7), 2u);
  EXPECT_EQ(b.begin(7), 2u);
  EXPECT_EQ(b.end(7), 4u);
  EXPECT_EQ(c.begin(7), 4u);
  EXPECT_EQ(c.end(7), 7u);
  EXPECT_EQ(c.text(), "3/3");
  EXPECT_TRUE(TrialShard{}.whole());
  // More parts than trials: some parts are empty, none overlaps.
  EXPECT_EQ(TrialShard::parse("1/4").end(2), 0u);
  EXPECT_EQ(TrialShard::parse("2/4").begin(2), 0u);
  EXPECT_EQ(TrialShard::parse("2/4").end(2), 1u);
}

TEST(TrialShard, BadTextIsRefusedWithTheText) {
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "1/3x", "-1/3", ""}) {
    try {
      TrialShard::parse(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }
}

// 3 conditions x 2 trials x 0.5 min: whole into all.sqlite, as 3 shards into
// s1..s3, merged twice into merged.sqlite.
TEST(ClusterShardMerge, ShardsMergedEqualTheWholeRunTrialByTrial) {
  if (!QFile::exists(eihaBinary())) GTEST_SKIP() << "eiha not built";
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QStringList experiment = {"experiment", "--trials", "2", "--minutes", "0.5", "--seed", "7"};
  const std::string all = dir.filePath("all.sqlite").toStdString();
  EihaRun whole = runEiha(experiment + QStringList{"--db", QString::fromStdString(all)});
  ASSERT_EQ(whole.exitCode, 0) << whole.err;

  QStringList mergeArgs = {"merge", dir.filePath("merged.sqlite")};
  for (int i = 1; i <= 3; ++i) {
    const QString shard = dir.filePath(QStringLiteral("s%1.sqlite").arg(i));
    const EihaRun run = runEiha(experiment + QStringList{"--shard", QStringLiteral("%1/3").arg(i), "--db", shard});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(trialDumps(shard.toStdString()).size(), 2u) << "6 trials in 3 parts of 2";
    mergeArgs << shard;
  }
  const EihaRun merge = runEiha(mergeArgs);
  ASSERT_EQ(merge.exitCode, 0) << merge.err;
  EXPECT_NE(merge.out.find(": 6 trials copied, 0 already there"), std::string::npos) << merge.out;

  const std::string merged = dir.filePath("merged.sqlite").toStdString();
  const std::vector<std::string> expected = trialDumps(all), got = trialDumps(merged);
  ASSERT_EQ(expected.size(), 6u);
  ASSERT_EQ(got.size(), 6u);
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(got[i], expected[i]) << "trial " << i + 1;
    EXPECT_NE(expected[i].find("frame\n0|0|"), std::string::npos) << "trial " << i + 1 << " has frames from step 0";
  }

  const EihaRun again = runEiha(mergeArgs);
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.out.find(": 0 trials copied, 6 already there"), std::string::npos) << again.out;
  EXPECT_EQ(trialDumps(merged).size(), 6u);

  const EihaRun resultsWhole = runEiha({"results", "--db", QString::fromStdString(all)});
  const EihaRun resultsMerged = runEiha({"results", "--db", QString::fromStdString(merged)});
  ASSERT_EQ(resultsWhole.exitCode, 0) << resultsWhole.err;
  ASSERT_EQ(resultsMerged.exitCode, 0) << resultsMerged.err;
  EXPECT_NE(resultsWhole.out.find("6 trials analysed, 0 excluded"), std::string::npos) << resultsWhole.out;
  EXPECT_EQ(withoutFirstLine(resultsMerged.out), withoutFirstLine(resultsWhole.out));
}

TEST(ClusterShardMerge, MergeRefusesItsOwnOutputAndAMissingInput) {
  if (!QFile::exists(eihaBinary())) GTEST_SKIP() << "eiha not built";
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString out = dir.filePath("out.sqlite");
  const EihaRun missing = runEiha({"merge", out, dir.filePath("nope.sqlite")});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("nope.sqlite: no such file"), std::string::npos) << missing.err;
  const EihaRun self = runEiha({"merge", out, out});
  EXPECT_EQ(self.exitCode, 1);
  EXPECT_NE(self.err.find("is the output database itself"), std::string::npos) << self.err;
}
