// Fuzz target: an ELAN .eaf file through EafFile::parse and, when it parses,
// EafFile::importInto a real study database. Both must refuse a malformed file
// with std::runtime_error; an import must insert exactly what parse returned.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_study.h"
#include "sessions/annotation_dao.h"
#include "sessions/eaf_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace eiha;
  static fuzz::FuzzStudy study;
  const std::string path = fuzz::writeInput(data, size, "coded.eaf");
  size_t parsed = 0;
  if (!fuzz::refusedOrParsed([&] { parsed = sessions::EafFile::parse(path).size(); })) return 0;
  int64_t imported = -1;
  fuzz::refusedOrParsed([&] { imported = sessions::EafFile(study.db()).importInto(study.trial(), path); });
  const size_t stored = sessions::AnnotationDao(study.db().connection()).annotations(study.trial()).size();
  if (imported >= 0 && (static_cast<size_t>(imported) != parsed || stored != parsed)) __builtin_trap();
  if (imported < 0 && stored != 0) __builtin_trap();  // a refused import left rows behind
  study.clear();
  return 0;
}
