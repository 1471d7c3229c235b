#include "sessions/event_dao.h"

#include <QVariant>

#include "sessions/sql_util.h"

namespace eiha::sessions {

EventDao::EventDao(QSqlDatabase& db) : db_(db), insert_(db) {
  insert_.prepare("INSERT INTO event(trial_id, t_ms, kind, value, detail) VALUES (?, ?, ?, ?, ?)");
}

int64_t EventDao::insert(int64_t trialId, int64_t t_ms, const std::string& kind, double value,
                         const std::string& detailJson) {
  insert_.bindValue(0, qlonglong(trialId));
  insert_.bindValue(1, qlonglong(t_ms));
  insert_.bindValue(2, qs(kind));
  insert_.bindValue(3, value);
  insert_.bindValue(4, qs(detailJson.empty() ? "{}" : detailJson));
  execOrThrow(insert_, "inserting an event");
  return insert_.lastInsertId().toLongLong();
}

std::vector<EventRow> EventDao::events(int64_t trialId, const std::string& kind) {
  QSqlQuery q(db_);
  q.setForwardOnly(true);
  q.prepare(
      "SELECT id, t_ms, kind, value, detail FROM event WHERE trial_id = ? AND (? = '' OR kind = ?) "
      "ORDER BY t_ms, id");
  q.addBindValue(qlonglong(trialId));
  q.addBindValue(qs(kind));
  q.addBindValue(qs(kind));
  execOrThrow(q, "reading events");
  std::vector<EventRow> rows;
  while (q.next())
    rows.push_back({q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toString().toStdString(),
                    q.value(3).toDouble(), q.value(4).toString().toStdString()});
  return rows;
}

}  // namespace eiha::sessions
