// eiha submit --slurm and eiha status against a real single-node Slurm started
// by the test: the shards run as an array, the merge job after them, and the
// merged database equals the experiment run whole on this machine.
#include <gtest/gtest.h>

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

}  // namespace

TEST(ClusterSlurm, SubmittedExperimentRunsAsAnArrayAndMergesIntoTheWholeRun) {
  if (!QFile::exists(eihaBinary())) GTEST_SKIP() << "eiha not built";
  if (const auto missing = LocalSlurm::missingCapability()) GTEST_SKIP() << "missing: " << *missing;
  LocalSlurm slurm;
  const std::string failure = slurm.start();
  ASSERT_EQ(failure, "");

  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QStringList experiment = {"experiment", "--trials", "2", "--minutes", "0.5", "--seed", "3"};
  const QString whole = dir.filePath("whole.sqlite"), merged = dir.filePath("merged.sqlite");
  const QString jobs = dir.filePath("jobs");
  const EihaRun local = runEiha(experiment + QStringList{"--db", whole});
  ASSERT_EQ(local.exitCode, 0) << local.err;

  const EihaRun submit = runEiha(QStringList{"submit", "--slurm", "--shards", "3", "--array-limit", "2", "--dir", jobs,
                                             "--"} +
                                 experiment + QStringList{"--db", merged});
  ASSERT_EQ(submit.exitCode, 0) << submit.err;
  std::smatch ids;
  ASSERT_TRUE(std::regex_search(submit.out, ids, std::regex(R"(job array (\d+) \(3 tasks\)\nmerge: job (\d+) \(afterok:(\d+)\))")))
      << submit.out;
  EXPECT_EQ(ids[1], ids[3]) << "the merge waits for the array";
  const std::string arrayId = ids[1], mergeId = ids[2];

  std::string status;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (std::chrono::steady_clock::now() < deadline) {
    const EihaRun run = runEiha({"status", "--dir", jobs});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    status = "\n" + run.out;  // every line starts after a newline
    if (status.find("\n" + mergeId + " COMPLETED") != std::string::npos || status.find("FAILED") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  // One line per array task and one for the merge, all completed with exit 0.
  for (const char* task : {"_1 COMPLETED exit 0:0", "_2 COMPLETED exit 0:0", "_3 COMPLETED exit 0:0"})
    EXPECT_NE(status.find("\n" + arrayId + task), std::string::npos) << status;
  EXPECT_NE(status.find("\n" + mergeId + " COMPLETED exit 0:0"), std::string::npos) << status;
  EXPECT_EQ(countOf(status, "COMPLETED"), 4) << status;

  const std::vector<std::string> expected = trialDumps(whole.toStdString()), got = trialDumps(merged.toStdString());
  ASSERT_EQ(expected.size(), 6u);
  ASSERT_EQ(got.size(), 6u);
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "trial " << i + 1;
  for (int i = 1; i <= 3; ++i)
    EXPECT_EQ(trialDumps(dir.filePath(QStringLiteral("jobs/shard-%1.sqlite").arg(i)).toStdString()).size(), 2u);
}

TEST(ClusterSlurm, SubmitRefusesAnExperimentWithoutDb) {
  if (!QFile::exists(eihaBinary())) GTEST_SKIP() << "eiha not built";
  const EihaRun run = runEiha({"submit", "--slurm", "--", "experiment", "--trials", "1"});
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find("the experiment needs --db OUT.sqlite"), std::string::npos) << run.err;
  const EihaRun sweep = runEiha({"submit", "--slurm", "--", "sweep", "--db", "x.sqlite"});
  EXPECT_EQ(sweep.exitCode, 1);
  EXPECT_NE(sweep.err.find("only `eiha experiment` can be submitted"), std::string::npos) << sweep.err;
}
