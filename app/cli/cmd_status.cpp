// eiha status: the Slurm jobs of an `eiha submit`, from squeue / scontrol / sacct.

#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/cli/run_options.h"
#include "app/runtime/slurm_job.h"

namespace eiha::cli {
namespace {

const char* kUsage = "Usage: eiha status --dir DIR | --jobs ID,ID...";

int statusCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("dir", "the submission's directory (its jobs.txt)").value("jobs", "comma-separated Slurm job ids");
  if (!options.parse(args, kUsage)) return 0;
  std::vector<std::string> ids;
  if (const auto jobs = options.optional("jobs")) ids = splitList(*jobs);
  else if (const auto dir = options.optional("dir")) ids = app::recordedJobs(*dir);
  else throw UsageError(std::string("give --dir or --jobs\n") + kUsage);
  std::cout << app::slurmStatus(ids);
  return 0;
}

const CommandRegistration kRegistration{
    {"status", "the state of the Slurm jobs of an eiha submit (queued, running, completed, failed)", statusCommand}};

}  // namespace
}  // namespace eiha::cli
