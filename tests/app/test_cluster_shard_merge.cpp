// An experiment or a sweep run whole vs in shards merged with `eiha merge`: the
// same trials, row for row, and the same `eiha results` / `eiha sweep` tables;
// the Slurm scripts of a sweep.
#include <gtest/gtest.h>

#include <QFile>
#include <QTemporaryDir>

#include "app/runtime/slurm_job.h"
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

// 2 values x 2 trials x 1.5 min: `eiha sweep --db` whole, and as 3 shards merged,
// printed with `eiha sweep --from-db`.
TEST(ClusterShardMerge, SweepShardsMergedPrintTheWholeSweepTrialByTrial) {
  if (!QFile::exists(eihaBinary())) GTEST_SKIP() << "eiha not built";
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QStringList sweep = {"sweep",     "--parameter", "stm.mem_length_s", "--values", "1,2.5", "--trials", "2",
                             "--minutes", "1.5",         "--seed",           "7"};
  const QString all = dir.filePath("all.sqlite"), merged = dir.filePath("merged.sqlite");
  const EihaRun whole = runEiha(sweep + QStringList{"--db", all, "--csv", dir.filePath("all.csv")});
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  EXPECT_EQ(whole.out.rfind("Sweep of stm.mem_length_s (base stm): 2 trials per value, 1.5 min, seed 7\n", 0), 0u)
      << whole.out;

  QStringList mergeArgs = {"merge", merged};
  for (int i = 1; i <= 3; ++i) {
    const QString shard = dir.filePath(QStringLiteral("s%1.sqlite").arg(i));
    const EihaRun run = runEiha(sweep + QStringList{"--shard", QStringLiteral("%1/3").arg(i), "--db", shard});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(trialDumps(shard.toStdString()).size(), i == 3 ? 2u : 1u) << "4 trials in parts of 1, 1, 2";
    mergeArgs << shard;
  }
  const EihaRun merge = runEiha(mergeArgs);
  ASSERT_EQ(merge.exitCode, 0) << merge.err;

  const std::vector<std::string> expected = trialDumps(all.toStdString()), got = trialDumps(merged.toStdString());
  ASSERT_EQ(expected.size(), 4u);
  ASSERT_EQ(got.size(), 4u);
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "trial " << i + 1;

  const EihaRun fromMerged = runEiha({"sweep", "--from-db", merged, "--csv", dir.filePath("merged.csv")});
  ASSERT_EQ(fromMerged.exitCode, 0) << fromMerged.err;
  EXPECT_EQ(fromMerged.out, whole.out);
  QFile wholeCsv(dir.filePath("all.csv")), mergedCsv(dir.filePath("merged.csv"));
  ASSERT_TRUE(wholeCsv.open(QIODevice::ReadOnly));
  ASSERT_TRUE(mergedCsv.open(QIODevice::ReadOnly));
  EXPECT_EQ(mergedCsv.readAll(), wholeCsv.readAll());

  // eiha results groups the trials by value (condition KEY=VALUE) the same way.
  const QStringList reference = {"--reference", "stm.mem_length_s=1"};
  const EihaRun resultsWhole = runEiha(QStringList{"results", "--db", all} + reference);
  const EihaRun resultsMerged = runEiha(QStringList{"results", "--db", merged} + reference);
  ASSERT_EQ(resultsWhole.exitCode, 0) << resultsWhole.err;
  ASSERT_EQ(resultsMerged.exitCode, 0) << resultsMerged.err;
  EXPECT_NE(resultsWhole.out.find("stm.mem_length_s=2.5"), std::string::npos) << resultsWhole.out;
  EXPECT_EQ(withoutFirstLine(resultsMerged.out), withoutFirstLine(resultsWhole.out));

  const EihaRun mixed = runEiha({"sweep", "--from-db", merged, "--values", "1"});
  EXPECT_EQ(mixed.exitCode, 1);
  EXPECT_NE(mixed.err.find("--values does not go with it"), std::string::npos) << mixed.err;
}

