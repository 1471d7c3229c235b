// Fuzz target: one CSV file through the CSV importers of a trial's recorded data
// (TrialCsv events, PupilGazeImport gaze_positions.csv) on a real study database.
// Each validates the whole file first: a refused import (std::runtime_error)
// leaves nothing behind, an accepted one stores its count. The CSV of coded
// events (TrialCsv::importAnnotations) has its own target, fuzz_coding_csv.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_study.h"
#include "sessions/event_dao.h"
#include "sessions/pupil_gaze_import.h"
#include "sessions/trial_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace eiha;
  static fuzz::FuzzStudy study;
  const std::string path = fuzz::writeInput(data, size, "table.csv");
  auto eventCount = [&] { return sessions::EventDao(study.db().connection()).events(study.trial()).size(); };

  int64_t imported = -1;
  fuzz::refusedOrParsed([&] { imported = sessions::TrialCsv(study.db()).importEvents(study.trial(), path); });
  if (eventCount() != static_cast<size_t>(imported < 0 ? 0 : imported)) __builtin_trap();
  study.clear();

  sessions::PupilGazeImport::Options options;
  options.pupilTimeAtTrialStart_s = 0.0;
  imported = -1;
  fuzz::refusedOrParsed([&] { imported = sessions::PupilGazeImport(study.db()).importInto(study.trial(), path, options).imported; });
  if (eventCount() != static_cast<size_t>(imported < 0 ? 0 : imported)) __builtin_trap();
  study.clear();
  return 0;
}
