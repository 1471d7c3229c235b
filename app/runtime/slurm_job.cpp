#include "app/runtime/slurm_job.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QStringList>
#include <fstream>
#include <optional>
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

/// The value of option `name` (`--name VALUE` or `--name=VALUE`) in the arguments, if there.
std::optional<std::string> optionValue(const std::vector<std::string>& args, const std::string& name) {
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == name && i + 1 < args.size()) return args[i + 1];
    if (args[i].rfind(name + "=", 0) == 0) return args[i].substr(name.size() + 1);
  }
  return std::nullopt;
}

/// The arguments without the given options and their values.
std::vector<std::string> without(const std::vector<std::string>& args, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (size_t i = 0; i < args.size(); ++i) {
    bool dropped = false;
    for (const std::string& name : names) {
      if (args[i] == name) {
        ++i;
        dropped = true;
      } else if (args[i].rfind(name + "=", 0) == 0) {
        dropped = true;
      }
      if (dropped) break;
    }
    if (!dropped) out.push_back(args[i]);
  }
  return out;
}

bool isSweep(const SlurmSubmission& s) { return !s.experimentArgs.empty() && s.experimentArgs.front() == "sweep"; }

/// What a shard does not get: its own --db, and the table files (the merge job
/// writes those for the whole run); an experiment's --diagnostics go per shard.
std::vector<std::string> shardArgs(const SlurmSubmission& s) {
  return without(s.experimentArgs, isSweep(s) ? std::vector<std::string>{"--db", "--csv", "--png"}
                                              : std::vector<std::string>{"--db", "--csv", "--diagnostics"});
}

/// An experiment's reference condition as `eiha results` names it: the first of
/// --conditions when it is a preset name (a JSON file's trials are named by the file).
std::optional<std::string> referenceConditionOf(const std::vector<std::string>& args) {
  const auto conditions = optionValue(args, "--conditions");
  if (!conditions) return std::nullopt;
  const std::string first = conditions->substr(0, conditions->find(','));
  if (first.empty() || first.find('/') != std::string::npos || first.find(".json") != std::string::npos)
    return std::nullopt;
  return first;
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
  if (const auto db = optionValue(args, "--db")) return *db;
  const std::string command = args.empty() ? std::string("experiment") : args.front();
  throw std::runtime_error("the " + command + " needs --db OUT.sqlite: the shards are merged into it");
}

std::string shardArrayScript(const SlurmSubmission& s) {
  std::string script = header("eiha-shards", s.directory + "/shard-%a.log");
  script += "#SBATCH --array=1-" + std::to_string(s.shards) +
            (s.arrayLimit > 0 ? "%" + std::to_string(s.arrayLimit) : std::string()) + "\n";
  script += "set -euo pipefail\nexec " + quoted(s.eiha);
  for (const std::string& a : shardArgs(s)) script += " " + quoted(a);
  if (!isSweep(s))
    if (const auto diagnostics = optionValue(s.experimentArgs, "--diagnostics"))
      script += " --diagnostics " + quoted(*diagnostics + "/shard-") + "\"${SLURM_ARRAY_TASK_ID}\"";
  script += " --shard \"${SLURM_ARRAY_TASK_ID}/" + std::to_string(s.shards) + "\" --db " +
            quoted(s.directory + "/shard-") + "\"${SLURM_ARRAY_TASK_ID}\".sqlite\n";
  return script;
}

std::string mergeScript(const SlurmSubmission& s) {
  const std::string merged = mergedDatabaseOf(s.experimentArgs);
  std::string script = header("eiha-merge", s.directory + "/merge.log") + "set -euo pipefail\n" +
                       quoted(s.eiha) + " merge " + quoted(merged);
  for (int i = 1; i <= s.shards; ++i) script += " " + quoted(shardPath(s, std::to_string(i)));
  script += "\n";
  if (isSweep(s)) {
    script += "exec " + quoted(s.eiha) + " sweep --from-db " + quoted(merged);
    for (const char* name : {"--parameter", "--csv", "--png"})
      if (const auto value = optionValue(s.experimentArgs, name))
        script += std::string(" ") + name + " " + quoted(*value);
    script += "\n";
  } else {
    // The experiment's tables, from the merged study (what `eiha experiment` prints unsharded).
    script += "exec " + quoted(s.eiha) + " results --db " + quoted(merged);
    if (const auto reference = referenceConditionOf(s.experimentArgs)) script += " --reference " + quoted(*reference);
    if (const auto csv = optionValue(s.experimentArgs, "--csv")) script += " --csv " + quoted(*csv);
    script += "\n";
  }
  return script;
}

SubmittedJobs submitToSlurm(const SlurmSubmission& s) {
  if (s.experimentArgs.empty() || (s.experimentArgs.front() != "experiment" && !isSweep(s)))
    throw std::runtime_error(
        "only `eiha experiment` and `eiha sweep` can be submitted (their shards are merged "
        "through --db), not `" +
        (s.experimentArgs.empty() ? std::string() : s.experimentArgs.front()) + "`");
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
