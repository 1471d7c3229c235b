#pragma once

#include <QSqlDatabase>
#include <vector>

#include "sessions/records.h"

namespace eiha::sessions {

/// The `annotation` table: coded intervals (coder, tier, label, start/end ms).
/// Connection's thread only.
class AnnotationDao {
 public:
  explicit AnnotationDao(QSqlDatabase& db) : db_(db) {}
  /// Inserts; created_at / modified_at default to now. Returns the new id.
  int64_t insert(const AnnotationRow& annotation);
  /// Updates tier, label, times, coder and source; modified_at = now.
  void update(const AnnotationRow& annotation);
  void remove(int64_t annotationId);
  /// Annotations of a trial ordered by tier, start, id.
  std::vector<AnnotationRow> annotations(int64_t trialId);

 private:
  QSqlDatabase& db_;
};

}  // namespace eiha::sessions
