// eiha submit --slurm and eiha status against a real single-node Slurm started
// by the test: the shards of an experiment or a sweep run as an array, the merge
// job after them, and the merged database equals the run whole on this machine.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <chrono>
#include <regex>
#include <thread>

#include "tests/app/support_cluster.h"
#include "tests/app/support_local_slurm.h"

using namespace eiha::testing;

namespace {

int countOf(const std::string& text, const std::string& word) {
  int n = 0;
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

/// The array and merge job ids in `eiha submit`'s output (the merge must wait for the array).
std::pair<std::string, std::string> submittedIds(const std::string& out, int tasks) {
  std::smatch ids;
  const std::regex lines("job array (\\d+) \\(" + std::to_string(tasks) +
                         R"( tasks\)\nmerge: job (\d+) \(afterok:(\d+)\))");
  if (!std::regex_search(out, ids, lines)) return {};
  EXPECT_EQ(ids[1], ids[3]) << "the merge waits for the array";
  return {ids[1], ids[2]};
}

/// `eiha status --dir jobs` every second until the merge job completed or something failed (5 min at most);
/// its last output, each line after a newline.
std::string statusWhenMerged(const QString& jobs, const std::string& mergeId) {
  std::string status;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (std::chrono::steady_clock::now() < deadline) {
    const EihaRun run = runEiha({"status", "--dir", jobs});
    EXPECT_EQ(run.exitCode, 0) << run.err;
    status = "\n" + run.out;
    if (status.find("\n" + mergeId + " COMPLETED") != std::string::npos || status.find("FAILED") != std::string::npos)
      break;
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  return status;
}

/// One line per array task and one for the merge, all completed with exit 0.
void expectAllCompleted(const std::string& status, const std::string& arrayId, const std::string& mergeId) {
  for (const char* task : {"_1 COMPLETED exit 0:0", "_2 COMPLETED exit 0:0", "_3 COMPLETED exit 0:0"})
    EXPECT_NE(status.find("\n" + arrayId + task), std::string::npos) << status;
  EXPECT_NE(status.find("\n" + mergeId + " COMPLETED exit 0:0"), std::string::npos) << status;
  EXPECT_EQ(countOf(status, "COMPLETED"), 4) << status;
}

/// A single-node Slurm of its own for each test, and a folder; skips the test naming what is missing.
class ClusterSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!QFile::exists(eihaBinary())) GTEST_SKIP() << "eiha not built";
    if (const auto missing = LocalSlurm::missingCapability()) GTEST_SKIP() << "missing: " << *missing;
    ASSERT_EQ(slurm_.start(), "");
    ASSERT_TRUE(dir_.isValid());
  }
  LocalSlurm slurm_;
  QTemporaryDir dir_;
};

}  // namespace

TEST_F(ClusterSlurm, SubmittedExperimentRunsAsAnArrayAndMergesIntoTheWholeRun) {
  const QStringList experiment = {"experiment", "--trials", "2", "--minutes", "0.5", "--seed", "3"};
  const QString whole = dir_.filePath("whole.sqlite"), merged = dir_.filePath("merged.sqlite");
  const QString jobs = dir_.filePath("jobs");
  const EihaRun local = runEiha(experiment + QStringList{"--db", whole});
  ASSERT_EQ(local.exitCode, 0) << local.err;

  const EihaRun submit =
      runEiha(QStringList{"submit", "--slurm", "--shards", "3", "--array-limit", "2", "--dir", jobs, "--"} +
              experiment + QStringList{"--db", merged});
  ASSERT_EQ(submit.exitCode, 0) << submit.err;
  const auto [arrayId, mergeId] = submittedIds(submit.out, 3);
  ASSERT_FALSE(arrayId.empty()) << submit.out;
  expectAllCompleted(statusWhenMerged(jobs, mergeId), arrayId, mergeId);

  const std::vector<std::string> expected = trialDumps(whole.toStdString()), got = trialDumps(merged.toStdString());
  ASSERT_EQ(expected.size(), 6u);
  ASSERT_EQ(got.size(), 6u);
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "trial " << i + 1;
  for (int i = 1; i <= 3; ++i)
    EXPECT_EQ(trialDumps(dir_.filePath(QStringLiteral("jobs/shard-%1.sqlite").arg(i)).toStdString()).size(), 2u);
}

