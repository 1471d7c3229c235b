#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "app/runtime/device_sources.h"
#include "app/runtime/experiment.h"

namespace eiha::cli {

/// What a command that runs simulated trials asks for besides trials, minutes, seed,
/// jobs, partner and robot.
struct RunOptionSet {
  bool conditions = true;  ///< --conditions (a sweep builds its own)
  bool perception = true;  ///< --perception
  std::string trialsDefault = "5";
};

/// Declares the shared options of `eiha experiment`, `diagnose` and `sweep`, in one place.
void declareRunOptions(Options& options, const RunOptionSet& set);

/// Reads the shared options into an experiment configuration; UsageError naming the option
/// and the value for anything out of range.
eiha::app::ExperimentConfig experimentConfigFrom(const Options& options, const RunOptionSet& set);

/// The real iCub over YARP: --robot-camera PORT and --yarp-dialect 3|4 (--robot itself is
/// declared with the timing profiles: icub | fast | yarp://NAMESERVER[/ROBOT_PREFIX]).
void declareYarpOptions(Options& options);
/// True when --robot selects the real robot (yarp://...).
bool realRobotSelected(const Options& options);
/// The timing profile for the simulated body: --robot's, or icub with a real robot.
std::string robotProfileOrReal(const Options& options);
/// Adds the body and the eye camera of --robot yarp://... (camera <prefix>/cam/left unless
/// --robot-camera names another port, or none) to `spec`; UsageError naming the option.
void addYarpDevices(const Options& options, eiha::app::DeviceSourceSpec& spec);
/// Waits for the robot to be live, asks on `in` / `out` to confirm the first move and moves it
/// to the rest pose at its low speed, waiting until it arrived. std::runtime_error with the
/// reason when the robot is not reachable or the researcher declines.
void confirmAndMoveToRest(eiha::devices::yarp::YarpRobotBody& body, std::istream& in, std::ostream& out);

/// "a,b,,c" -> {"a", "b", "c"}.
std::vector<std::string> splitList(const std::string& text);

/// Progress on stderr as "done/total trials": redrawn in place on a terminal, plain lines otherwise (TrialProgress).
void printTrialProgress(int done, int total);

}  // namespace eiha::cli
