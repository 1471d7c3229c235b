// The one mapping from logged trial events to view blocks (Run, Explore, Code):
// beats by their detail's source (not a substring of it), an unknown action
// drawn in the no-op colour, action blocks closed by the next start or the
// action's end, face-lost intervals, on events written out by hand.

#include <gtest/gtest.h>

#include "app/workbench/trial_event_view.h"
#include "core/action_repertoire.h"

using eiha::app::TrialEventView;
using eiha::app::viewOfEvent;
using Kind = TrialEventView::Kind;

TEST(CodeEventView, BeatsBySource) {
  EXPECT_EQ(viewOfEvent("beat", 0.8, R"({"source":"robot"})").kind, Kind::RobotHit);
  EXPECT_EQ(viewOfEvent("beat", 0.8, R"({"source":"partner"})").kind, Kind::PartnerBeat);
  EXPECT_EQ(viewOfEvent("beat", 0.8, R"({"source":"midi","note":38})").kind, Kind::HumanBeat);
  // A detail merely mentioning the robot is not the robot's hit.
  EXPECT_EQ(viewOfEvent("beat", 0.5, R"({"source":"audio","near":"robot"})").kind, Kind::HumanBeat);
  EXPECT_DOUBLE_EQ(viewOfEvent("beat", 0.0, "{}").velocity, 1.0);  // no velocity given: full height
  EXPECT_DOUBLE_EQ(viewOfEvent("beat", 0.25, "{}").velocity, 0.25);
}

TEST(CodeEventView, ActionsByName) {
  const TrialEventView hide = viewOfEvent("action_start", 0, R"({"action":"hide-face"})");
  EXPECT_EQ(hide.kind, Kind::ActionStart);
  EXPECT_EQ(hide.actionName, "hide-face");
  EXPECT_EQ(hide.actionColour, 1);  // hide-face is action 1 of the paper's repertoire
  const TrialEventView unknown = viewOfEvent("action_start", 0, R"({"action":"juggle"})");
  EXPECT_EQ(unknown.actionName, "juggle");
  EXPECT_EQ(unknown.actionColour, eiha::core::ActionRepertoire::index(eiha::core::ActionId::NoOp));
  EXPECT_EQ(viewOfEvent("action_start", 0, "{}").actionName, "?");
  EXPECT_EQ(viewOfEvent("gaze", 0.4, R"({"x":0.4,"y":0.5})").kind, Kind::Other);
}

TEST(CodeEventView, BlocksOfARecordedLog) {
  const std::vector<eiha::core::TrialEvent> events = {
      {0, "action_start", 0, R"({"action":"hide-face"})"},
      {1200, "action_start", 0, R"({"action":"home"})"},  // closes hide-face at 1.2 s
      {1500, "face_lost", 0, ""},
      {1600, "face_lost", 0, ""},  // still lost: no second interval
      {2500, "face_found", 0, ""},
      {2600, "action_end", 0, R"({"action":"home"})"},
      {3000, "beat", 0.6, R"({"source":"partner"})"},
      {3100, "beat", 1.0, R"({"source":"robot"})"},
      {4000, "action_start", 0, R"({"action":"drum-hit"})"},  // open at the end
      {4500, "face_lost", 0, ""},
  };
  const eiha::app::TrialEventBlocks blocks = eiha::app::blocksOfEvents(events);
  ASSERT_EQ(blocks.actions.size(), 3u);
  EXPECT_EQ(blocks.actions[0].name, "hide-face");
  EXPECT_DOUBLE_EQ(*blocks.actions[0].end_s, 1.2);
  EXPECT_DOUBLE_EQ(*blocks.actions[1].end_s, 2.6);
  EXPECT_FALSE(blocks.actions[2].end_s.has_value());
  ASSERT_EQ(blocks.faceLost_s.size(), 2u);
  EXPECT_DOUBLE_EQ(blocks.faceLost_s[0].first, 1.5);
  EXPECT_DOUBLE_EQ(*blocks.faceLost_s[0].second, 2.5);
  EXPECT_FALSE(blocks.faceLost_s[1].second.has_value());
  ASSERT_EQ(blocks.humanBeats_s.size(), 1u);
  EXPECT_DOUBLE_EQ(blocks.humanBeats_s[0].second, 0.6);
  ASSERT_EQ(blocks.robotHits_s.size(), 1u);
  EXPECT_DOUBLE_EQ(blocks.robotHits_s[0], 3.1);
}
