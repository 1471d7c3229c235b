#include <gtest/gtest.h>

#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>

#include "app/runtime/parameters_json.h"

using namespace eiha;

// The preset files shipped in resources/presets/ are the paper's conditions as defined in the core.
namespace {
/// The error message parametersFromJson gives for a JSON text, or "no error".
std::string jsonError(const char* text) {
  try {
    app::parametersFromJson(QJsonDocument::fromJson(text).object());
  } catch (const std::runtime_error& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}
}  // namespace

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
  EXPECT_EQ(jsonError(R"({"stm": {"mem_lenght_s": 4}})"), "unknown parameter stm.mem_lenght_s");
  EXPECT_EQ(jsonError(R"({"stm": {"mem_length_s": "4"}})"), "parameter stm.mem_length_s must be a number");
  EXPECT_EQ(jsonError(R"({"experience": {"horizon": 20.5}})"), "parameter experience.horizon must be a whole number");
  EXPECT_EQ(jsonError(R"({"stm": {"enabled": 1}})"), "parameter stm.enabled must be true or false");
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

// The six shipped presets, the three original-* among them, load by name and hold every key
// the writer knows (a key missing from a file would silently take the default).
TEST(ParametersJson, EveryPresetFileIsCompleteIncludingTheOriginalOnes) {
  const std::vector<std::string> names{"stm", "truncated", "none", "original-stm", "original-truncated", "original-none"};
  EXPECT_EQ(core::EngineParameters::presetNames(), names);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    QFile file(QStringLiteral(":/eiha/presets/%1.json").arg(QString::fromStdString(name)));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QJsonObject onDisk = QJsonDocument::fromJson(file.readAll()).object();
    const QJsonObject written = app::parametersToJson(*core::EngineParameters::preset(name));
    EXPECT_EQ(onDisk.keys(), written.keys());
    for (const QString& group : written.keys())
      if (written[group].isObject()) EXPECT_EQ(onDisk[group].toObject().keys(), written[group].toObject().keys()) << group.toStdString();
    EXPECT_TRUE(app::loadPreset(QString::fromStdString(name)) == *core::EngineParameters::preset(name));
  }
  // The original ones as written in the files (IHA_ORIGINAL.md).
  const core::EngineParameters original = app::loadPreset(QStringLiteral("original-truncated"));
  EXPECT_EQ(original.layout.bins, 5);
  EXPECT_TRUE(original.layout.actionAndRewardVariables);
  EXPECT_EQ(original.motivation.faceResponse, core::FaceResponse::Habituating);
  EXPECT_DOUBLE_EQ(original.motivation.faceWeight, 0.25);
  EXPECT_DOUBLE_EQ(original.stm.resolution_hz, 20.0);
  EXPECT_DOUBLE_EQ(original.stm.memLength_s, 1.0);
  EXPECT_EQ(original.experience.valueDecayClock, core::DecayClock::Experience);
  EXPECT_EQ(original.selector.behaviourSetRule, core::BehaviourSetRule::AsRun);
  EXPECT_EQ(original.experience.mergeValue, core::MergeValue::Max);
  EXPECT_TRUE(original.experience.forgetBeforeMerge);
  EXPECT_EQ(app::loadPreset(QStringLiteral("stm")).experience.mergeValue, core::MergeValue::Mean);
}

