#pragma once

#include <optional>
#include <vector>

#include "core/action_repertoire.h"
#include "core/experience.h"
#include "core/random.h"

namespace eiha::core {

/// Which behaviour sets restrict the choice (ActionSelector).
enum class BehaviourSetRule {
  AsRun,          ///< the original's three sets as they ran (default)
  OpenAfterDrum,  ///< after hide-face home / no-op; drum-hit allowed with everything else after start-drum
};

/// Parameters of the "gravitational" roulette wheel of the original IHA.
struct SelectorParameters {
  double radius = 3.0;              ///< R: neighbours with distance <= R are candidates
  double initialTemperature = 3.0;  ///< T at the start of a trial
  double temperatureStep = 0.001;   ///< T decreases by this after every selection
  double minTemperature = 0.0;      ///< floor of T
  bool behaviourSets = true;        ///< restrict what may follow what (see ActionSelector)
  BehaviourSetRule behaviourSetRule = BehaviourSetRule::AsRun;
  bool noOpTransparent = true;      ///< behaviour sets look through no-ops to the previous action
  int maxConsecutiveRest = 3;       ///< after this many homes in a row, a further home is replaced randomly

  bool operator==(const SelectorParameters&) const = default;
};

/// The outcome of one selection.
struct Selection {
  ActionId action = ActionId::Home;
  /// Index into the neighbour list of the neighbour drawn, or -1 for the random candidate.
  int neighbourIndex = -1;
  ExperienceId fromExperience = 0;  ///< id of the neighbour drawn (0 for random)
  bool restReplaced = false;        ///< a home was replaced by the repeated-rest rule
  double temperature = 0.0;         ///< T used for this selection
};

/// Chooses the next action from the current experience's neighbours.
///
/// Candidates are the neighbours with d <= R. Weight of neighbour i:
/// p_i = max(0, q_i) * m_i / d_i^2 (q = value, m = mass; d = 0 gives 0), plus one
/// random candidate with p_0 = (sum of candidate masses) * T^2 / R^2. One is
/// drawn proportionally to the weights. A drawn neighbour gives an action
/// drawn from its action counts (restricted to the allowed actions; none left:
/// uniform); the random candidate, or no candidate at all, gives an action
/// uniform among the allowed ones.
///
/// Behaviour sets (allowed actions), AsRun: SET0 = every action but drum-hit;
/// after hide-face SET1 = {home, no-op}; after start-drum or drum-hit SET2 =
/// {drum-hit, home, no-op}; after any other action SET0. OpenAfterDrum: after
/// hide-face {home, no-op}; after start-drum or drum-hit every action;
/// otherwise every action but drum-hit. With noOpTransparent, "after" looks
/// through no-ops (a no-op keeps the set in force).
/// Not thread safe; reproducible from its seed.
class ActionSelector {
 public:
  ActionSelector(SelectorParameters parameters, uint64_t seed);

  struct Weights {
    std::vector<double> neighbour;  ///< one per neighbour given (0 for non-candidates)
    double random = 0.0;
    double total() const;
  };
  /// The roulette weights for a neighbour list at the current temperature.
  Weights weights(const std::vector<Neighbour>& neighbours) const;
  /// Actions allowed after `previous` (nullopt = start of trial).
  std::vector<ActionId> allowedAfter(std::optional<ActionId> previous) const;
  /// Actions allowed now, given the selections so far.
  std::vector<ActionId> allowedNow() const { return allowedAfter(previousForSets()); }

  /// Draws the next action and updates temperature and history.
  Selection select(const std::vector<Neighbour>& neighbours);

  double temperature() const { return temperature_; }
  std::optional<ActionId> lastAction() const { return last_; }
  const SelectorParameters& parameters() const { return parameters_; }

 private:
  std::optional<ActionId> previousForSets() const;
  ActionId uniformAmong(const std::vector<ActionId>& actions);

  SelectorParameters parameters_;
  Random random_;
  double temperature_;
  std::optional<ActionId> last_;
  std::optional<ActionId> lastNonNoOp_;
  int consecutiveRest_ = 0;
};

}  // namespace eiha::core
