// eiha devices: the MIDI input ports, audio inputs and cameras this machine offers.

#include <iostream>
#include <string>
#include <vector>

#include <opencv2/videoio.hpp>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/runtime/device_sources.h"
#include "app/runtime/runtime_info.h"
#include "devices/drum_source.h"

namespace eiha::cli {
namespace {

int listDevices(const std::vector<std::string>& args) {
  Options options;
  options.value("cameras", "probe camera indices 0..N-1", "4");
  if (!options.parse(args, "Usage: eiha devices [--cameras N]")) return 0;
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
  return 0;
}

const CommandRegistration kRegistration{{"devices", "list MIDI ports, audio inputs and cameras", listDevices}};

}  // namespace
}  // namespace eiha::cli
