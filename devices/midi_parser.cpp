#include "devices/midi_parser.h"

namespace eiha::devices {

namespace {
/// Data bytes that follow a channel or system-common status byte.
int dataBytesFor(uint8_t status) {
  switch (status & 0xF0) {
    case 0x80:
    case 0x90:
    case 0xA0:
    case 0xB0:
    case 0xE0:
      return 2;
    case 0xC0:
    case 0xD0:
      return 1;
    default:
      break;
  }
  switch (status) {
    case 0xF1:
    case 0xF3:
      return 1;  // MTC quarter frame, song select
    case 0xF2:
      return 2;  // song position
    default:
      return 0;  // F6 tune request, F4/F5 undefined
  }
}
}  // namespace

std::vector<MidiNoteOn> MidiParser::feed(const uint8_t* bytes, size_t size) {
  std::vector<MidiNoteOn> notes;
  for (size_t i = 0; i < size; ++i) {
    const uint8_t byte = bytes[i];
    if (byte >= 0xF8) continue;  // real-time: clock, start, stop, active sensing, reset; no effect on status
    if (byte & 0x80) {
      if (byte == 0xF0) {
        inSysex_ = true;
        status_ = 0;
        continue;
      }
      inSysex_ = false;
      if (byte == 0xF7) {  // end of sysex
        status_ = 0;
        continue;
      }
      have_ = 0;
      needed_ = dataBytesFor(byte);
      // System-common messages cancel running status; channel messages set it.
      status_ = byte < 0xF0 ? byte : (needed_ > 0 ? byte : 0);
      continue;
    }
    if (inSysex_) continue;
    if (status_ == 0) {
      ++stray_;
      continue;
    }
    data_[have_++] = byte;
    if (have_ < needed_) continue;
    have_ = 0;
    if ((status_ & 0xF0) == 0x90 && data_[1] > 0) notes.push_back({status_ & 0x0F, data_[0], data_[1]});
    if (status_ >= 0xF0) status_ = 0;  // no running status for system-common
  }
  return notes;
}

}  // namespace eiha::devices