// 2 values x 2 trials x 1.5 min as 3 shards (parts of 1, 1 and 2 trials).
TEST_F(ClusterSlurm, SubmittedSweepRunsAsAnArrayAndPrintsTheWholeSweep) {
  const QStringList sweep = {"sweep",     "--parameter", "stm.mem_length_s", "--values", "1,2.5", "--trials", "2",
                             "--minutes", "1.5",         "--seed",           "5"};
  const QString whole = dir_.filePath("whole.sqlite"), merged = dir_.filePath("merged.sqlite");
  const QString jobs = dir_.filePath("jobs");
  const EihaRun local = runEiha(sweep + QStringList{"--db", whole, "--csv", dir_.filePath("whole.csv")});
  ASSERT_EQ(local.exitCode, 0) << local.err;

  const EihaRun submit =
      runEiha(QStringList{"submit", "--slurm", "--shards", "3", "--array-limit", "2", "--dir", jobs, "--"} + sweep +
              QStringList{"--db", merged, "--csv", dir_.filePath("merged.csv")});
  ASSERT_EQ(submit.exitCode, 0) << submit.err;
  const auto [arrayId, mergeId] = submittedIds(submit.out, 3);
  ASSERT_FALSE(arrayId.empty()) << submit.out;
  expectAllCompleted(statusWhenMerged(jobs, mergeId), arrayId, mergeId);

  const std::vector<std::string> expected = trialDumps(whole.toStdString()), got = trialDumps(merged.toStdString());
  ASSERT_EQ(expected.size(), 4u);
  ASSERT_EQ(got.size(), 4u);
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "trial " << i + 1;
  const size_t sizes[] = {1, 1, 2};
  for (int i = 1; i <= 3; ++i)
    EXPECT_EQ(trialDumps(dir_.filePath(QStringLiteral("jobs/shard-%1.sqlite").arg(i)).toStdString()).size(),
              sizes[i - 1]);

  // The merge job printed the sweep's table from the merged database and wrote its CSV.
  QFile log(dir_.filePath("jobs/merge.log")), wholeCsv(dir_.filePath("whole.csv")),
      mergedCsv(dir_.filePath("merged.csv"));
  ASSERT_TRUE(log.open(QIODevice::ReadOnly));
  EXPECT_NE(log.readAll().toStdString().find(local.out), std::string::npos) << "the table of the whole run";
  ASSERT_TRUE(wholeCsv.open(QIODevice::ReadOnly));
  ASSERT_TRUE(mergedCsv.open(QIODevice::ReadOnly));
  EXPECT_EQ(mergedCsv.readAll(), wholeCsv.readAll());
  const EihaRun fromMerged = runEiha({"sweep", "--from-db", merged});
  ASSERT_EQ(fromMerged.exitCode, 0) << fromMerged.err;
  EXPECT_EQ(fromMerged.out, local.out);
}

TEST(ClusterSubmit, RefusesACommandWithoutDbOrThatCannotBeSharded) {
  if (!QFile::exists(eihaBinary())) GTEST_SKIP() << "eiha not built";
  const EihaRun run = runEiha({"submit", "--slurm", "--", "experiment", "--trials", "1"});
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find("the experiment needs --db OUT.sqlite"), std::string::npos) << run.err;
  const EihaRun sweep = runEiha({"submit", "--slurm", "--", "sweep", "--parameter", "stm.mem_length_s"});
  EXPECT_EQ(sweep.exitCode, 1);
  EXPECT_NE(sweep.err.find("the sweep needs --db OUT.sqlite"), std::string::npos) << sweep.err;
  const EihaRun other = runEiha({"submit", "--slurm", "--", "run", "--db", "x.sqlite"});
  EXPECT_EQ(other.exitCode, 1);
  EXPECT_NE(other.err.find("only `eiha experiment` and `eiha sweep` can be submitted"), std::string::npos) << other.err;
}

// The jobs may start in another folder: the scripts name every path of the command
// line absolutely. PATH is an empty folder, so sbatch is not found (nothing is
// submitted anywhere) after the scripts are written.
TEST(ClusterSubmit, ScriptsNameEveryPathAbsolutely) {
  if (!QFile::exists(eihaBinary())) GTEST_SKIP() << "eiha not built";
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QByteArray saved = qgetenv("PATH");
  qputenv("PATH", dir.path().toUtf8());
  const EihaRun run = runEiha({"submit", "--slurm", "--shards", "2", "--dir", dir.filePath("jobs"), "--", "sweep",
                               "--parameter", "stm.mem_length_s", "--values", "1", "--base", "rel/base.json", "--db",
                               "rel/out.sqlite", "--csv=rel/t.csv"});
  qputenv("PATH", saved);
  EXPECT_EQ(run.exitCode, 1) << run.out;
  EXPECT_NE(run.err.find("sbatch could not be started"), std::string::npos) << run.err;

  auto textOf = [](const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll().toStdString() : std::string();
  };
  const std::string here = QDir::currentPath().toStdString();
  const std::string shards = textOf(dir.filePath("jobs/shards.sbatch")),
                    merge = textOf(dir.filePath("jobs/merge.sbatch"));
  EXPECT_NE(shards.find("'--base' '" + here + "/rel/base.json'"), std::string::npos) << shards;
  EXPECT_EQ(shards.find("--csv"), std::string::npos) << "the merge job writes the CSV\n" << shards;
  EXPECT_NE(merge.find(" merge '" + here + "/rel/out.sqlite' "), std::string::npos) << merge;
  EXPECT_NE(merge.find(" sweep --from-db '" + here + "/rel/out.sqlite' --parameter 'stm.mem_length_s' --csv '" + here +
                       "/rel/t.csv'\n"),
            std::string::npos)
      << merge;
}