// The keys of the last engine change: their JSON spelling and a round trip of each value.
TEST(ParametersJson, NewKeysRoundTrip) {
  const QJsonObject defaults = app::parametersToJson(core::EngineParameters{});
  EXPECT_EQ(defaults["experience"].toObject()["value_decay_per"].toString(), QStringLiteral("experience"));
  EXPECT_EQ(defaults["motivation"].toObject()["face_response"].toString(), QStringLiteral("presence"));
  EXPECT_EQ(defaults["selector"].toObject()["behaviour_set_rule"].toString(), QStringLiteral("as_run"));
  EXPECT_EQ(defaults["layout"].toObject()["bins"].toInt(), 8);
  EXPECT_EQ(defaults["experience"].toObject()["merge_value"].toString(), QStringLiteral("mean"));

  core::EngineParameters p;
  p.experience.valueDecayClock = core::DecayClock::Frame;
  p.motivation.faceResponse = core::FaceResponse::Habituating;
  p.selector.behaviourSetRule = core::BehaviourSetRule::OpenAfterDrum;
  p.layout.bins = 5;
  p.experience.mergeValue = core::MergeValue::Max;
  p.experience.forgetBeforeMerge = true;
  const QJsonObject json = app::parametersToJson(p);
  EXPECT_EQ(json["experience"].toObject()["value_decay_per"].toString(), QStringLiteral("frame"));
  EXPECT_EQ(json["motivation"].toObject()["face_response"].toString(), QStringLiteral("habituating"));
  EXPECT_EQ(json["selector"].toObject()["behaviour_set_rule"].toString(), QStringLiteral("open_after_drum"));
  EXPECT_EQ(json["layout"].toObject()["bins"].toInt(), 5);
  EXPECT_EQ(json["experience"].toObject()["merge_value"].toString(), QStringLiteral("max"));
  EXPECT_TRUE(json["experience"].toObject()["forget_before_merge"].toBool());
  EXPECT_TRUE(app::parametersFromJson(json) == p);

  // Read from text, each key on its own over the defaults.
  const auto parsed = app::parametersFromJson(QJsonDocument::fromJson(R"({
      "experience": {"value_decay_per": "frame", "merge_value": "max", "forget_before_merge": true},
      "motivation": {"face_response": "habituating"},
      "selector": {"behaviour_set_rule": "open_after_drum"}, "layout": {"bins": 5}})").object());
  EXPECT_TRUE(parsed == p);
  const auto back = app::parametersFromJson(QJsonDocument::fromJson(R"({
      "experience": {"value_decay_per": "experience", "merge_value": "mean", "forget_before_merge": false},
      "motivation": {"face_response": "presence"},
      "selector": {"behaviour_set_rule": "as_run"}, "layout": {"bins": 8}})").object(), p);
  EXPECT_TRUE(back == core::EngineParameters{});

  QTemporaryDir dir;
  const QString path = dir.filePath("original-like.json");
  app::saveParameters(p, path);
  EXPECT_TRUE(app::loadPreset(path) == p);
}

TEST(ParametersJson, BadValuesOfTheNewKeysAreNamed) {
  EXPECT_EQ(jsonError(R"({"experience": {"value_decay_per": "second"}})"),
            "parameter experience.value_decay_per must be \"experience\" or \"frame\"");
  EXPECT_EQ(jsonError(R"({"experience": {"value_decay_per": 2}})"),
            "parameter experience.value_decay_per must be \"experience\" or \"frame\"");
  EXPECT_EQ(jsonError(R"({"motivation": {"face_response": "always"}})"),
            "parameter motivation.face_response must be \"presence\" or \"habituating\"");
  EXPECT_EQ(jsonError(R"({"selector": {"behaviour_set_rule": "open"}})"),
            "parameter selector.behaviour_set_rule must be \"as_run\" or \"open_after_drum\"");
  EXPECT_EQ(jsonError(R"({"experience": {"merge_value": "min"}})"),
            "parameter experience.merge_value must be \"max\" or \"mean\"");
  EXPECT_EQ(jsonError(R"({"experience": {"forget_before_merge": "yes"}})"),
            "parameter experience.forget_before_merge must be true or false");
  EXPECT_EQ(jsonError(R"({"layout": {"bins": 5.5}})"), "parameter layout.bins must be a whole number");
  EXPECT_EQ(jsonError(R"({"layout": {"bins": "5"}})"), "parameter layout.bins must be a number");
  EXPECT_EQ(jsonError(R"({"layout": {"bin": 5}})"), "unknown parameter layout.bin");
  // A whole number out of range is read, and validation names it.
  const auto p = app::parametersFromJson(QJsonDocument::fromJson(R"({"layout": {"bins": 1}})").object());
  EXPECT_EQ(p.validate(), (std::vector<std::string>{"layout.bins must be 2..16 (got 1)"}));
  // In a file, the error names the file and the key.
  QTemporaryDir dir;
  QFile bad(dir.filePath("bad-rule.json"));
  ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
  bad.write(R"({"selector": {"behaviour_set_rule": "SET0"}})");
  bad.close();
  try {
    app::loadPreset(bad.fileName());
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad-rule.json"), std::string::npos) << what;
    EXPECT_NE(what.find("selector.behaviour_set_rule"), std::string::npos) << what;
  }
}
