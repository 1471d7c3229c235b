#include "sessions/trial_dao.h"

#include <QDateTime>
#include <QSqlQuery>
#include <QVariant>
#include <stdexcept>

#include "sessions/sql_util.h"

namespace eiha::sessions {
namespace {

const char* kColumns =
    "id, study, participant, condition, parameters, seed, sources, started_at, ended_at, status, outcome, notes, "
    "failure";

TrialRow readRow(const QSqlQuery& q) {
  TrialRow row;
  row.id = q.value(0).toLongLong();
  row.study = q.value(1).toString().toStdString();
  row.participant = q.value(2).toString().toStdString();
  row.condition = q.value(3).toString().toStdString();
  row.parametersJson = q.value(4).toString().toStdString();
  row.seed = q.value(5).toString().toULongLong();
  row.sourcesJson = q.value(6).toString().toStdString();
  row.startedAt = q.value(7).toString().toStdString();
  row.endedAt = optionalString(q.value(8));
  row.status = q.value(9).toString().toStdString();
  row.outcomeJson = optionalString(q.value(10));
  row.notes = q.value(11).toString().toStdString();
  row.failure = optionalString(q.value(12));
  return row;
}

}  // namespace

int64_t TrialDao::insert(const TrialStart& start, const std::string& recorderToken) {
  QSqlQuery q(db_);
  q.prepare(
      "INSERT INTO trial(study, participant, condition, parameters, seed, sources, started_at, status, notes, "
      "recorder_token) VALUES (?, ?, ?, ?, ?, ?, ?, 'running', ?, ?)");
  q.addBindValue(qs(start.study));
  q.addBindValue(qs(start.participant));
  q.addBindValue(qs(start.condition));
  q.addBindValue(qs(start.parametersJson.empty() ? "{}" : start.parametersJson));
  q.addBindValue(QString::number(start.seed));
  q.addBindValue(qs(start.sourcesJson.empty() ? "{}" : start.sourcesJson));
  q.addBindValue(qs(nowIso()));
  q.addBindValue(qs(start.notes));
  q.addBindValue(qs(recorderToken));
  execOrThrow(q, "inserting the trial");
  return q.lastInsertId().toLongLong();
}

void TrialDao::finish(int64_t trialId, const TrialFinish& finish) {
  const TrialRow row = get(trialId);
  const QDateTime started = QDateTime::fromString(qs(row.startedAt), Qt::ISODateWithMs);
  QSqlQuery q(db_);
  q.prepare("UPDATE trial SET status = ?, outcome = ?, ended_at = ? WHERE id = ?");
  q.addBindValue(qs(finish.status));
  q.addBindValue(finish.outcomeJson.empty() ? QVariant() : QVariant(qs(finish.outcomeJson)));
  q.addBindValue(started.addMSecs(finish.endedAt_ms).toString(Qt::ISODateWithMs));
  q.addBindValue(qlonglong(trialId));
  execOrThrow(q, "ending the trial");
}

void TrialDao::markFailed(int64_t trialId, const std::string& failure) {
  QSqlQuery q(db_);
  q.prepare("UPDATE trial SET status = 'interrupted', failure = ? WHERE id = ?");
  q.addBindValue(qs(failure));
  q.addBindValue(qlonglong(trialId));
  execOrThrow(q, "marking the trial interrupted");
}

void TrialDao::setNotes(int64_t trialId, const std::string& notes) {
  QSqlQuery q(db_);
  q.prepare("UPDATE trial SET notes = ? WHERE id = ?");
  q.addBindValue(qs(notes));
  q.addBindValue(qlonglong(trialId));
  execOrThrow(q, "updating the notes");
}

std::optional<TrialRow> TrialDao::find(int64_t trialId) {
  QSqlQuery q(db_);
  q.prepare(QString("SELECT %1 FROM trial WHERE id = ?").arg(kColumns));
  q.addBindValue(qlonglong(trialId));
  execOrThrow(q, "reading the trial");
  if (!q.next()) return std::nullopt;
  return readRow(q);
}

TrialRow TrialDao::get(int64_t trialId) {
  auto row = find(trialId);
  if (!row) throw std::runtime_error("no trial " + std::to_string(trialId) + " in " + db_.databaseName().toStdString());
  return *row;
}

std::vector<TrialRow> TrialDao::all() {
  QSqlQuery q(db_);
  q.prepare(QString("SELECT %1 FROM trial ORDER BY id").arg(kColumns));
  execOrThrow(q, "listing trials");
  std::vector<TrialRow> rows;
  while (q.next()) rows.push_back(readRow(q));
  return rows;
}

std::vector<TrialSummary> TrialDao::summaries() {
  std::vector<TrialSummary> result;
  for (TrialRow& row : all()) {
    TrialSummary summary;
    QSqlQuery q(db_);
    q.prepare("SELECT count(*), max(t_ms) FROM frame WHERE trial_id = ?");
    q.addBindValue(qlonglong(row.id));
    execOrThrow(q, "counting frames");
    std::optional<int64_t> lastFrame_ms;
    if (q.next()) {
      summary.steps = q.value(0).toLongLong();
      lastFrame_ms = optionalInt(q.value(1));
    }
    const QDateTime started = QDateTime::fromString(qs(row.startedAt), Qt::ISODateWithMs);
    if (row.endedAt) {
      const QDateTime ended = QDateTime::fromString(qs(*row.endedAt), Qt::ISODateWithMs);
      if (started.isValid() && ended.isValid()) summary.duration_ms = started.msecsTo(ended);
    }
    if (!summary.duration_ms) summary.duration_ms = lastFrame_ms;
    summary.trial = std::move(row);
    result.push_back(std::move(summary));
  }
  return result;
}

}  // namespace eiha::sessions
