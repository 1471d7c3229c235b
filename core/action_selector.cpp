#include "core/action_selector.h"

#include <algorithm>

namespace eiha::core {

ActionSelector::ActionSelector(SelectorParameters parameters, uint64_t seed)
    : parameters_(parameters), random_(seed), temperature_(parameters.initialTemperature) {}

double ActionSelector::Weights::total() const {
  double t = random;
  for (double w : neighbour) t += w;
  return t;
}

ActionSelector::Weights ActionSelector::weights(const std::vector<Neighbour>& neighbours) const {
  Weights w;
  w.neighbour.assign(neighbours.size(), 0.0);
  double massSum = 0.0;
  for (size_t i = 0; i < neighbours.size(); ++i) {
    const Neighbour& n = neighbours[i];
    if (n.distance > parameters_.radius) continue;
    massSum += static_cast<double>(n.mass);
    if (n.distance > 0.0) w.neighbour[i] = std::max(0.0, n.value) * static_cast<double>(n.mass) / (n.distance * n.distance);
  }
  const double R = parameters_.radius;
  w.random = R > 0.0 ? massSum * temperature_ * temperature_ / (R * R) : 0.0;
  return w;
}

std::optional<ActionId> ActionSelector::previousForSets() const {
  return parameters_.noOpTransparent ? lastNonNoOp_ : last_;
}

std::vector<ActionId> ActionSelector::allowedAfter(std::optional<ActionId> previous) const {
  std::vector<ActionId> allowed;
  if (parameters_.behaviourSets && previous == ActionId::HideFace) return {ActionId::Home, ActionId::NoOp};
  const bool drumming = previous == ActionId::StartDrum || previous == ActionId::DrumHit;
  if (parameters_.behaviourSets && drumming && parameters_.behaviourSetRule == BehaviourSetRule::AsRun)
    return {ActionId::Home, ActionId::NoOp, ActionId::DrumHit};
  for (ActionId a : ActionRepertoire::all()) {
    if (parameters_.behaviourSets && a == ActionId::DrumHit && !drumming) continue;
    allowed.push_back(a);
  }
  return allowed;
}

ActionId ActionSelector::uniformAmong(const std::vector<ActionId>& actions) {
  return actions[random_.below(actions.size())];
}

Selection ActionSelector::select(const std::vector<Neighbour>& neighbours) {
  Selection s;
  s.temperature = temperature_;
  const std::vector<ActionId> allowed = allowedNow();
  const Weights w = weights(neighbours);
  const double total = w.total();

  bool fromNeighbour = false;
  if (total > 0.0) {
    double u = random_.uniform() * total;
    for (size_t i = 0; i < w.neighbour.size(); ++i) {
      if (w.neighbour[i] <= 0.0) continue;
      if (u < w.neighbour[i]) {
        s.neighbourIndex = static_cast<int>(i);
        fromNeighbour = true;
        break;
      }
      u -= w.neighbour[i];
    }
  }
  if (fromNeighbour) {
    const Neighbour& n = neighbours[static_cast<size_t>(s.neighbourIndex)];
    s.fromExperience = n.id;
    double countSum = 0.0;
    for (ActionId a : allowed) countSum += n.actionCounts[static_cast<int>(a)];
    if (countSum > 0.0) {
      double u = random_.uniform() * countSum;
      s.action = allowed.back();
      for (ActionId a : allowed) {
        const double c = n.actionCounts[static_cast<int>(a)];
        if (c > 0.0 && u < c) {
          s.action = a;
          break;
        }
        u -= c;
      }
    } else {
      s.action = uniformAmong(allowed);
    }
  } else {
    s.action = uniformAmong(allowed);
  }

  // Repeated-rest rule.
  if (s.action == ActionId::Home && consecutiveRest_ >= parameters_.maxConsecutiveRest) {
    std::vector<ActionId> others;
    for (ActionId a : allowed)
      if (a != ActionId::Home) others.push_back(a);
    if (!others.empty()) {
      s.action = uniformAmong(others);
      s.restReplaced = true;
    }
  }
  consecutiveRest_ = s.action == ActionId::Home ? consecutiveRest_ + 1 : 0;
  last_ = s.action;
  if (s.action != ActionId::NoOp) lastNonNoOp_ = s.action;
  temperature_ = std::max(parameters_.minTemperature, temperature_ - parameters_.temperatureStep);
  return s;
}

}  // namespace eiha::core
