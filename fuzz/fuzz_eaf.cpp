// Fuzz target: an ELAN .eaf file through EafFile::parse and EafFile::importInto
// a real study database; then the same file again and with replace
// (fuzz::checkAnnotationImport has every check).
#include <cstddef>
#include <cstdint>
#include <optional>

#include "fuzz/fuzz_import_checks.h"
#include "sessions/eaf_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace eiha;
  static fuzz::FuzzStudy study;
  const std::string path = fuzz::writeInput(data, size, "coded.eaf");
  std::optional<size_t> parsed;
  if (!fuzz::refusedOrParsed([&] { parsed = sessions::EafFile::parse(path).size(); })) return 0;
  fuzz::checkAnnotationImport(
      study, path,
      [&](const sessions::ImportOptions& options) {
        return sessions::EafFile(study.db()).importInto(study.trial(), path, options);
      },
      parsed);
  return 0;
}
