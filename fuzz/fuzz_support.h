#pragma once
// Helpers shared by the fuzz targets: the input written to a file (the importers
// read paths) and the rule that bad input may only be refused with std::runtime_error.

#include <QCoreApplication>
#include <QTemporaryDir>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace eiha::fuzz {

/// A per-process temporary folder (removed at exit).
inline QTemporaryDir& scratchDir() {
  static QTemporaryDir dir;
  if (!dir.isValid()) __builtin_trap();
  return dir;
}

/// Writes the fuzz input to `name` in the scratch folder; returns its path.
inline std::string writeInput(const uint8_t* data, size_t size, const std::string& name) {
  const std::string path = scratchDir().filePath(QString::fromStdString(name)).toStdString();
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) __builtin_trap();
  if (size > 0 && std::fwrite(data, 1, size, file) != size) __builtin_trap();
  std::fclose(file);
  return path;
}

/// A Qt application object for code that needs one (Qt SQL drivers, resources).
inline void ensureQtApplication() {
  static int argc = 1;
  static char name[] = "eiha-fuzz";
  static char* argv[] = {name, nullptr};
  static QCoreApplication* app = QCoreApplication::instance() ? nullptr : new QCoreApplication(argc, argv);
  (void)app;
}

/// Runs `parse`; a std::runtime_error (the documented refusal, naming the input)
/// is fine, any other exception escapes and libFuzzer reports it as a crash.
template <typename Parse>
bool refusedOrParsed(Parse&& parse) {
  try {
    parse();
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

}  // namespace eiha::fuzz
