// Fuzz target: a Pupil Player gaze_positions.csv read by the gaze replay
// (readGazeCsv). A bad file must be refused with std::runtime_error naming it.
#include <cstddef>
#include <cstdint>

#include "devices/gaze_csv_replay.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = eiha::fuzz::writeInput(data, size, "gaze_positions.csv");
  eiha::fuzz::refusedOrParsed([&] { (void)eiha::devices::readGazeCsv(path); });
  return 0;
}
