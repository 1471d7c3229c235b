#pragma once
// A real single-node Slurm for tests: munged with a generated key, slurmctld
// and slurmd on 127.0.0.1 with a generated slurm.conf (proctrack/linuxproc,
// task/none, no cgroups, no accounting), all in a temporary folder, started by
// start() and stopped by the destructor. SLURM_CONF points at it meanwhile, so
// sbatch, squeue and scontrol (and eiha submit / status) talk to it.

#include <QTemporaryDir>
#include <optional>
#include <string>

namespace eiha::testing {

class LocalSlurm {
 public:
  LocalSlurm() = default;
  ~LocalSlurm();
  LocalSlurm(const LocalSlurm&) = delete;
  LocalSlurm& operator=(const LocalSlurm&) = delete;

  /// The capability that is missing (not root, a program not installed), or
  /// nullopt when everything needed is there. Checked before start().
  static std::optional<std::string> missingCapability();
  /// Starts the daemons and waits until the node is idle; returns "" or what
  /// went wrong (with the end of the daemons' logs).
  std::string start();
  void stop();
  std::string folder() const;

 private:
  void stopDaemon(const std::string& pidFile);
  std::string logs() const;
  QTemporaryDir dir_;
  bool started_ = false;
};

}  // namespace eiha::testing
