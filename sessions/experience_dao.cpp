#include "sessions/experience_dao.h"

#include <QVariant>

#include "sessions/sql_util.h"

namespace eiha::sessions {

ExperienceDao::ExperienceDao(QSqlDatabase& db) : db_(db), insert_(db), merged_(db), forgotten_(db), update_(db) {
  insert_.prepare(
      "INSERT INTO experience(trial_id, id, created_step, value, value_step, mass, action_counts) "
      "VALUES (?, ?, ?, ?, ?, 0, ?) ON CONFLICT DO NOTHING");
  merged_.prepare("UPDATE experience SET merged_into = ?, merged_at_step = ? WHERE trial_id = ? AND id = ?");
  forgotten_.prepare("UPDATE experience SET forgotten_at_step = ? WHERE trial_id = ? AND id = ?");
  update_.prepare(
      "UPDATE experience SET value = ?, mass = ?, action_counts = ?, value_step = ? "
      "WHERE trial_id = ? AND id = ? AND value_step <= ?");
}

void ExperienceDao::insertCreated(int64_t trialId, int64_t id, int64_t createdStep, double value) {
  insert_.bindValue(0, qlonglong(trialId));
  insert_.bindValue(1, qlonglong(id));
  insert_.bindValue(2, qlonglong(createdStep));
  insert_.bindValue(3, value);
  insert_.bindValue(4, qlonglong(createdStep));
  insert_.bindValue(5, qs(actionCountsToJson({})));
  execOrThrow(insert_, "inserting an experience");
}

void ExperienceDao::markMerged(int64_t trialId, int64_t id, int64_t into, int64_t step) {
  merged_.bindValue(0, qlonglong(into));
  merged_.bindValue(1, qlonglong(step));
  merged_.bindValue(2, qlonglong(trialId));
  merged_.bindValue(3, qlonglong(id));
  execOrThrow(merged_, "marking an experience merged");
}

void ExperienceDao::markForgotten(int64_t trialId, int64_t id, int64_t step) {
  forgotten_.bindValue(0, qlonglong(step));
  forgotten_.bindValue(1, qlonglong(trialId));
  forgotten_.bindValue(2, qlonglong(id));
  execOrThrow(forgotten_, "marking an experience forgotten");
}

void ExperienceDao::updateState(int64_t trialId, int64_t id, double value, int64_t mass, const ActionCounts& counts,
                                int64_t step) {
  update_.bindValue(0, value);
  update_.bindValue(1, qlonglong(mass));
  update_.bindValue(2, qs(actionCountsToJson(counts)));
  update_.bindValue(3, qlonglong(step));
  update_.bindValue(4, qlonglong(trialId));
  update_.bindValue(5, qlonglong(id));
  update_.bindValue(6, qlonglong(step));
  execOrThrow(update_, "updating an experience");
}

void ExperienceDao::upsert(int64_t trialId, const ExperienceRow& row) {
  QSqlQuery q(db_);
  q.prepare(
      "INSERT INTO experience(trial_id, id, created_step, value, value_step, mass, action_counts, "
      "merged_into, merged_at_step, forgotten_at_step) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?) "
      "ON CONFLICT (trial_id, id) DO UPDATE SET created_step = excluded.created_step, value = excluded.value, "
      "value_step = excluded.value_step, mass = excluded.mass, action_counts = excluded.action_counts, "
      "merged_into = excluded.merged_into, merged_at_step = excluded.merged_at_step, "
      "forgotten_at_step = excluded.forgotten_at_step");
  q.addBindValue(qlonglong(trialId));
  q.addBindValue(qlonglong(row.id));
  q.addBindValue(qlonglong(row.createdStep));
  q.addBindValue(row.value);
  q.addBindValue(qlonglong(row.valueStep));
  q.addBindValue(qlonglong(row.mass));
  q.addBindValue(qs(actionCountsToJson(row.actionCounts)));
  q.addBindValue(toVariant(row.mergedInto));
  q.addBindValue(toVariant(row.mergedAtStep));
  q.addBindValue(toVariant(row.forgottenAtStep));
  execOrThrow(q, "writing an experience");
}

std::vector<ExperienceRow> ExperienceDao::experiences(int64_t trialId) {
  QSqlQuery q(db_);
  q.prepare(
      "SELECT id, created_step, value, value_step, mass, action_counts, merged_into, merged_at_step, "
      "forgotten_at_step FROM experience WHERE trial_id = ? ORDER BY id");
  q.addBindValue(qlonglong(trialId));
  execOrThrow(q, "reading experiences");
  std::vector<ExperienceRow> rows;
  while (q.next()) {
    ExperienceRow r;
    r.id = q.value(0).toLongLong();
    r.createdStep = q.value(1).toLongLong();
    r.value = q.value(2).toDouble();
    r.valueStep = q.value(3).toLongLong();
    r.mass = q.value(4).toLongLong();
    r.actionCounts = actionCountsFromJson(q.value(5).toString().toStdString());
    r.mergedInto = optionalInt(q.value(6));
    r.mergedAtStep = optionalInt(q.value(7));
    r.forgottenAtStep = optionalInt(q.value(8));
    rows.push_back(r);
  }
  return rows;
}

}  // namespace eiha::sessions
