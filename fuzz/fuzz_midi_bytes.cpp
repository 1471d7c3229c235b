// Fuzz target: raw MIDI bytes into MidiParser, fed in chunks whose sizes come
// from the input, so running status and system-exclusive span chunk borders.
#include <cstddef>
#include <cstdint>

#include "devices/midi_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  eiha::devices::MidiParser parser;
  if (size == 0) return 0;
  const size_t chunk = 1 + data[0] % 7;  // 1..7 bytes per feed()
  for (size_t at = 1; at < size; at += chunk) {
    const size_t n = (size - at < chunk) ? size - at : chunk;
    for (const auto& hit : parser.feed(data + at, n)) {
      if (hit.channel < 0 || hit.channel > 15 || hit.note < 0 || hit.note > 127 || hit.velocity < 1 ||
          hit.velocity > 127)
        __builtin_trap();  // a note-on outside the MIDI ranges
    }
  }
  return 0;
}
