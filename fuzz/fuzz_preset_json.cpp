// Fuzz target: a condition preset file (JSON) through loadPreset, then
// EngineParameters::validate and a write/read round trip. A bad file must be
// refused with std::runtime_error naming it; whatever loads must validate (with
// or without problems) and read back to the same JSON.
#include <QJsonDocument>
#include <cstddef>
#include <cstdint>

#include "app/runtime/parameters_json.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace eiha;
  fuzz::ensureQtApplication();
  const std::string path = fuzz::writeInput(data, size, "preset.json");
  fuzz::refusedOrParsed([&] {
    const core::EngineParameters parameters = app::loadPreset(QString::fromStdString(path));
    (void)parameters.validate();
    const QJsonObject json = app::parametersToJson(parameters);
    if (app::parametersToJson(app::parametersFromJson(json)) != json) __builtin_trap();
  });
  return 0;
}
