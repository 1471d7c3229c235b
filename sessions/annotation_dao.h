#pragma once

#include <QSqlDatabase>
#include <optional>
#include <string>
#include <vector>

#include "sessions/records.h"

namespace eiha::sessions {

/// The `annotation` table: coded intervals (coder, tier, label, start/end ms,
/// comment, source, import). Connection's thread only.
class AnnotationDao {
 public:
  explicit AnnotationDao(QSqlDatabase& db) : db_(db) {}
  /// Inserts; created_at / modified_at default to now. Returns the new id.
  int64_t insert(const AnnotationRow& annotation);
  /// Updates tier, label, times, coder, comment and source; modified_at = now.
  /// Throws std::runtime_error when there is no annotation annotation.id.
  void update(const AnnotationRow& annotation);
  void remove(int64_t annotationId);
  /// Annotations of a trial ordered by tier, start, id.
  std::vector<AnnotationRow> annotations(int64_t trialId);
  /// One coder's annotations of a trial (all coders when `coder` is nullopt) ordered by start, end, id.
  std::vector<AnnotationRow> annotationsByTime(int64_t trialId, const std::optional<std::string>& coder);
  /// One annotation; nullopt if there is none with that id.
  std::optional<AnnotationRow> annotation(int64_t annotationId);
  /// Distinct non-empty coders of a trial's annotations (every trial when trialId is nullopt), sorted.
  std::vector<std::string> coders(std::optional<int64_t> trialId);

 private:
  std::vector<AnnotationRow> select(const QString& where, const QString& order, const QVariantList& values);
  QSqlDatabase& db_;
};

}  // namespace eiha::sessions
