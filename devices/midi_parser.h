#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace eiha::devices {

/// A MIDI note-on with velocity > 0: one drum hit.
struct MidiNoteOn {
  int channel = 0;   ///< 0..15
  int note = 0;      ///< 0..127 (General MIDI drums: 36 kick, 38 snare, 48/45/43 toms...)
  int velocity = 0;  ///< 1..127
};

/// Incremental parser of a raw MIDI byte stream: running status, real-time
/// bytes (0xF8..0xFF) anywhere, system-exclusive and other system messages
/// skipped, note-on with velocity 0 treated as note-off (no hit).
/// Thread affinity: one thread at a time.
class MidiParser {
 public:
  /// Parses `size` bytes; returns the note-ons (velocity > 0) completed in them.
  std::vector<MidiNoteOn> feed(const uint8_t* bytes, size_t size);
  /// Bytes that could not belong to any message (data bytes without a status).
  uint64_t strayBytes() const { return stray_; }

 private:
  uint8_t status_ = 0;  // running status (0 = none)
  int needed_ = 0;      // data bytes the current status takes
  uint8_t data_[2] = {};
  int have_ = 0;
  bool inSysex_ = false;
  uint64_t stray_ = 0;
};

}  // namespace eiha::devices
