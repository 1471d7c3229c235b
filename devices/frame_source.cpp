#include "devices/frame_source.h"

namespace eiha::devices {

const char* deviceStateName(DeviceState state) {
  switch (state) {
    case DeviceState::Connecting: return "connecting";
    case DeviceState::Live: return "live";
    case DeviceState::Lost: return "lost";
    case DeviceState::Reconnecting: return "reconnecting";
    case DeviceState::Stopped: return "stopped";
  }
  return "unknown";
}

}  // namespace eiha::devices
