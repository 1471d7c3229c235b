#pragma once

#include <QSqlDatabase>
#include <QSqlQuery>
#include <vector>

#include "sessions/records.h"

namespace eiha::sessions {

/// The `event` table. Holds a prepared statement; connection's thread only.
class EventDao {
 public:
  explicit EventDao(QSqlDatabase& db);
  /// Inserts; an empty detail is stored as "{}". Returns the new row id.
  int64_t insert(int64_t trialId, int64_t t_ms, const std::string& kind, double value, const std::string& detailJson);
  /// Events of a trial in time order (then insertion order); `kind` empty = all kinds.
  std::vector<EventRow> events(int64_t trialId, const std::string& kind = "");

 private:
  QSqlDatabase& db_;
  QSqlQuery insert_;
};

}  // namespace eiha::sessions