// The scripts `eiha submit --slurm -- sweep ...` writes, worked out by hand: the
// shards get neither the merged --db nor the table files; the merge job prints
// the sweep from the merged database into them.
TEST(ClusterShardMerge, SweepSubmissionShardsTheSweepAndPrintsItAfterTheMerge) {
  eiha::app::SlurmSubmission s;
  s.eiha = "/opt/eiha";
  s.experimentArgs = {"sweep", "--parameter",   "stm.mem_length_s", "--values", "1,2.5",
                      "--db",  "/d/out.sqlite", "--csv=/d/t.csv",   "--png",    "/d/t.png"};
  s.shards = 3;
  s.arrayLimit = 2;
  s.directory = "/d/jobs";
  EXPECT_EQ(eiha::app::shardArrayScript(s),
            "#!/bin/bash\n#SBATCH --job-name=eiha-shards\n#SBATCH --output=/d/jobs/shard-%a.log\n"
            "#SBATCH --array=1-3%2\nset -euo pipefail\n"
            "exec '/opt/eiha' 'sweep' '--parameter' 'stm.mem_length_s' '--values' '1,2.5'"
            " --shard \"${SLURM_ARRAY_TASK_ID}/3\" --db '/d/jobs/shard-'\"${SLURM_ARRAY_TASK_ID}\".sqlite\n");
  EXPECT_EQ(eiha::app::mergeScript(s),
            "#!/bin/bash\n#SBATCH --job-name=eiha-merge\n#SBATCH --output=/d/jobs/merge.log\nset -euo pipefail\n"
            "'/opt/eiha' merge '/d/out.sqlite' '/d/jobs/shard-1.sqlite' '/d/jobs/shard-2.sqlite' "
            "'/d/jobs/shard-3.sqlite'\n"
            "exec '/opt/eiha' sweep --from-db '/d/out.sqlite' --parameter 'stm.mem_length_s' --csv '/d/t.csv' "
            "--png '/d/t.png'\n");
  s.experimentArgs = {"sweep", "--parameter", "stm.mem_length_s", "--values", "1"};
  try {
    eiha::app::mergedDatabaseOf(s.experimentArgs);
    ADD_FAILURE() << "a sweep without --db accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "the sweep needs --db OUT.sqlite: the shards are merged into it");
  }
}

// The scripts of `eiha submit --slurm -- experiment ...`, worked out by hand: no
// two shards write the same file (the CSV goes to the merge job, the diagnostics
// to a folder per shard), and the merge job prints the whole run's tables from
// the merged study against the experiment's reference condition.
TEST(ClusterShardMerge, ExperimentSubmissionGivesEachShardItsOwnFilesAndTheMergeTheTables) {
  eiha::app::SlurmSubmission s;
  s.eiha = "/opt/eiha";
  s.experimentArgs = {"experiment", "--conditions", "none,stm", "--trials", "5", "--db", "/d/out.sqlite",
                      "--csv",      "/d/t.csv",     "--diagnostics=/d/diag"};
  s.shards = 2;
  s.directory = "/d/jobs";
  EXPECT_EQ(eiha::app::shardArrayScript(s),
            "#!/bin/bash\n#SBATCH --job-name=eiha-shards\n#SBATCH --output=/d/jobs/shard-%a.log\n"
            "#SBATCH --array=1-2\nset -euo pipefail\n"
            "exec '/opt/eiha' 'experiment' '--conditions' 'none,stm' '--trials' '5'"
            " --diagnostics '/d/diag/shard-'\"${SLURM_ARRAY_TASK_ID}\""
            " --shard \"${SLURM_ARRAY_TASK_ID}/2\" --db '/d/jobs/shard-'\"${SLURM_ARRAY_TASK_ID}\".sqlite\n");
  EXPECT_EQ(eiha::app::mergeScript(s),
            "#!/bin/bash\n#SBATCH --job-name=eiha-merge\n#SBATCH --output=/d/jobs/merge.log\nset -euo pipefail\n"
            "'/opt/eiha' merge '/d/out.sqlite' '/d/jobs/shard-1.sqlite' '/d/jobs/shard-2.sqlite'\n"
            "exec '/opt/eiha' results --db '/d/out.sqlite' --reference 'none' --csv '/d/t.csv'\n");
}
