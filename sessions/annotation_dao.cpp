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
      "INSERT INTO annotation(trial_id, coder, tier, label, start_ms, end_ms, source, created_at, modified_at) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
  q.addBindValue(qlonglong(a.trialId));
  q.addBindValue(qs(a.coder));
  q.addBindValue(qs(a.tier));
  q.addBindValue(qs(a.label));
  q.addBindValue(qlonglong(a.start_ms));
  q.addBindValue(qlonglong(a.end_ms));
  q.addBindValue(qs(a.source));
  q.addBindValue(qs(a.createdAt.empty() ? now : a.createdAt));
  q.addBindValue(qs(a.modifiedAt.empty() ? now : a.modifiedAt));
  execOrThrow(q, "inserting an annotation");
  return q.lastInsertId().toLongLong();
}

void AnnotationDao::update(const AnnotationRow& a) {
  QSqlQuery q(db_);
  q.prepare(
      "UPDATE annotation SET coder = ?, tier = ?, label = ?, start_ms = ?, end_ms = ?, source = ?, modified_at = ? "
      "WHERE id = ?");
  q.addBindValue(qs(a.coder));
  q.addBindValue(qs(a.tier));
  q.addBindValue(qs(a.label));
  q.addBindValue(qlonglong(a.start_ms));
  q.addBindValue(qlonglong(a.end_ms));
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

std::vector<AnnotationRow> AnnotationDao::annotations(int64_t trialId) {
  QSqlQuery q(db_);
  q.prepare(
      "SELECT id, trial_id, coder, tier, label, start_ms, end_ms, source, created_at, modified_at FROM annotation "
      "WHERE trial_id = ? ORDER BY tier, start_ms, id");
  q.addBindValue(qlonglong(trialId));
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
    a.source = q.value(7).toString().toStdString();
    a.createdAt = q.value(8).toString().toStdString();
    a.modifiedAt = q.value(9).toString().toStdString();
    rows.push_back(a);
  }
  return rows;
}

}  // namespace eiha::sessions
