#include "sessions/records.h"

#include <QDateTime>
#include <QJsonDocument>
#include <QJsonObject>
#include <stdexcept>

namespace eiha::sessions {

std::string actionCountsToJson(const ActionCounts& counts) {
  std::string json = "{";
  for (core::ActionId action : core::ActionRepertoire::all()) {
    if (json.size() > 1) json += ", ";
    json += "\"" + std::string(core::ActionRepertoire::name(action)) +
            "\": " + std::to_string(counts[core::ActionRepertoire::index(action)]);
  }
  return json + "}";
}

ActionCounts actionCountsFromJson(const std::string& json) {
  ActionCounts counts{};
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json), &error);
  if (!doc.isObject()) throw std::runtime_error("action counts are not a JSON object: " + json);
  const QJsonObject object = doc.object();
  for (auto it = object.begin(); it != object.end(); ++it) {
    auto action = core::ActionRepertoire::parse(it.key().toStdString());
    if (!action) throw std::runtime_error("unknown action '" + it.key().toStdString() + "' in action counts");
    counts[core::ActionRepertoire::index(*action)] = static_cast<uint32_t>(it.value().toInteger());
  }
  return counts;
}

std::string nowIso() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString(); }

}  // namespace eiha::sessions
