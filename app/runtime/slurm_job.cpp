#include "app/runtime/slurm_job.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QStringList>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace eiha::app {
namespace {

/// `text` as one bash word.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string shardPath(const SlurmSubmission& s, const std::string& index) {
  return s.directory + "/shard-" + index + ".sqlite";
}

/// The experiment arguments without --db and its value.
std::vector<std::string> withoutDb(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--db") {
      ++i;
      continue;
    }
    if (args[i].rfind("--db=", 0) == 0) continue;
    out.push_back(args[i]);
  }
  return out;
}

std::string header(const std::string& name, const std::string& log) {
  return "#!/bin/bash\n#SBATCH --job-name=" + name + "\n#SBATCH --output=" + log + "\n";
}

struct ProcessOutput {
  int exitCode = -1;
  std::string out, err;
};

ProcessOutput runProgram(const QString& program, const QStringList& args) {
  QProcess process;
  process.start(program, args);
  ProcessOutput result;
  if (!process.waitForStarted(10000)) {
    result.err = program.toStdString() + " could not be started: " + process.errorString().toStdString();
    return result;
  }
  process.waitForFinished(60000);
  result.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
  result.out = process.readAllStandardOutput().trimmed().toStdString();
  result.err = process.readAllStandardError().trimmed().toStdString();
  return result;
}

std::string sbatch(const SlurmSubmission& s, const std::string& script, const std::vector<std::string>& extra) {
  QStringList args{"--parsable"};
  for (const std::string& o : s.sbatchOptions) args << QString::fromStdString(o);
  for (const std::string& o : extra) args << QString::fromStdString(o);
  args << QString::fromStdString(script);
  const ProcessOutput r = runProgram("sbatch", args);
  if (r.exitCode != 0) throw std::runtime_error("sbatch " + script + " failed: " + (r.err.empty() ? r.out : r.err));
  return r.out.substr(0, r.out.find(';'));  // "id" or "id;cluster"
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream file(path);
  file << text;
  if (!file) throw std::runtime_error("cannot write " + path);
}

}  // namespace

std::string mergedDatabaseOf(const std::vector<std::string>& args) {
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--db" && i + 1 < args.size()) return args[i + 1];
    if (args[i].rfind("--db=", 0) == 0) return args[i].substr(5);
  }
  throw std::runtime_error("the experiment needs --db OUT.sqlite: the shards are merged into it");
}

std::string shardArrayScript(const SlurmSubmission& s) {
  std::string script = header("eiha-shards", s.directory + "/shard-%a.log");
  script += "#SBATCH --array=1-" + std::to_string(s.shards) +
            (s.arrayLimit > 0 ? "%" + std::to_string(s.arrayLimit) : std::string()) + "\n";
  script += "set -euo pipefail\nexec " + quoted(s.eiha);
  for (const std::string& a : withoutDb(s.experimentArgs)) script += " " + quoted(a);
  script += " --shard \"${SLURM_ARRAY_TASK_ID}/" + std::to_string(s.shards) + "\" --db " +
            quoted(s.directory + "/shard-") + "\"${SLURM_ARRAY_TASK_ID}\".sqlite\n";
  return script;
}

std::string mergeScript(const SlurmSubmission& s) {
  std::string script = header("eiha-merge", s.directory + "/merge.log") + "set -euo pipefail\nexec " + quoted(s.eiha) +
                       " merge " + quoted(mergedDatabaseOf(s.experimentArgs));
  for (int i = 1; i <= s.shards; ++i) script += " " + quoted(shardPath(s, std::to_string(i)));
  return script + "\n";
}

SubmittedJobs submitToSlurm(const SlurmSubmission& s) {
  if (s.experimentArgs.empty() || s.experimentArgs.front() != "experiment")
    throw std::runtime_error("only `eiha experiment` can be submitted (its shards are merged through --db)");
  if (s.shards < 1) throw std::runtime_error("--shards must be >= 1");
  if (!QDir().mkpath(QString::fromStdString(s.directory))) throw std::runtime_error("cannot create " + s.directory);
  const std::string arrayPath = s.directory + "/shards.sbatch", mergePath = s.directory + "/merge.sbatch";
  writeFile(arrayPath, shardArrayScript(s));
  writeFile(mergePath, mergeScript(s));
  SubmittedJobs jobs;
  jobs.arrayJob = sbatch(s, arrayPath, {});
  jobs.mergeJob = sbatch(s, mergePath, {"--dependency=afterok:" + jobs.arrayJob});
  writeFile(s.directory + "/jobs.txt", jobs.arrayJob + "\n" + jobs.mergeJob + "\n");
  return jobs;
}

std::vector<std::string> recordedJobs(const std::string& directory) {
  const std::string path = directory + "/jobs.txt";
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read " + path + " (written by eiha submit)");
  std::vector<std::string> ids;
  for (std::string line; std::getline(file, line);)
    if (!line.empty()) ids.push_back(line);
  return ids;
}

std::string slurmStatus(const std::vector<std::string>& jobIds) {
  std::ostringstream out;
  for (const std::string& id : jobIds) {
    const ProcessOutput queued = runProgram("squeue", {"-h", "-r", "-j", QString::fromStdString(id), "-o", "%i %T %R"});
    if (queued.exitCode == 0 && !queued.out.empty()) {
      out << queued.out << "\n";
      continue;
    }
    // Finished: scontrol remembers it for MinJobAge; sacct where accounting is on.
    const ProcessOutput shown = runProgram("scontrol", {"-o", "show", "job", QString::fromStdString(id)});
    if (shown.exitCode == 0 && !shown.out.empty()) {
      std::istringstream lines(shown.out);
      for (std::string line; std::getline(lines, line);) {
        auto field = [&line](const std::string& key) {
          const size_t at = line.find(" " + key + "=");
          if (at == std::string::npos) return std::string();
          const size_t from = at + key.size() + 2;
          return line.substr(from, line.find(' ', from) - from);
        };
        const std::string task = field("ArrayTaskId");
        out << id << (task.empty() ? "" : "_" + task) << " " << field("JobState") << " exit " << field("ExitCode")
            << "\n";
      }
      continue;
    }
    const ProcessOutput accounted =
        runProgram("sacct", {"-n", "-X", "-P", "-j", QString::fromStdString(id), "-o", "JobID,State,ExitCode"});
    if (accounted.exitCode == 0 && !accounted.out.empty()) {
      std::string text = accounted.out;
      for (char& c : text)
        if (c == '|') c = ' ';
      out << text << "\n";
      continue;
    }
    out << id << " UNKNOWN (" << (queued.err.empty() ? shown.err : queued.err) << ")\n";
  }
  return out.str();
}

}  // namespace eiha::app
