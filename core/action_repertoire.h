#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace eiha::core {

/// The robot's 11 actions, numbered as in the original implementation.
enum class ActionId : int {
  Home = 0,          ///< rest / home position
  HideFace = 1,      ///< both forearms in front of the face (peek-a-boo)
  NoOp = 2,          ///< short pause
  RightArmUp = 3,
  LeftArmUp = 4,
  RightArmDown = 5,
  LeftArmDown = 6,
  RightArmWave = 7,
  LeftArmWave = 8,
  DrumHit = 9,       ///< right arm hits the toy drum (drumming)
  StartDrum = 10,    ///< right arm to the drumming pose
};

inline constexpr int kActionCount = 11;

/// The two turn-taking games of the paper.
enum class Behaviour : int { Peekaboo = 0, Drumming = 1 };
inline constexpr int kBehaviourCount = 2;

/// Names, parsing and the game structure of the 11 actions. The joint targets
/// and speeds of each action are data (resources/actions.json) read by the
/// robot layer; this class knows what the engine needs.
class ActionRepertoire {
 public:
  /// Name as in the paper and the store: home, hide-face, no-op, right-arm-up,
  /// left-arm-up, right-arm-down, left-arm-down, right-arm-wave, left-arm-wave,
  /// drum-hit, start-drum.
  static std::string_view name(ActionId action);
  /// Parses a name (also accepts the paper's "rest", "home-position", "hit-drum").
  static std::optional<ActionId> parse(std::string_view name);
  static std::array<ActionId, kActionCount> all();
  static ActionId fromIndex(int index);  ///< throws std::out_of_range
  static int index(ActionId action) { return static_cast<int>(action); }

  /// The game's characteristic action: hide-face for peek-a-boo, drum-hit for drumming.
  static ActionId characteristicAction(Behaviour behaviour);
  static std::string_view behaviourName(Behaviour behaviour);  ///< "peekaboo", "drumming"
};

}  // namespace eiha::core
