#include "devices/action_library.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <stdexcept>

namespace eiha::devices {

namespace {

using eiha::core::ActionId;
using eiha::core::ActionRepertoire;

[[noreturn]] void fail(const std::string& origin, const std::string& problem) {
  throw std::runtime_error("action definitions " + origin + ": " + problem);
}

int jointIndex(const std::string& origin, const QString& name) {
  const auto& limits = eiha::core::icubJointLimits();
  for (size_t i = 0; i < limits.size(); ++i)
    if (limits[i].name == name.toStdString()) return static_cast<int>(i);
  fail(origin, "unknown joint '" + name.toStdString() + "'");
}

double checkedAngle(const std::string& origin, const std::string& where, int joint, const QJsonValue& value) {
  if (!value.isDouble())
    fail(origin, where + ": target of " + eiha::core::icubJointLimits()[joint].name + " is not a number");
  const double deg = value.toDouble();
  const auto& limit = eiha::core::icubJointLimits()[static_cast<size_t>(joint)];
  if (deg < limit.lo_deg || deg > limit.hi_deg)
    fail(origin, where + ": " + limit.name + " target " + std::to_string(deg) + " deg is outside [" +
                     std::to_string(limit.lo_deg) + ", " + std::to_string(limit.hi_deg) + "]");
  return deg;
}

}  // namespace

ActionLibrary ActionLibrary::fromJson(const QByteArray& json, const std::string& origin) {
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
  if (doc.isNull()) fail(origin, "not valid JSON: " + error.errorString().toStdString());
  const QJsonObject root = doc.object();
  if (root.value("format").toString() != "eiha-actions") fail(origin, "\"format\" is not \"eiha-actions\"");

  ActionLibrary library;
  library.blockTimeout_s_ = root.value("block_timeout_s").toDouble(5.0);
  if (library.blockTimeout_s_ <= 0) fail(origin, "block_timeout_s must be > 0");

  const auto& limits = eiha::core::icubJointLimits();
  const QJsonObject rest = root.value("rest_pose_deg").toObject();
  library.restPose_.assign(limits.size(), 0.0);
  for (size_t i = 0; i < limits.size(); ++i) {
    const QString name = QString::fromStdString(limits[i].name);
    if (!rest.contains(name)) fail(origin, "rest_pose_deg lacks joint " + limits[i].name);
    library.restPose_[i] = checkedAngle(origin, "rest_pose_deg", static_cast<int>(i), rest.value(name));
  }

  std::array<bool, eiha::core::kActionCount> seen{};
  for (const QJsonValue& entry : root.value("actions").toArray()) {
    const QJsonObject a = entry.toObject();
    const std::string name = a.value("name").toString().toStdString();
    const auto id = ActionRepertoire::parse(name);
    if (!id) fail(origin, "unknown action '" + name + "'");
    ActionDefinition def;
    def.action = *id;
    def.minDuration_s = a.value("duration_s").toDouble(0.0);
    if (def.minDuration_s < 0) fail(origin, name + ": duration_s must be >= 0");
    int blockNumber = 0;
    for (const QJsonValue& blockValue : a.value("blocks").toArray()) {
      ++blockNumber;
      const std::string where = name + " block " + std::to_string(blockNumber);
      const QJsonObject b = blockValue.toObject();
      ActionBlock block;
      block.drumContact = b.value("drum_contact").toBool(false);
      const double speed = b.value("speed_deg_s").toDouble(30.0);
      const QJsonObject speeds = b.value("speeds_deg_s").toObject();
      const QJsonObject targets = b.value("targets").toObject();
      if (targets.isEmpty()) fail(origin, where + " has no targets");
      for (auto it = targets.begin(); it != targets.end(); ++it) {
        const int joint = jointIndex(origin, it.key());
        JointTarget t;
        t.joint = joint;
        t.target_deg = checkedAngle(origin, where, joint, it.value());
        t.speed_deg_s = speeds.value(it.key()).toDouble(speed);
        if (t.speed_deg_s <= 0) fail(origin, where + ": speed of " + it.key().toStdString() + " must be > 0");
        block.targets.push_back(t);
      }
      def.blocks.push_back(std::move(block));
    }
    if (def.blocks.empty() && def.minDuration_s <= 0) fail(origin, name + " has neither blocks nor a duration");
    const auto index = static_cast<size_t>(ActionRepertoire::index(*id));
    if (seen[index]) fail(origin, "action '" + name + "' is defined twice");
    seen[index] = true;
    library.actions_[index] = std::move(def);
  }
  for (ActionId id : ActionRepertoire::all())
    if (!seen[static_cast<size_t>(ActionRepertoire::index(id))])
      fail(origin, "action '" + std::string(ActionRepertoire::name(id)) + "' is missing");
  return library;
}

ActionLibrary ActionLibrary::load(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw std::runtime_error("action definitions " + path.toStdString() + ": cannot open (" +
                             file.errorString().toStdString() + ")");
  return fromJson(file.readAll(), path.toStdString());
}

ActionLibrary ActionLibrary::loadProfile(const std::string& profile) {
  if (profile == "icub") return load(QStringLiteral(":/eiha/actions.json"));
  if (profile == "fast") return load(QStringLiteral(":/eiha/actions_fast.json"));
  throw std::runtime_error("unknown robot profile '" + profile + "' (known: icub, fast)");
}

}  // namespace eiha::devices
