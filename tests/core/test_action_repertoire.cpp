#include <gtest/gtest.h>

#include "core/action_repertoire.h"

using namespace eiha::core;

TEST(ActionRepertoire, ElevenActionsWithThePapersNames) {
  const std::vector<std::string> expected{"home",           "hide-face",      "no-op",         "right-arm-up",
                                          "left-arm-up",    "right-arm-down", "left-arm-down", "right-arm-wave",
                                          "left-arm-wave",  "drum-hit",       "start-drum"};
  ASSERT_EQ(ActionRepertoire::all().size(), 11u);
  for (int i = 0; i < kActionCount; ++i) {
    EXPECT_EQ(ActionRepertoire::name(ActionRepertoire::fromIndex(i)), expected[i]);
    EXPECT_EQ(ActionRepertoire::parse(expected[i]), ActionRepertoire::fromIndex(i));
  }
  EXPECT_EQ(ActionRepertoire::parse("rest"), ActionId::Home);
  EXPECT_EQ(ActionRepertoire::parse("hit-drum"), ActionId::DrumHit);
  EXPECT_FALSE(ActionRepertoire::parse("jump").has_value());
  EXPECT_THROW(ActionRepertoire::fromIndex(11), std::out_of_range);
}

TEST(ActionRepertoire, CharacteristicActions) {
  EXPECT_EQ(ActionRepertoire::characteristicAction(Behaviour::Peekaboo), ActionId::HideFace);
  EXPECT_EQ(ActionRepertoire::characteristicAction(Behaviour::Drumming), ActionId::DrumHit);
  EXPECT_EQ(ActionRepertoire::behaviourName(Behaviour::Peekaboo), "peekaboo");
  EXPECT_EQ(ActionRepertoire::behaviourName(Behaviour::Drumming), "drumming");
}
