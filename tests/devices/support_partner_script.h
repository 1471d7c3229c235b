#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/action_repertoire.h"
#include "core/trial_event.h"

/// Drives a simulated partner (devices/partner_model.h) through a scripted robot action
/// sequence and keeps the events it produced. `Self` is the test's script type (CRTP), so
/// the chained calls return it and it can add steps of its own.
template <class Self, class Partner>
struct PartnerScript {
  Partner partner;
  std::vector<eiha::core::TrialEvent> events;

  template <class Parameters>
  PartnerScript(Parameters parameters, uint64_t seed) : partner(std::move(parameters), seed) {}

  /// The robot makes `a` from start_ms to end_ms.
  Self& act(int64_t start_ms, int64_t end_ms, eiha::core::ActionId a) {
    partner.advance(start_ms, events);
    partner.robotActionStarted(start_ms, a);
    partner.advance(end_ms, events);
    partner.robotActionEnded(end_ms, a);
    return static_cast<Self&>(*this);
  }
  /// Time passes without a robot action until t_ms.
  Self& until(int64_t t_ms) {
    partner.advance(t_ms, events);
    return static_cast<Self&>(*this);
  }
  /// The events of one kind, in order.
  std::vector<eiha::core::TrialEvent> of(const std::string& kind) const {
    std::vector<eiha::core::TrialEvent> out;
    for (const auto& e : events)
      if (e.kind == kind) out.push_back(e);
    return out;
  }
};
