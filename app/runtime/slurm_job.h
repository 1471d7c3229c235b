#pragma once

#include <string>
#include <vector>

namespace eiha::app {

/// An experiment or sweep submitted to Slurm: a job array of one `eiha
/// experiment|sweep ... --shard I/N` per task, each into its own database, and a
/// merge job that runs once every task has succeeded (afterok) and merges the
/// shards into the command's --db. A sweep's merge job then prints the sweep's
/// tables from the merged database (`eiha sweep --from-db OUT`, with the sweep's
/// --csv and --png, which the shards do not get).
struct SlurmSubmission {
  std::string eiha;                       ///< absolute path of the eiha binary the jobs run
  std::vector<std::string> experimentArgs;  ///< after `eiha`: "experiment" or "sweep", its options, --db OUT
  int shards = 4;                         ///< array tasks
  int arrayLimit = 0;                     ///< at most this many tasks at once (0 = no limit)
  std::string directory;                  ///< job scripts, shard databases, logs and jobs.txt go here
  std::vector<std::string> sbatchOptions;  ///< passed to both sbatch calls (e.g. --partition=short)
};

/// The job ids sbatch gave.
struct SubmittedJobs {
  std::string arrayJob;
  std::string mergeJob;
};

/// The shard job array script (bash, #SBATCH lines, one shard per task).
std::string shardArrayScript(const SlurmSubmission& submission);
/// The merge job script.
std::string mergeScript(const SlurmSubmission& submission);
/// The --db value of the experiment or sweep arguments; throws std::runtime_error when there is none.
std::string mergedDatabaseOf(const std::vector<std::string>& experimentArgs);

/// Writes both scripts into the directory, submits them with sbatch (the merge
/// with --dependency=afterok:<array>) and records the ids in `<directory>/jobs.txt`.
/// Throws std::runtime_error with sbatch's message when a submission fails.
SubmittedJobs submitToSlurm(const SlurmSubmission& submission);

/// The state of each job of jobs.txt in `directory` (or of the given ids), one
/// line per job or array task ("<id> <STATE>"), from squeue for jobs still
/// queued or running and scontrol (or sacct) for finished ones.
std::string slurmStatus(const std::vector<std::string>& jobIds);
/// The ids recorded in `<directory>/jobs.txt`; throws std::runtime_error naming the file when missing.
std::vector<std::string> recordedJobs(const std::string& directory);

}  // namespace eiha::app
