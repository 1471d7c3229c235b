#include "sessions/sensor_dao.h"

#include <QSqlQuery>
#include <QVariant>

#include "sessions/sql_util.h"

namespace eiha::sessions {

void SensorDao::insertLayout(int64_t trialId, const core::SensorLayout& layout) {
  QSqlQuery q(db_);
  q.prepare("INSERT INTO sensor(trial_id, idx, name, group_name, lo, hi, bins) VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (size_t i = 0; i < layout.size(); ++i) {
    const core::SensorVariable& v = layout[i];
    q.addBindValue(qlonglong(trialId));
    q.addBindValue(qlonglong(i));
    q.addBindValue(qs(v.name));
    q.addBindValue(qs(v.group));
    q.addBindValue(v.lo);
    q.addBindValue(v.hi);
    q.addBindValue(v.bins);
    execOrThrow(q, "inserting the sensor layout");
  }
}

core::SensorLayout SensorDao::layout(int64_t trialId) {
  QSqlQuery q(db_);
  q.prepare("SELECT name, group_name, lo, hi, bins FROM sensor WHERE trial_id = ? ORDER BY idx");
  q.addBindValue(qlonglong(trialId));
  execOrThrow(q, "reading the sensor layout");
  std::vector<core::SensorVariable> variables;
  while (q.next())
    variables.push_back({q.value(0).toString().toStdString(), q.value(1).toString().toStdString(),
                         q.value(2).toDouble(), q.value(3).toDouble(), q.value(4).toInt()});
  return core::SensorLayout(std::move(variables));
}

}  // namespace eiha::sessions
