#include "sessions/annotation_dao.h"

#include <QSqlQuery>
#include <QVariant>
#include <stdexcept>

#include "sessions/sql_util.h"

namespace eiha::sessions {

int64_t AnnotationDao::insert(const AnnotationRow& a) {
  const std::string now = nowIso();
  QSqlQuery q(db_);
  q.prepare(
      "INSERT INTO annotation(trial_id, coder, tier, label, start_ms, end_ms, comment, source, import_id, "
      "created_at, modified_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  q.addBindValue(qlonglong(a.trialId));
  q.addBindValue(qs(a.coder));
  q.addBindValue(qs(a.tier));
  q.addBindValue(qs(a.label));
  q.addBindValue(qlonglong(a.start_ms));
  q.addBindValue(qlonglong(a.end_ms));
  q.addBindValue(qs(a.comment));
  q.addBindValue(qs(a.source));
  q.addBindValue(a.importId ? QVariant(qlonglong(*a.importId)) : QVariant());
  q.addBindValue(qs(a.createdAt.empty() ? now : a.createdAt));
  q.addBindValue(qs(a.modifiedAt.empty() ? now : a.modifiedAt));
  execOrThrow(q, "inserting an annotation");
  return q.lastInsertId().toLongLong();
}

void AnnotationDao::update(const AnnotationRow& a) {
  QSqlQuery q(db_);
  q.prepare(
      "UPDATE annotation SET coder = ?, tier = ?, label = ?, start_ms = ?, end_ms = ?, comment = ?, source = ?, "
      "modified_at = ? WHERE id = ?");
  q.addBindValue(qs(a.coder));
  q.addBindValue(qs(a.tier));
  q.addBindValue(qs(a.label));
  q.addBindValue(qlonglong(a.start_ms));
  q.addBindValue(qlonglong(a.end_ms));
  q.addBindValue(qs(a.comment));
  q.addBindValue(qs(a.source));
  q.addBindValue(qs(nowIso()));
  q.addBindValue(qlonglong(a.id));
  execOrThrow(q, "updating an annotation");
  if (q.numRowsAffected() != 1) throw std::runtime_error("no annotation " + std::to_string(a.id));
}

void AnnotationDao::remove(int64_t annotationId) {
  QSqlQuery q(db_);
  q.prepare("DELETE FROM annotation WHERE id = ?");
  q.addBindValue(qlonglong(annotationId));
  execOrThrow(q, "deleting an annotation");
}

std::vector<AnnotationRow> AnnotationDao::select(const QString& where, const QString& order,
                                                 const QVariantList& values) {
  QSqlQuery q(db_);
  q.prepare(
      "SELECT id, trial_id, coder, tier, label, start_ms, end_ms, comment, source, import_id, created_at, "
      "modified_at FROM annotation WHERE " +
      where + " ORDER BY " + order);
  for (const QVariant& v : values) q.addBindValue(v);
  execOrThrow(q, "reading annotations");
  std::vector<AnnotationRow> rows;
  while (q.next()) {
    AnnotationRow a;
    a.id = q.value(0).toLongLong();
    a.trialId = q.value(1).toLongLong();
    a.coder = q.value(2).toString().toStdString();
    a.tier = q.value(3).toString().toStdString();
    a.label = q.value(4).toString().toStdString();
    a.start_ms = q.value(5).toLongLong();
    a.end_ms = q.value(6).toLongLong();
    a.comment = q.value(7).toString().toStdString();
    a.source = q.value(8).toString().toStdString();
    a.importId = optionalInt(q.value(9));
    a.createdAt = q.value(10).toString().toStdString();
    a.modifiedAt = q.value(11).toString().toStdString();
    rows.push_back(a);
  }
  return rows;
}

std::vector<AnnotationRow> AnnotationDao::annotations(int64_t trialId) {
  return select("trial_id = ?", "tier, start_ms, id", {qlonglong(trialId)});
}

std::vector<AnnotationRow> AnnotationDao::annotationsByTime(int64_t trialId, const std::optional<std::string>& coder) {
  if (!coder) return select("trial_id = ?", "start_ms, end_ms, id", {qlonglong(trialId)});
  return select("trial_id = ? AND coder = ?", "start_ms, end_ms, id", {qlonglong(trialId), qs(*coder)});
}

std::optional<AnnotationRow> AnnotationDao::annotation(int64_t annotationId) {
  auto rows = select("id = ?", "id", {qlonglong(annotationId)});
  if (rows.empty()) return std::nullopt;
  return rows.front();
}

std::vector<std::string> AnnotationDao::coders(std::optional<int64_t> trialId) {
  QSqlQuery q(db_);
  q.prepare(QString("SELECT DISTINCT coder FROM annotation WHERE coder <> ''") + (trialId ? " AND trial_id = ?" : "") +
            " ORDER BY coder");
  if (trialId) q.addBindValue(qlonglong(*trialId));
  execOrThrow(q, "reading the coders of annotations");
  std::vector<std::string> names;
  while (q.next()) names.push_back(q.value(0).toString().toStdString());
  return names;
}

}  // namespace eiha::sessions
