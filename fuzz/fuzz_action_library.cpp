// Fuzz target: actions.json text into ActionLibrary::fromJson. A malformed file
// must be refused with std::runtime_error; an accepted one must describe all 11
// actions with usable joints and speeds (docs/simulation.md).
#include <QByteArray>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/action_repertoire.h"
#include "devices/action_library.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace eiha;
  const QByteArray json(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
  fuzz::refusedOrParsed([&] {
    const auto library = devices::ActionLibrary::fromJson(json, "fuzz-actions.json");
    for (const auto action : core::ActionRepertoire::all()) {
      for (const auto& block : library.definition(action).blocks) {
        for (const auto& target : block.targets) {
          if (target.joint < 0 || target.joint >= 38 || !(target.speed_deg_s > 0.0) ||
              !std::isfinite(target.target_deg))
            __builtin_trap();
        }
      }
    }
  });
  return 0;
}
