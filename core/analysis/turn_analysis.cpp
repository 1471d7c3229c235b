#include "core/analysis/turn_analysis.h"

#include <algorithm>
#include <cstdio>

namespace eiha::core {

namespace {

enum class Segment { Idle, PeekabooHidden, DrumStarted, DrumHitting };

bool closesDrumTurn(ActionId a) { return a == ActionId::RightArmDown || a == ActionId::Home; }

}  // namespace

TurnAnalysis analyseTurns(const InteractionLog& log, const TurnCriterion& criterion) {
  TurnAnalysis result;
  const auto& actions = log.actions;

  std::vector<size_t> humanOrder(log.humanTurns.size());
  for (size_t i = 0; i < humanOrder.size(); ++i) humanOrder[i] = i;
  std::stable_sort(humanOrder.begin(), humanOrder.end(),
                   [&](size_t a, size_t b) { return log.humanTurns[a].start_ms < log.humanTurns[b].start_ms; });

  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    const ActionId characteristic = ActionRepertoire::characteristicAction(b);
    for (const auto& a : actions) {
      if (a.action == characteristic) {
        result.outcomes[static_cast<int>(b)].firstCharacteristic_ms = a.start_ms;
        break;
      }
    }
  }

  // 1. Segment the robot's turns. `breaks` holds the start times of actions
  // that break every run (unrelated actions and pieces of unfinished turns).
  std::vector<int64_t> breaks;
  Segment state = Segment::Idle;
  size_t first = 0;
  for (size_t i = 0; i < actions.size(); ++i) {
    const ActionId a = actions[i].action;
    if (a == ActionId::NoOp) continue;
    bool reprocess = true;
    while (reprocess) {
      reprocess = false;
      switch (state) {
        case Segment::Idle:
          if (a == ActionId::HideFace) {
            state = Segment::PeekabooHidden;
            first = i;
          } else if (a == ActionId::StartDrum) {
            state = Segment::DrumStarted;
            first = i;
          } else if (a == ActionId::Home && criterion.strayHomeIsRest) {
            // a rest: neutral
          } else {
            breaks.push_back(actions[i].start_ms);
          }
          break;
        case Segment::PeekabooHidden:
          if (a == ActionId::Home) {
            result.robotTurns.push_back(
                {Behaviour::Peekaboo, actions[first].start_ms, actions[i].end_ms, first, i, actions[i].start_ms, {}});
            state = Segment::Idle;
          } else {
            breaks.push_back(actions[first].start_ms);  // unfinished turn
            state = Segment::Idle;
            reprocess = true;
          }
          break;
        case Segment::DrumStarted:
          if (a == ActionId::DrumHit) {
            state = Segment::DrumHitting;
          } else {
            breaks.push_back(actions[first].start_ms);
            state = Segment::Idle;
            reprocess = true;
          }
          break;
        case Segment::DrumHitting:
          if (a == ActionId::DrumHit) {
            // another hit of the same turn
          } else if (closesDrumTurn(a)) {
            result.robotTurns.push_back(
                {Behaviour::Drumming, actions[first].start_ms, actions[i].end_ms, first, i, actions[i].start_ms, {}});
            state = Segment::Idle;
          } else {
            breaks.push_back(actions[first].start_ms);
            state = Segment::Idle;
            reprocess = true;
          }
          break;
      }
    }
  }
  // A turn still open at the end of the log is neither counted nor a break.

  // 2. Answers: the first human turn of the game starting in [closing action
  // start, next significant robot action start after the turn).
  auto isSignificant = [&](size_t i, bool afterTurnEnd) {
    const ActionId a = actions[i].action;
    if (a == ActionId::NoOp) return false;
    if (a == ActionId::Home && criterion.strayHomeIsRest && afterTurnEnd) return false;
    return true;
  };
  for (RobotTurn& turn : result.robotTurns) {
    int64_t deadline = INT64_MAX;
    for (size_t i = turn.lastAction + 1; i < actions.size(); ++i) {
      if (isSignificant(i, true)) {
        deadline = actions[i].start_ms;
        break;
      }
    }
    for (size_t k : humanOrder) {
      const HumanTurnRecord& h = log.humanTurns[k];
      if (h.game != turn.game) continue;
      if (h.start_ms >= turn.closing_ms && h.start_ms < deadline) {
        turn.answer = k;
        break;
      }
    }
  }

  // 3. Runs, in time order of robot turns and breaks.
  struct Item {
    int64_t t_ms;
    int turnIndex;  // -1 = break
  };
  std::vector<Item> items;
  for (int64_t t : breaks) items.push_back({t, -1});
  for (size_t k = 0; k < result.robotTurns.size(); ++k)
    items.push_back({result.robotTurns[k].start_ms, static_cast<int>(k)});
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.t_ms < b.t_ms; });

  std::array<int, kBehaviourCount> run{0, 0};
  for (const Item& item : items) {
    if (item.turnIndex < 0) {
      run = {0, 0};
      continue;
    }
    const RobotTurn& turn = result.robotTurns[static_cast<size_t>(item.turnIndex)];
    const int g = static_cast<int>(turn.game);
    BehaviourOutcome& out = result.outcomes[g];
    ++out.robotTurns;
    run[1 - g] = 0;  // a turn of the other game breaks that game's run
    if (!turn.answer) {
      run[g] = 0;
      continue;
    }
    ++out.answeredTurns;
    ++run[g];
    out.longestRun = std::max(out.longestRun, run[g]);
    if (!out.learned && run[g] >= criterion.consecutiveTurns) {
      out.learned = true;
      out.learned_ms = turn.end_ms;
      out.decided_ms = log.humanTurns[*turn.answer].start_ms;
      const int64_t from = out.firstCharacteristic_ms.value_or(turn.start_ms);
      out.learningTime_s = static_cast<double>(turn.end_ms - from) / 1000.0;
    }
  }
  return result;
}

std::string outcomeJson(const TurnAnalysis& analysis) {
  std::string json = "{";
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    const BehaviourOutcome& o = analysis.outcome(b);
    if (b == Behaviour::Drumming) json += ", ";
    json += "\"" + std::string(ActionRepertoire::behaviourName(b)) + "\": {\"learned\": ";
    json += o.learned ? "true" : "false";
    json += ", \"learning_time_s\": ";
    if (o.learningTime_s) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.3f", *o.learningTime_s);
      std::string text = buffer;
      while (text.back() == '0') text.pop_back();
      if (text.back() == '.') text.pop_back();
      json += text;
    } else {
      json += "null";
    }
    json += "}";
  }
  return json + "}";
}

}  // namespace eiha::core
