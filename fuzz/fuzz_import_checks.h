#pragma once
// The checks every annotation importer (ELAN, BORIS, CSV of coded tracks) must pass
// on any input, beyond "no crash, no leak". See checkAnnotationImport.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "fuzz/fuzz_study.h"
#include "sessions/annotation_dao.h"
#include "sessions/interchange.h"

namespace eiha::fuzz {

/// What an imported annotation is, without its ids and dates.
using AnnotationKey = std::tuple<std::string, std::string, std::string, int64_t, int64_t, std::string>;

inline std::vector<AnnotationKey> storedAnnotations(FuzzStudy& study) {
  std::vector<AnnotationKey> keys;
  for (const sessions::AnnotationRow& a : sessions::AnnotationDao(study.db().connection()).annotations(study.trial()))
    keys.emplace_back(a.coder, a.tier, a.label, a.start_ms, a.end_ms, a.comment);
  std::sort(keys.begin(), keys.end());
  return keys;
}

/// A refusal as the importers promise it: a std::runtime_error whose message
/// names the file (a database error, e.g. a violated constraint, names none).
inline bool namesTheFile(const std::runtime_error& error, const std::string& path) {
  return std::string(error.what()).find(path) != std::string::npos;
}

/// Imports the file at `path` three times through `import(options)` (returns
/// sessions::ImportResult or throws) into the study's trial, then clears it:
///  1. as given: refused only with an error naming the file, and then storing
///     nothing; accepted, it stores result.imported annotations (== `parsed` when
///     the importer parses separately), each with 0 <= start_ms <= end_ms;
///  2. the same file again: refused with sessions::DuplicateImportError, nothing changed;
///  3. with replace and shift_ms = +kShift_ms: the same annotations kShift_ms later
///     replace the first import's (result.replaced), or, only when a shifted time
///     would not fit in 64 bits, an error naming the file keeps the first import's.
/// A failed check traps (libFuzzer reports it as a crash).
template <typename Import>
void checkAnnotationImport(FuzzStudy& study, const std::string& path, Import&& import, std::optional<size_t> parsed) {
  constexpr int64_t kShift_ms = 1000;
  sessions::ImportResult first;
  try {
    first = import(sessions::ImportOptions{});
  } catch (const sessions::DuplicateImportError&) {
    __builtin_trap();  // the trial had no import
  } catch (const std::runtime_error& error) {
    if (!namesTheFile(error, path) || !storedAnnotations(study).empty()) __builtin_trap();
    study.clear();
    return;
  }
  const std::vector<AnnotationKey> stored = storedAnnotations(study);
  if (stored.size() != static_cast<size_t>(first.imported)) __builtin_trap();
  if (parsed && *parsed != stored.size()) __builtin_trap();
  bool overflows = false;
  for (const AnnotationKey& key : stored) {
    const int64_t start_ms = std::get<3>(key), end_ms = std::get<4>(key);
    if (start_ms < 0 || end_ms < start_ms) __builtin_trap();
    int64_t shifted = 0;
    overflows = overflows || __builtin_add_overflow(end_ms, kShift_ms, &shifted);
  }

  bool duplicate = false;
  try {
    import(sessions::ImportOptions{});
  } catch (const sessions::DuplicateImportError&) {
    duplicate = true;
  }
  if (!duplicate || storedAnnotations(study) != stored) __builtin_trap();

  sessions::ImportOptions replace;
  replace.replace = true;
  replace.shift_ms = kShift_ms;
  try {
    const sessions::ImportResult again = import(replace);
    if (overflows || again.replaced != first.imported || again.imported != first.imported) __builtin_trap();
    std::vector<AnnotationKey> expected = stored;
    for (auto& key : expected) {
      std::get<3>(key) += kShift_ms;
      std::get<4>(key) += kShift_ms;
    }
    if (storedAnnotations(study) != expected) __builtin_trap();
  } catch (const sessions::DuplicateImportError&) {
    __builtin_trap();  // replace must replace
  } catch (const std::runtime_error& error) {
    if (!overflows || !namesTheFile(error, path) || storedAnnotations(study) != stored) __builtin_trap();
  }
  study.clear();
}

}  // namespace eiha::fuzz
