// Fuzz target: one Pupil Capture multi-part message as the PupilSource worker
// receives it from ZeroMQ. The input is split at each "\x00MSGPART\x00" into
// frames: topic, msgpack payload, and for "frame.world" the image frame. Frames
// go through the decoders in the order PupilWorker::handleMessage calls them.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "devices/pupil_messages.h"

namespace {

constexpr std::string_view kPartSeparator("\0MSGPART\0", 9);

std::vector<std::string_view> splitParts(std::string_view input) {
  std::vector<std::string_view> parts;
  for (size_t at = 0;;) {
    const size_t next = input.find(kPartSeparator, at);
    if (next == std::string_view::npos) {
      parts.push_back(input.substr(at));
      return parts;
    }
    parts.push_back(input.substr(at, next - at));
    at = next + kPartSeparator.size();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace eiha::devices;
  const auto parts = splitParts(std::string_view(reinterpret_cast<const char*>(data), size));
  if (parts.size() < 2) return 0;
  const std::string_view topic = parts[0];
  const std::string_view payload = parts[1];
  if (topic.rfind("gaze.", 0) == 0) {
    const auto gaze = decodeGazeDatum(topic, payload.data(), payload.size());
    if (gaze.value.has_value() == (gaze.error != PupilMessageError::None)) __builtin_trap();
  } else if (topic.rfind("frame.world", 0) == 0) {
    const auto header = decodeSceneFrameDatum(payload.data(), payload.size());
    if (!header.value) return 0;
    // An accepted header has a usable image size (documented range 1..8192 pixels).
    if (header.value->width < 1 || header.value->width > 8192 || header.value->height < 1 ||
        header.value->height > 8192)
      __builtin_trap();
    if (parts.size() < 3) return 0;
    const auto image = decodeSceneImage(*header.value, parts[2].data(), parts[2].size());
    if (image.value && (image.value->empty() || image.value->channels() != 3)) __builtin_trap();
  } else {
    (void)decodeAnnotation(payload.data(), payload.size());
  }
  return 0;
}
