#include "app/runtime/parameters_json.h"

#include <QFile>
#include <QJsonDocument>
#include <QSaveFile>
#include <functional>
#include <map>
#include <stdexcept>

namespace eiha::app {

namespace {

using eiha::core::EngineParameters;

/// One JSON key bound to one field, in both directions.
struct Field {
  const char* group;  // "" for top-level
  const char* key;
  std::function<QJsonValue(const EngineParameters&)> get;
  std::function<void(EngineParameters&, const QJsonValue&, const QString& where)> set;
};

double asNumber(const QJsonValue& v, const QString& where) {
  if (!v.isDouble()) throw std::runtime_error(("parameter " + where + " must be a number").toStdString());
  return v.toDouble();
}
int asInt(const QJsonValue& v, const QString& where) {
  const double d = asNumber(v, where);
  if (d != static_cast<double>(static_cast<int>(d)))
    throw std::runtime_error(("parameter " + where + " must be a whole number").toStdString());
  return static_cast<int>(d);
}
bool asBool(const QJsonValue& v, const QString& where) {
  if (!v.isBool()) throw std::runtime_error(("parameter " + where + " must be true or false").toStdString());
  return v.toBool();
}

#define EIHA_NUM(group, key, member) \
  Field{group, key, [](const EngineParameters& p) { return QJsonValue(p.member); }, \
        [](EngineParameters& p, const QJsonValue& v, const QString& w) { p.member = asNumber(v, w); }}
#define EIHA_INT(group, key, member) \
  Field{group, key, [](const EngineParameters& p) { return QJsonValue(p.member); }, \
        [](EngineParameters& p, const QJsonValue& v, const QString& w) { p.member = asInt(v, w); }}
#define EIHA_BOOL(group, key, member) \
  Field{group, key, [](const EngineParameters& p) { return QJsonValue(p.member); }, \
        [](EngineParameters& p, const QJsonValue& v, const QString& w) { p.member = asBool(v, w); }}

const std::vector<Field>& fields() {
  static const std::vector<Field> all = {
      EIHA_BOOL("layout", "action_and_reward_variables", layout.actionAndRewardVariables),
      EIHA_INT("layout", "bins", layout.bins),
      EIHA_INT("experience", "horizon", experience.horizon),
      EIHA_INT("experience", "granularity", experience.granularity),
      EIHA_INT("experience", "action_gap", experience.actionGap),
      EIHA_INT("experience", "future_horizon", experience.futureHorizon),
      EIHA_NUM("experience", "value_decay", experience.valueDecay),
      Field{"experience", "value_decay_per",
            [](const EngineParameters& p) { return QJsonValue(p.experience.valueDecayClock == eiha::core::DecayClock::Experience ? "experience" : "frame"); },
            [](EngineParameters& p, const QJsonValue& v, const QString& w) {
              if (v.toString() == QLatin1String("experience")) p.experience.valueDecayClock = eiha::core::DecayClock::Experience;
              else if (v.toString() == QLatin1String("frame")) p.experience.valueDecayClock = eiha::core::DecayClock::Frame;
              else throw std::runtime_error(("parameter " + w + " must be \"experience\" or \"frame\"").toStdString());
            }},
      EIHA_BOOL("experience", "merge_enabled", experience.mergeEnabled),
      EIHA_NUM("experience", "merge_threshold", experience.mergeThreshold),
      Field{"experience", "merge_candidates",
            [](const EngineParameters& p) {
              return QJsonValue(p.experience.mergeCandidates == eiha::core::MergeCandidates::Settled ? "settled"
                                                                                                     : "any");
            },
            [](EngineParameters& p, const QJsonValue& v, const QString& w) {
              if (v.toString() == QLatin1String("settled")) p.experience.mergeCandidates = eiha::core::MergeCandidates::Settled;
              else if (v.toString() == QLatin1String("any")) p.experience.mergeCandidates = eiha::core::MergeCandidates::Any;
              else throw std::runtime_error(("parameter " + w + " must be \"settled\" or \"any\"").toStdString());
            }},
      Field{"experience", "merge_value",
            [](const EngineParameters& p) {
              return QJsonValue(p.experience.mergeValue == eiha::core::MergeValue::Max ? "max" : "mean");
            },
            [](EngineParameters& p, const QJsonValue& v, const QString& w) {
              if (v.toString() == QLatin1String("max")) p.experience.mergeValue = eiha::core::MergeValue::Max;
              else if (v.toString() == QLatin1String("mean")) p.experience.mergeValue = eiha::core::MergeValue::Mean;
              else throw std::runtime_error(("parameter " + w + " must be \"max\" or \"mean\"").toStdString());
            }},
      EIHA_BOOL("experience", "forget_before_merge", experience.forgetBeforeMerge),
      EIHA_BOOL("experience", "forget_enabled", experience.forgetEnabled),
      EIHA_NUM("experience", "forget_threshold", experience.forgetThreshold),
      EIHA_INT("experience", "max_neighbours", experience.maxNeighbours),
      EIHA_NUM("experience", "neighbour_radius", experience.neighbourRadius),
      EIHA_BOOL("stm", "enabled", stm.enabled),
      EIHA_NUM("stm", "mem_length_s", stm.memLength_s),
      EIHA_NUM("stm", "min_time_s", stm.minTime_s),
      EIHA_NUM("stm", "max_time_s", stm.maxTime_s),
      EIHA_NUM("stm", "resolution_hz", stm.resolution_hz),
      EIHA_BOOL("stm", "double_both_drum_penalty", stm.doubleBothDrumPenalty),
      EIHA_BOOL("stm", "robot_only_drum_credit", stm.robotOnlyDrumCredit),
      EIHA_BOOL("stm", "hide_gated_by_drumming", stm.hideGatedByDrumming),
      EIHA_NUM("motivation", "attention_weight", motivation.attentionWeight),
      EIHA_NUM("motivation", "hide_weight", motivation.hideWeight),
      EIHA_NUM("motivation", "drum_weight", motivation.drumWeight),
      EIHA_NUM("motivation", "face_weight", motivation.faceWeight),
      Field{"motivation", "face_response",
            [](const EngineParameters& p) { return QJsonValue(p.motivation.faceResponse == eiha::core::FaceResponse::Presence ? "presence" : "habituating"); },
            [](EngineParameters& p, const QJsonValue& v, const QString& w) {
              if (v.toString() == QLatin1String("presence")) p.motivation.faceResponse = eiha::core::FaceResponse::Presence;
              else if (v.toString() == QLatin1String("habituating")) p.motivation.faceResponse = eiha::core::FaceResponse::Habituating;
              else throw std::runtime_error(("parameter " + w + " must be \"presence\" or \"habituating\"").toStdString());
            }},
      EIHA_NUM("motivation", "attention_smoothing", motivation.attentionSmoothing),
      EIHA_BOOL("motivation", "clip", motivation.clip),
      EIHA_NUM("motivation", "clip_min", motivation.clipMin),
      EIHA_NUM("motivation", "clip_max", motivation.clipMax),
      EIHA_NUM("selector", "radius", selector.radius),
      EIHA_NUM("selector", "initial_temperature", selector.initialTemperature),
      EIHA_NUM("selector", "temperature_step", selector.temperatureStep),
      EIHA_NUM("selector", "min_temperature", selector.minTemperature),
      EIHA_BOOL("selector", "behaviour_sets", selector.behaviourSets),
      Field{"selector", "behaviour_set_rule",
            [](const EngineParameters& p) { return QJsonValue(p.selector.behaviourSetRule == eiha::core::BehaviourSetRule::AsRun ? "as_run" : "open_after_drum"); },
            [](EngineParameters& p, const QJsonValue& v, const QString& w) {
              if (v.toString() == QLatin1String("as_run")) p.selector.behaviourSetRule = eiha::core::BehaviourSetRule::AsRun;
              else if (v.toString() == QLatin1String("open_after_drum")) p.selector.behaviourSetRule = eiha::core::BehaviourSetRule::OpenAfterDrum;
              else throw std::runtime_error(("parameter " + w + " must be \"as_run\" or \"open_after_drum\"").toStdString());
            }},
      EIHA_BOOL("selector", "no_op_transparent", selector.noOpTransparent),
      EIHA_INT("selector", "max_consecutive_rest", selector.maxConsecutiveRest),
      EIHA_NUM("", "frame_rate_hz", frameRate_hz),
  };
  return all;
}

#undef EIHA_NUM
#undef EIHA_INT
#undef EIHA_BOOL

QString dotted(const char* group, const QString& key) {
  return *group ? QString::fromLatin1(group) + QLatin1Char('.') + key : key;
}

}  // namespace

QJsonObject parametersToJson(const EngineParameters& parameters) {
  QJsonObject root;
  std::map<QString, QJsonObject> groups;
  for (const Field& f : fields()) {
    if (*f.group) groups[QString::fromLatin1(f.group)].insert(QString::fromLatin1(f.key), f.get(parameters));
    else root.insert(QString::fromLatin1(f.key), f.get(parameters));
  }
  for (auto& [name, object] : groups) root.insert(name, object);
  return root;
}

EngineParameters parametersFromJson(const QJsonObject& json, const EngineParameters& base) {
  EngineParameters p = base;
  for (auto it = json.begin(); it != json.end(); ++it) {
    const QString& key = it.key();
    if (it.value().isObject()) {
      const QJsonObject group = it.value().toObject();
      for (auto g = group.begin(); g != group.end(); ++g) {
        const QString where = key + QLatin1Char('.') + g.key();
        const Field* field = nullptr;
        for (const Field& f : fields())
          if (key == QLatin1String(f.group) && g.key() == QLatin1String(f.key)) field = &f;
        if (!field) throw std::runtime_error(("unknown parameter " + where).toStdString());
        field->set(p, g.value(), where);
      }
    } else {
      const Field* field = nullptr;
      for (const Field& f : fields())
        if (!*f.group && key == QLatin1String(f.key)) field = &f;
      if (!field) throw std::runtime_error(("unknown parameter " + key).toStdString());
      field->set(p, it.value(), dotted(field->group, key));
    }
  }
  return p;
}

EngineParameters loadPreset(const QString& nameOrPath) {
  const bool isName = !nameOrPath.contains(QLatin1Char('/')) && !nameOrPath.endsWith(QLatin1String(".json"));
  const QString path = isName ? QStringLiteral(":/eiha/presets/%1.json").arg(nameOrPath) : nameOrPath;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    if (isName) {
      QStringList names;
      for (const auto& n : EngineParameters::presetNames()) names << QString::fromStdString(n);
      throw std::runtime_error(("unknown condition preset '" + nameOrPath + "' (known: " + names.join(", ") + ")")
                                   .toStdString());
    }
    throw std::runtime_error(("cannot read parameter file " + path + ": " + file.errorString()).toStdString());
  }
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
  if (error.error != QJsonParseError::NoError || !doc.isObject())
    throw std::runtime_error(("parameter file " + path + " is not a JSON object: " + error.errorString() +
                              " at offset " + QString::number(error.offset))
                                 .toStdString());
  try {
    return parametersFromJson(doc.object());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.toStdString() + ": " + e.what());
  }
}

void saveParameters(const EngineParameters& parameters, const QString& path) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    throw std::runtime_error(("cannot write " + path + ": " + file.errorString()).toStdString());
  file.write(QJsonDocument(parametersToJson(parameters)).toJson(QJsonDocument::Indented));
  if (!file.commit()) throw std::runtime_error(("cannot write " + path + ": " + file.errorString()).toStdString());
}

}  // namespace eiha::app
