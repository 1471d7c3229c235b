#include "tests/app/support_local_slurm.h"

#include <signal.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <chrono>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "tests/support/loopback_port.h"

namespace eiha::testing {
namespace {

const QStringList kSearchPath = {"/usr/sbin", "/usr/bin", "/usr/local/sbin", "/usr/local/bin"};

QString programPath(const QString& name) {
  const QString onPath = QStandardPaths::findExecutable(name);
  return onPath.isEmpty() ? QStandardPaths::findExecutable(name, kSearchPath) : onPath;
}

/// Runs a program to the end; its exit code and standard output + error.
std::pair<int, std::string> runToEnd(const QString& program, const QStringList& args) {
  QProcess process;
  process.setProcessChannelMode(QProcess::MergedChannels);
  process.start(program, args);
  if (!process.waitForFinished(30000)) return {-1, program.toStdString() + " did not finish"};
  return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
          process.readAll().toStdString()};
}

std::string tail(const std::string& path, size_t bytes = 1500) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  const std::string all = text.str();
  return all.size() > bytes ? all.substr(all.size() - bytes) : all;
}

}  // namespace

LocalSlurm::~LocalSlurm() { stop(); }

std::string LocalSlurm::folder() const { return dir_.path().toStdString(); }

std::optional<std::string> LocalSlurm::missingCapability() {
  if (::geteuid() != 0)
    return "root: slurmd has to run as root to start jobs (this test runs as uid " + std::to_string(::geteuid()) + ")";
  for (const char* program : {"munged", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "sinfo"})
    if (programPath(program).isEmpty())
      return std::string(program) + " (install the Debian packages slurm-wlm and munge)";
  // slurmd 22.05 initialises its cgroup plugin even with proctrack/linuxproc and
  // task/none, and exits when no cgroup filesystem is mounted (e.g. in a bare chroot).
  if (!QFile::exists(QStringLiteral("/sys/fs/cgroup/cgroup.controllers")) &&
      QDir(QStringLiteral("/sys/fs/cgroup")).entryList(QDir::AllEntries | QDir::NoDotAndDotDot).isEmpty())
    return "a cgroup filesystem mounted at /sys/fs/cgroup (slurmd 22.05 will not start without one)";
  return std::nullopt;
}

std::string LocalSlurm::start() {
  if (!dir_.isValid()) return "cannot create a temporary folder";
  const std::string d = folder();
  QFile::setPermissions(dir_.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
  for (const char* sub : {"state", "spool"}) QDir().mkpath(dir_.filePath(sub));
  {
    std::random_device random;
    std::ofstream key(d + "/munge.key", std::ios::binary);
    for (int i = 0; i < 1024; ++i) key.put(static_cast<char>(random() & 0xff));
  }
  QFile::setPermissions(dir_.filePath("munge.key"), QFile::ReadOwner);
  auto [mungeCode, mungeOut] =
      runToEnd(programPath("munged"), {"--force", "--key-file=" + dir_.filePath("munge.key"),
                                       "--socket=" + dir_.filePath("munge.socket"),
                                       "--pid-file=" + dir_.filePath("munged.pid"),
                                       "--log-file=" + dir_.filePath("munged.log"),
                                       "--seed-file=" + dir_.filePath("munged.seed")});
  if (mungeCode != 0) return "munged failed: " + mungeOut;
  started_ = true;

  const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
  std::ofstream conf(d + "/slurm.conf");
  conf << "ClusterName=eihatest\nSlurmctldHost=localhost(127.0.0.1)\n"
       << "SlurmctldPort=" << freeLoopbackPort() << "\nSlurmdPort=" << freeLoopbackPort() << "\n"
       << "SlurmUser=root\nSlurmdUser=root\nAuthType=auth/munge\nCredType=cred/munge\n"
       << "AuthInfo=socket=" << d << "/munge.socket\n"
       << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nJobAcctGatherType=jobacct_gather/none\n"
       << "AccountingStorageType=accounting_storage/none\nJobCompType=jobcomp/none\nMpiDefault=none\n"
       << "SchedulerType=sched/builtin\nSelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
       << "ReturnToService=2\nMinJobAge=3600\n"
       << "StateSaveLocation=" << d << "/state\nSlurmdSpoolDir=" << d << "/spool\n"
       << "SlurmctldPidFile=" << d << "/slurmctld.pid\nSlurmdPidFile=" << d << "/slurmd.pid\n"
       << "SlurmctldLogFile=" << d << "/slurmctld.log\nSlurmdLogFile=" << d << "/slurmd.log\n"
       << "NodeName=localhost NodeAddr=127.0.0.1 CPUs=" << cpus << " State=UNKNOWN\n"
       << "PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n";
  conf.close();
  qputenv("SLURM_CONF", QByteArray::fromStdString(d + "/slurm.conf"));

  if (auto [code, out] = runToEnd(programPath("slurmctld"), {"-i"}); code != 0) return "slurmctld failed: " + out + logs();
  if (auto [code, out] = runToEnd(programPath("slurmd"), {"-N", "localhost"}); code != 0)
    return "slurmd failed: " + out + logs();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::string state;
  while (std::chrono::steady_clock::now() < deadline) {
    state = runToEnd(programPath("sinfo"), {"-h", "-o", "%t"}).second;
    if (state.rfind("idle", 0) == 0) return "";
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  return "the node did not become idle in 60 s (sinfo: " + state + ")" + logs();
}

std::string LocalSlurm::logs() const {
  return "\n--- slurmctld.log\n" + tail(folder() + "/slurmctld.log") + "\n--- slurmd.log\n" +
         tail(folder() + "/slurmd.log") + "\n--- munged.log\n" + tail(folder() + "/munged.log");
}

void LocalSlurm::stopDaemon(const std::string& pidFile) {
  std::ifstream file(pidFile);
  pid_t pid = 0;
  if (!(file >> pid) || pid <= 1) return;
  if (::kill(pid, SIGTERM) != 0) return;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while (::kill(pid, 0) == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (::kill(pid, 0) == 0) ::kill(pid, SIGKILL);
}

void LocalSlurm::stop() {
  if (!started_) return;
  started_ = false;
  const std::string d = folder();
  stopDaemon(d + "/slurmd.pid");
  stopDaemon(d + "/slurmctld.pid");
  stopDaemon(d + "/munged.pid");
  qunsetenv("SLURM_CONF");
}

}  // namespace eiha::testing
