// eiha devices: the MIDI input ports, audio inputs and cameras this machine offers, or with
// --yarp the real robot's parts and joint counts.

#include <iostream>
#include <string>
#include <vector>

#include <opencv2/videoio.hpp>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/runtime/device_sources.h"
#include "app/runtime/runtime_info.h"
#include "devices/drum_source.h"
#include "devices/yarp/yarp_control_board.h"

namespace eiha::cli {
namespace {

/// The parts of the robot on `spec`'s name server with their joint counts; 1 when none answered.
int listYarpRobot(const std::string& spec, const std::string& dialectText) {
  namespace y = eiha::devices::yarp;
  y::YarpRobotConfig config;
  try {
    config = eiha::app::parseYarpRobotSpec(spec, y::parseDialect(dialectText));
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  std::cout << "YARP robot " << config.robotPrefix << " via " << config.nameServer.text() << ", dialect "
            << y::dialectName(config.dialect) << ".x (control board RPC on <part>"
            << (config.dialect == y::YarpDialect::V3 ? "/rpc:i, vocab commands" : "/nws/rpc:i, nws methods") << "):\n";
  y::YarpNameClient names(config.nameServer, config.rpcTimeout_ms);
  int answered = 0;
  for (const std::string part : {"head", "torso", "left_arm", "right_arm", "left_leg", "right_leg"}) {
    std::cout << "  " << part << ": ";
    try {
      y::YarpControlBoard board(names, config.robotPrefix, part, y::defaultOwnPrefix() + "/devices/" + part, config.dialect,
                                config.rpcTimeout_ms);
      const int axes = board.axes();
      std::cout << axes << " joints (" << board.rpcPort() << ")";
      if (axes < y::jointsNeeded(part)) std::cout << " - the workbench needs " << y::jointsNeeded(part);
      std::cout << "\n";
      ++answered;
    } catch (const y::YarpError& error) {
      std::cout << error.what() << "\n";
      if (error.kind() == y::YarpError::Kind::Unreachable) return 1;  // no name server: the other parts fail alike
    }
  }
  const std::string camera = config.robotPrefix + "/cam/left";
  try {
    const y::YarpContact contact = names.query(camera);
    std::cout << "  eye camera: " << camera << " at " << contact.address() << "\n";
  } catch (const y::YarpError& error) {
    std::cout << "  eye camera: " << error.what() << "\n";
  }
  return answered > 0 ? 0 : 1;
}

int listDevices(const std::vector<std::string>& args) {
  Options options;
  options.value("cameras", "probe camera indices 0..N-1", "4")
      .value("yarp", "list the parts and joint counts of the robot at yarp://NAMESERVER[/ROBOT_PREFIX] instead")
      .value("yarp-dialect", "YARP wire dialect: 3 (YARP 3.x, what iCubs run) or 4", "3");
  if (!options.parse(args, "Usage: eiha devices [--cameras N] [--yarp yarp://NAMESERVER[/PREFIX] [--yarp-dialect 3|4]]"))
    return 0;
  if (const auto yarp = options.optional("yarp")) return listYarpRobot(*yarp, options.get("yarp-dialect"));
  eiha::app::ensureQtApplication();
  std::cout << "MIDI inputs (--drum midi:NAME):\n";
  try {
    const auto ports = eiha::devices::listMidiInputPorts();
    if (ports.empty()) std::cout << "  (none)\n";
    for (const auto& port : ports) std::cout << "  " << port << "\n";
  } catch (const std::exception& error) {
    std::cout << "  (unavailable: " << error.what() << ")\n";
  }
  std::cout << "Audio inputs (--drum audio:NAME):\n";
  const auto inputs = eiha::devices::listAudioInputs();
  if (inputs.empty()) std::cout << "  (none)\n";
  for (const auto& input : inputs) std::cout << "  " << input << "\n";
  std::cout << "Cameras (--camera INDEX):\n";
  int found = 0;
  for (int index = 0; index < options.getInt("cameras"); ++index) {
    cv::VideoCapture capture;
    if (capture.open(index) && capture.isOpened()) {
      std::cout << "  " << index << ": " << capture.get(cv::CAP_PROP_FRAME_WIDTH) << "x"
                << capture.get(cv::CAP_PROP_FRAME_HEIGHT) << "\n";
      ++found;
    }
  }
  if (!found) std::cout << "  (none)\n";
  std::cout << eiha::app::distanceKernelLine() << "\n";
  std::cout << "Eye tracker: --eye-tracker pupil://HOST[:PORT] (Pupil Capture's Pupil Remote, default port 50020)\n";
  std::cout << "Robot: --robot yarp://NAMESERVER[/PREFIX] (the iCub over YARP; list it with --yarp)\n";
  return 0;
}

const CommandRegistration kRegistration{{"devices", "list MIDI ports, audio inputs and cameras", listDevices}};

}  // namespace
}  // namespace eiha::cli
