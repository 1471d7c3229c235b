#include "core/action_repertoire.h"

#include <stdexcept>

namespace eiha::core {

namespace {
constexpr std::string_view kNames[kActionCount] = {"home",           "hide-face",     "no-op",         "right-arm-up",
                                                   "left-arm-up",    "right-arm-down", "left-arm-down", "right-arm-wave",
                                                   "left-arm-wave",  "drum-hit",       "start-drum"};
}

std::string_view ActionRepertoire::name(ActionId action) { return kNames[static_cast<int>(action)]; }

std::optional<ActionId> ActionRepertoire::parse(std::string_view text) {
  for (int i = 0; i < kActionCount; ++i)
    if (kNames[i] == text) return static_cast<ActionId>(i);
  if (text == "rest" || text == "home-position") return ActionId::Home;
  if (text == "hit-drum") return ActionId::DrumHit;
  return std::nullopt;
}

std::array<ActionId, kActionCount> ActionRepertoire::all() {
  std::array<ActionId, kActionCount> actions{};
  for (int i = 0; i < kActionCount; ++i) actions[i] = static_cast<ActionId>(i);
  return actions;
}

ActionId ActionRepertoire::fromIndex(int index) {
  if (index < 0 || index >= kActionCount) throw std::out_of_range("no action with index " + std::to_string(index));
  return static_cast<ActionId>(index);
}

ActionId ActionRepertoire::characteristicAction(Behaviour behaviour) {
  return behaviour == Behaviour::Peekaboo ? ActionId::HideFace : ActionId::DrumHit;
}

std::string_view ActionRepertoire::behaviourName(Behaviour behaviour) {
  return behaviour == Behaviour::Peekaboo ? "peekaboo" : "drumming";
}

}  // namespace eiha::core
