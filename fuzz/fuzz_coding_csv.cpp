// Fuzz target: a CSV file of coded events (label, start_ms, end_ms; coder, tier,
// comment optional) through TrialCsv::importAnnotations into a real study
// database, as Trial > Import annotations (CSV) runs it; then the same file again
// and with replace (fuzz::checkAnnotationImport has every check).
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_import_checks.h"
#include "sessions/trial_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace eiha;
  static fuzz::FuzzStudy study;
  const std::string path = fuzz::writeInput(data, size, "coded.csv");
  fuzz::checkAnnotationImport(
      study, path,
      [&](const sessions::ImportOptions& options) {
        return sessions::TrialCsv(study.db()).importAnnotations(study.trial(), path, options);
      },
      std::nullopt);
  return 0;
}
