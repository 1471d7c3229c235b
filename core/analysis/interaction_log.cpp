#include "core/analysis/interaction_log.h"

#include <algorithm>
#include <stdexcept>

namespace eiha::core {

std::string actionEventDetail(ActionId action) {
  return std::string(R"({"action":")") + std::string(ActionRepertoire::name(action)) + "\"}";
}

std::optional<std::string> jsonStringField(std::string_view json, std::string_view field) {
  const std::string key = "\"" + std::string(field) + "\"";
  size_t pos = json.find(key);
  if (pos == std::string_view::npos) return std::nullopt;
  pos = json.find(':', pos + key.size());
  if (pos == std::string_view::npos) return std::nullopt;
  pos = json.find('"', pos + 1);
  if (pos == std::string_view::npos) return std::nullopt;
  std::string value;
  for (size_t i = pos + 1; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '\\' && i + 1 < json.size()) {
      value.push_back(json[++i]);
    } else if (c == '"') {
      return value;
    } else {
      value.push_back(c);
    }
  }
  return std::nullopt;  // unterminated string
}

namespace {
ActionId actionOf(const TrialEvent& event) {
  const auto name = jsonStringField(event.detail, "action");
  if (!name)
    throw std::invalid_argument(event.kind + " event at " + std::to_string(event.t_ms) + " ms has no action name");
  const auto id = ActionRepertoire::parse(*name);
  if (!id)
    throw std::invalid_argument(event.kind + " event at " + std::to_string(event.t_ms) + " ms: unknown action '" +
                                *name + "'");
  return *id;
}
}  // namespace

void InteractionLogBuilder::add(const TrialEvent& event) {
  lastTime_ms_ = std::max(lastTime_ms_, event.t_ms);
  const std::string& kind = event.kind;
  if (kind == "action_start") {
    if (openAction_) {
      openAction_->end_ms = event.t_ms;
      log_.actions.push_back(*openAction_);
    }
    openAction_ = RobotActionRecord{actionOf(event), event.t_ms, event.t_ms};
  } else if (kind == "action_end") {
    const ActionId action = actionOf(event);
    if (openAction_ && openAction_->action == action) {
      openAction_->end_ms = event.t_ms;
      log_.actions.push_back(*openAction_);
      openAction_.reset();
    }
  } else if (kind == "partner_hide_start" || kind == "partner_drum_start") {
    auto& open = kind == "partner_hide_start" ? openHide_ : openDrum_;
    open = HumanTurnRecord{kind == "partner_hide_start" ? Behaviour::Peekaboo : Behaviour::Drumming, event.t_ms,
                           event.t_ms};
  } else if (kind == "partner_hide_end" || kind == "partner_drum_end") {
    auto& open = kind == "partner_hide_end" ? openHide_ : openDrum_;
    if (open) {
      open->end_ms = event.t_ms;
      log_.humanTurns.push_back(*open);
      open.reset();
    }
  }
}

InteractionLog InteractionLogBuilder::closedAt(int64_t t_ms) const {
  InteractionLog log = log_;
  if (openAction_) {
    RobotActionRecord a = *openAction_;
    a.end_ms = std::max(a.start_ms, t_ms);
    log.actions.push_back(a);
  }
  for (const auto* open : {&openHide_, &openDrum_}) {
    if (*open) {
      HumanTurnRecord turn = **open;
      turn.end_ms = std::max(turn.start_ms, t_ms);
      log.humanTurns.push_back(turn);
    }
  }
  std::stable_sort(log.humanTurns.begin(), log.humanTurns.end(),
                   [](const HumanTurnRecord& a, const HumanTurnRecord& b) { return a.start_ms < b.start_ms; });
  return log;
}

InteractionLog InteractionLog::fromEvents(const std::vector<TrialEvent>& events, int64_t end_ms) {
  InteractionLogBuilder builder;
  int64_t last_ms = end_ms;
  for (const TrialEvent& e : events) {
    builder.add(e);
    last_ms = std::max(last_ms, e.t_ms);
  }
  return builder.closedAt(last_ms);
}

}  // namespace eiha::core
