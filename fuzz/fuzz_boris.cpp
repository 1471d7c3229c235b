// Fuzz target: a BORIS project (.boris, JSON) through BorisImport::parse and
// BorisImport::importInto a real study database, as Trial > Import annotations
// (BORIS) runs them; then the same file again and with replace
// (fuzz::checkAnnotationImport has every check). The rows parse returns must be
// annotations: 0 <= start_ms <= end_ms.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz/fuzz_import_checks.h"
#include "sessions/boris_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace eiha;
  static fuzz::FuzzStudy study;
  const std::string path = fuzz::writeInput(data, size, "coded.boris");
  std::vector<sessions::AnnotationRow> rows;
  if (!fuzz::refusedOrParsed([&] { rows = sessions::BorisImport::parse(path); })) return 0;
  // What parse accepts is an annotation: event times are >= 0, a state event stops after it starts.
  for (const sessions::AnnotationRow& a : rows)
    if (a.start_ms < 0 || a.end_ms < a.start_ms) __builtin_trap();
  fuzz::checkAnnotationImport(
      study, path,
      [&](const sessions::ImportOptions& options) {
        return sessions::BorisImport(study.db()).importInto(study.trial(), path, options);
      },
      rows.size());
  return 0;
}
