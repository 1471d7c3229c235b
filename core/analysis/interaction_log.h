#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/action_repertoire.h"
#include "core/trial_event.h"

namespace eiha::core {

/// One robot action as logged: when it started and ended (ms since trial start).
struct RobotActionRecord {
  ActionId action = ActionId::NoOp;
  int64_t start_ms = 0;
  int64_t end_ms = 0;  ///< equals start_ms until the action_end event is seen

  bool operator==(const RobotActionRecord&) const = default;
};

/// One human turn as logged: the partner hid the face (peek-a-boo) or drummed
/// a few beats (drumming), from its start to its end event (ms since trial start).
struct HumanTurnRecord {
  Behaviour game = Behaviour::Peekaboo;
  int64_t start_ms = 0;
  int64_t end_ms = 0;

  bool operator==(const HumanTurnRecord&) const = default;
};

/// What the turn analysis needs from a trial's log: the robot's actions and
/// the human's turns, each in time order. Plain data.
struct InteractionLog {
  std::vector<RobotActionRecord> actions;
  std::vector<HumanTurnRecord> humanTurns;

  /// Builds the log from trial events: action_start / action_end with detail
  /// {"action":"<name>"}, partner_hide_start / partner_hide_end and
  /// partner_drum_start / partner_drum_end. Other kinds are ignored. An
  /// action_start closes a still-open previous action at its own time; an
  /// unfinished turn at the end of the log is closed at the last event time, or at
  /// `end_ms` (the trial's end, ms since its start) when that is later: the running
  /// trial closes them at its last frame.
  /// Throws std::invalid_argument naming the event when an action name is unknown.
  static InteractionLog fromEvents(const std::vector<TrialEvent>& events, int64_t end_ms = 0);
};

/// Incremental form of InteractionLog::fromEvents for a running trial: feed
/// events in time order, read the log at any time. Not thread safe.
class InteractionLogBuilder {
 public:
  /// Takes one event (ignores kinds that are not actions or human turns).
  void add(const TrialEvent& event);
  /// The log so far (open action / turn not yet included).
  const InteractionLog& log() const { return log_; }
  /// The log with the open action and turns closed at t_ms.
  InteractionLog closedAt(int64_t t_ms) const;

 private:
  InteractionLog log_;
  std::optional<RobotActionRecord> openAction_;
  std::optional<HumanTurnRecord> openHide_;
  std::optional<HumanTurnRecord> openDrum_;
  int64_t lastTime_ms_ = 0;
};

/// The detail of an action_start / action_end event: {"action":"<name>"}, the
/// action's ActionRepertoire name, as InteractionLogBuilder reads it.
std::string actionEventDetail(ActionId action);

/// The value of a string field of a flat JSON object text, e.g.
/// jsonStringField(R"({"action":"home"})", "action") == "home"; nullopt if absent.
std::optional<std::string> jsonStringField(std::string_view json, std::string_view field);

}  // namespace eiha::core
