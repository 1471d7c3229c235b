// eiha submit: an experiment or a sweep as a Slurm job array (one shard per
// task) plus a merge job that runs when every shard has succeeded.

#include <algorithm>
#include <filesystem>
#include <QFileInfo>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/cli/run_options.h"
#include "app/runtime/slurm_job.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha submit --slurm [--shards 4] [--array-limit K] [--dir DIR] [--sbatch OPTION]...\n"
    "                   -- experiment|sweep [its options] --db OUT.sqlite";

std::string absolute(const std::string& path) { return QFileInfo(QString::fromStdString(path)).absoluteFilePath().toStdString(); }

/// A condition or base that names a parameter file rather than a preset (as loadPreset tells them apart).
bool isParameterFile(const std::string& text) {
  return text.find('/') != std::string::npos || (text.size() > 5 && text.compare(text.size() - 5, 5, ".json") == 0);
}

/// `value` with every comma-separated parameter file made absolute (presets stay as they are).
std::string withAbsoluteFiles(const std::string& value) {
  std::string out;
  for (const std::string& item : splitList(value))
    out += (out.empty() ? "" : ",") + (isParameterFile(item) ? absolute(item) : item);
  return out;
}

/// The jobs may start in another directory: every path the command line names is made absolute
/// (--db, --csv, --png, --diagnostics, and parameter files in --conditions and --base).
void makePathsAbsolute(std::vector<std::string>& args) {
  auto converted = [](const std::string& option, const std::string& value) {
    return option == "--conditions" || option == "--base" ? withAbsoluteFiles(value) : absolute(value);
  };
  for (size_t i = 0; i < args.size(); ++i) {
    for (const std::string option : {"--db", "--csv", "--png", "--diagnostics", "--conditions", "--base"}) {
      if (args[i] == option && i + 1 < args.size()) {
        ++i;
        args[i] = converted(option, args[i]);
        break;
      }
      if (args[i].rfind(option + "=", 0) == 0) {
        args[i] = option + "=" + converted(option, args[i].substr(option.size() + 1));
        break;
      }
    }
  }
}

int submitCommand(const std::vector<std::string>& args) {
  const auto separator = std::find(args.begin(), args.end(), std::string("--"));
  Options options;
  options.flag("slurm", "submit to Slurm with sbatch (the only scheduler so far)")
      .value("shards", "array tasks, each one part of the trial list", "4")
      .value("array-limit", "at most this many tasks running at once (0 = no limit)", "0")
      .value("dir", "job scripts, shard databases and logs (default OUT.sqlite-shards)")
      .value("sbatch", "extra sbatch option for both jobs, e.g. --sbatch=--partition=short (comma-separated)");
  if (!options.parse(std::vector<std::string>(args.begin(), separator), kUsage)) return 0;
  if (!options.has("slurm")) throw UsageError(std::string("--slurm is required\n") + kUsage);
  if (separator == args.end() || separator + 1 == args.end())
    throw UsageError(std::string("give the experiment or sweep after --\n") + kUsage);

  app::SlurmSubmission submission;
  submission.eiha = std::filesystem::read_symlink("/proc/self/exe").string();
  submission.experimentArgs.assign(separator + 1, args.end());
  makePathsAbsolute(submission.experimentArgs);
  const std::string merged = app::mergedDatabaseOf(submission.experimentArgs);
  submission.shards = options.getInt("shards");
  submission.arrayLimit = options.getInt("array-limit");
  if (submission.shards < 1) throw UsageError("--shards must be >= 1");
  if (submission.arrayLimit < 0) throw UsageError("--array-limit must be >= 0");
  submission.directory = absolute(options.optional("dir").value_or(merged + "-shards"));
  if (const auto extra = options.optional("sbatch")) submission.sbatchOptions = splitList(*extra);

  const app::SubmittedJobs jobs = app::submitToSlurm(submission);
  std::cout << "shards: job array " << jobs.arrayJob << " (" << submission.shards << " tasks)\n"
            << "merge: job " << jobs.mergeJob << " (afterok:" << jobs.arrayJob << ") into " << merged << "\n"
            << "follow with: eiha status --dir " << submission.directory << "\n";
  return 0;
}

const CommandRegistration kRegistration{
    {"submit", "run an experiment or a sweep on a Slurm cluster: one shard per array task, then a merge job",
     submitCommand}};

}  // namespace
}  // namespace eiha::cli
