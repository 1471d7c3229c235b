#include <gtest/gtest.h>

#include <QJsonDocument>
#include <QTemporaryDir>

#include "app/runtime/parameters_json.h"

using namespace eiha;

// The preset files shipped in resources/presets/ are the paper's conditions as defined in the core.
TEST(ParametersJson, PresetFilesEqualTheCorePresets) {
  for (const std::string& name : core::EngineParameters::presetNames()) {
    const core::EngineParameters fromFile = app::loadPreset(QString::fromStdString(name));
    EXPECT_TRUE(fromFile == *core::EngineParameters::preset(name)) << name;
  }
}

TEST(ParametersJson, RoundTripKeepsEveryParameter) {
  core::EngineParameters p;
  p.experience.horizon = 30;
  p.experience.mergeCandidates = core::MergeCandidates::Any;
  p.stm.memLength_s = 2.5;
  p.stm.doubleBothDrumPenalty = true;
  p.motivation = core::MotivationParameters::original();
  p.selector.maxConsecutiveRest = 5;
  p.layout.actionAndRewardVariables = true;
  const QJsonObject json = app::parametersToJson(p);
  EXPECT_EQ(json["stm"].toObject()["mem_length_s"].toDouble(), 2.5);
  EXPECT_EQ(json["experience"].toObject()["merge_candidates"].toString(), QStringLiteral("any"));
  EXPECT_TRUE(app::parametersFromJson(json) == p);

  QTemporaryDir dir;
  const QString path = dir.filePath("custom.json");
  app::saveParameters(p, path);
  EXPECT_TRUE(app::loadPreset(path) == p);
}

TEST(ParametersJson, MissingKeysKeepTheBase) {
  const auto truncated = *core::EngineParameters::preset("truncated");
  const auto p = app::parametersFromJson(QJsonDocument::fromJson(R"({"selector": {"radius": 2.0}})").object(), truncated);
  EXPECT_DOUBLE_EQ(p.selector.radius, 2.0);
  EXPECT_DOUBLE_EQ(p.stm.memLength_s, 1.0);
}

TEST(ParametersJson, BadInputIsNamed) {
  auto message = [](const char* text) {
    try {
      app::parametersFromJson(QJsonDocument::fromJson(text).object());
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"stm": {"mem_lenght_s": 4}})"), "unknown parameter stm.mem_lenght_s");
  EXPECT_EQ(message(R"({"stm": {"mem_length_s": "4"}})"), "parameter stm.mem_length_s must be a number");
  EXPECT_EQ(message(R"({"experience": {"horizon": 20.5}})"), "parameter experience.horizon must be a whole number");
  EXPECT_EQ(message(R"({"stm": {"enabled": 1}})"), "parameter stm.enabled must be true or false");
  try {
    app::loadPreset("long-memory");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown condition preset 'long-memory'"), std::string::npos);
  }
  QTemporaryDir dir;
  QFile broken(dir.filePath("broken.json"));
  ASSERT_TRUE(broken.open(QIODevice::WriteOnly));
  broken.write("{\"stm\": ");
  broken.close();
  try {
    app::loadPreset(broken.fileName());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json is not a JSON object"), std::string::npos) << e.what();
  }
}
