#pragma once

#include <optional>
#include <string>
#include <vector>

#include <QString>

#include "core/analysis/turn_analysis.h"
#include "core/trial_event.h"
#include "widgets/action_timeline.h"

namespace eiha::app {

/// What one logged trial event means to the views: the one mapping from
/// trial events to view blocks, shared by the live Run mode, Explore and Code.
struct TrialEventView {
  enum class Kind {
    Other,        ///< not drawn as a block (gaze, device events, partner_*, ...)
    ActionStart,  ///< a robot action started
    ActionEnd,    ///< the running robot action ended
    RobotHit,     ///< the robot's hand hit the drum (beat, source "robot")
    PartnerBeat,  ///< a simulated partner's beat (beat, source "partner")
    HumanBeat,    ///< a beat from a real drum (beat without a source)
    FaceLost,
    FaceFound,
  };
  Kind kind = Kind::Other;
  /// ActionStart: the action's core::ActionId index for its colour; an unknown
  /// name gets kUnknownActionColour.
  int actionColour = -1;
  QString actionName;     ///< ActionStart: the logged name ("?" when missing)
  double velocity = 1.0;  ///< beats: 0..1 (1 when not given)

  /// The colour index of an action the repertoire does not know: drawn as a no-op.
  static int unknownActionColour();
};

/// Reads one event (its detail JSON's "action" / "source" fields).
TrialEventView viewOfEvent(const std::string& kind, double value, const std::string& detailJson);
inline TrialEventView viewOfEvent(const core::TrialEvent& event) {
  return viewOfEvent(event.kind, event.value, event.detail);
}

/// A whole recorded trial's events as view blocks (Explore, Code). Times in s.
struct TrialEventBlocks {
  std::vector<widgets::ActionTimeline::ActionBlock> actions;  ///< the last may be open
  std::vector<double> robotHits_s;
  std::vector<std::pair<double, double>> humanBeats_s;               ///< (t_s, velocity): partner and real drum
  std::vector<std::pair<double, std::optional<double>>> faceLost_s;  ///< (lost, found) intervals
};
TrialEventBlocks blocksOfEvents(const std::vector<core::TrialEvent>& events);

/// The robot turns of an analysis as timeline turns ("answered" / "unanswered").
std::vector<widgets::ActionTimeline::Turn> turnBlocks(const core::TurnAnalysis& analysis);
/// Where each game met the learning criterion.
std::vector<widgets::ActionTimeline::LearnedMarker> learnedMarkers(const core::TurnAnalysis& analysis);
/// "peek-a-boo" / "drumming".
QString gameName(core::Behaviour game);

}  // namespace eiha::app
