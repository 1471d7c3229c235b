#include "app/workbench/trial_event_view.h"

#include <QCoreApplication>

#include "core/action_repertoire.h"
#include "core/analysis/interaction_log.h"

namespace eiha::app {

int TrialEventView::unknownActionColour() { return core::ActionRepertoire::index(core::ActionId::NoOp); }

TrialEventView viewOfEvent(const std::string& kind, double value, const std::string& detailJson) {
  TrialEventView view;
  if (kind == "action_start") {
    view.kind = TrialEventView::Kind::ActionStart;
    const auto name = core::jsonStringField(detailJson, "action");
    const auto action = name ? core::ActionRepertoire::parse(*name) : std::nullopt;
    view.actionColour = action ? core::ActionRepertoire::index(*action) : TrialEventView::unknownActionColour();
    view.actionName = QString::fromStdString(name.value_or("?"));
  } else if (kind == "action_end") {
    view.kind = TrialEventView::Kind::ActionEnd;
  } else if (kind == "beat") {
    const auto source = core::jsonStringField(detailJson, "source");
    view.kind = source == "robot"     ? TrialEventView::Kind::RobotHit
                : source == "partner" ? TrialEventView::Kind::PartnerBeat
                                      : TrialEventView::Kind::HumanBeat;
    view.velocity = value > 0 ? value : 1.0;
  } else if (kind == "face_lost") {
    view.kind = TrialEventView::Kind::FaceLost;
  } else if (kind == "face_found") {
    view.kind = TrialEventView::Kind::FaceFound;
  }
  return view;
}

TrialEventBlocks blocksOfEvents(const std::vector<core::TrialEvent>& events) {
  TrialEventBlocks blocks;
  for (const core::TrialEvent& e : events) {
    const double t_s = e.t_ms / 1000.0;
    const TrialEventView view = viewOfEvent(e);
    switch (view.kind) {
      case TrialEventView::Kind::ActionStart:
        if (!blocks.actions.empty() && !blocks.actions.back().end_s) blocks.actions.back().end_s = t_s;
        blocks.actions.push_back({t_s, std::nullopt, view.actionColour, view.actionName});
        break;
      case TrialEventView::Kind::ActionEnd:
        if (!blocks.actions.empty() && !blocks.actions.back().end_s) blocks.actions.back().end_s = t_s;
        break;
      case TrialEventView::Kind::RobotHit:
        blocks.robotHits_s.push_back(t_s);
        break;
      case TrialEventView::Kind::PartnerBeat:
      case TrialEventView::Kind::HumanBeat:
        blocks.humanBeats_s.emplace_back(t_s, view.velocity);
        break;
      case TrialEventView::Kind::FaceLost:
        if (blocks.faceLost_s.empty() || blocks.faceLost_s.back().second)
          blocks.faceLost_s.emplace_back(t_s, std::nullopt);
        break;
      case TrialEventView::Kind::FaceFound:
        if (!blocks.faceLost_s.empty() && !blocks.faceLost_s.back().second) blocks.faceLost_s.back().second = t_s;
        break;
      case TrialEventView::Kind::Other:
        break;
    }
  }
  return blocks;
}

QString gameName(core::Behaviour game) {
  return game == core::Behaviour::Peekaboo ? QCoreApplication::translate("TrialEventView", "peek-a-boo")
                                           : QCoreApplication::translate("TrialEventView", "drumming");
}

std::vector<widgets::ActionTimeline::Turn> turnBlocks(const core::TurnAnalysis& analysis) {
  std::vector<widgets::ActionTimeline::Turn> turns;
  for (const core::RobotTurn& turn : analysis.robotTurns)
    turns.push_back({turn.start_ms / 1000.0, turn.end_ms / 1000.0, static_cast<int>(turn.game),
                     turn.answer ? QCoreApplication::translate("TrialEventView", "answered")
                                 : QCoreApplication::translate("TrialEventView", "unanswered")});
  return turns;
}

std::vector<widgets::ActionTimeline::LearnedMarker> learnedMarkers(const core::TurnAnalysis& analysis) {
  std::vector<widgets::ActionTimeline::LearnedMarker> markers;
  for (int b = 0; b < core::kBehaviourCount; ++b) {
    const auto& outcome = analysis.outcomes[static_cast<size_t>(b)];
    if (outcome.learned && outcome.learned_ms)
      markers.push_back(
          {*outcome.learned_ms / 1000.0, b,
           QCoreApplication::translate("TrialEventView", "%1 learned").arg(gameName(static_cast<core::Behaviour>(b)))});
  }
  return markers;
}

}  // namespace eiha::app
