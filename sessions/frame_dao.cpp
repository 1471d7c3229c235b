#include "sessions/frame_dao.h"

#include <QVariant>
#include <bit>
#include <cstring>
#include <stdexcept>

#include "sessions/sql_util.h"

namespace eiha::sessions {

static_assert(std::endian::native == std::endian::little, "raw blobs are written in native = little-endian order");

FrameDao::FrameDao(QSqlDatabase& db) : db_(db), insertFrame_(db), insertNeighbour_(db) {
  insertFrame_.prepare(
      "INSERT INTO frame(trial_id, step, t_ms, raw, quantised, action, reward, attention, hide_score, drum_score, "
      "experience_id, current_experience_id, chosen_action, temperature) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  insertNeighbour_.prepare(
      "INSERT INTO neighbour(trial_id, step, rank, experience_id, distance, value, mass) VALUES (?, ?, ?, ?, ?, ?, ?)");
}

QByteArray FrameDao::encodeRaw(const std::vector<float>& raw) {
  return QByteArray(reinterpret_cast<const char*>(raw.data()), static_cast<qsizetype>(raw.size() * sizeof(float)));
}

std::vector<float> FrameDao::decodeRaw(const QByteArray& blob) {
  if (blob.size() % sizeof(float) != 0)
    throw std::runtime_error("raw frame blob of " + std::to_string(blob.size()) + " bytes is not float32 data");
  std::vector<float> raw(blob.size() / sizeof(float));
  std::memcpy(raw.data(), blob.constData(), blob.size());
  return raw;
}

void FrameDao::insert(int64_t trialId, const FrameRow& f) {
  QSqlQuery& q = insertFrame_;
  q.bindValue(0, qlonglong(trialId));
  q.bindValue(1, qlonglong(f.step));
  q.bindValue(2, qlonglong(f.t_ms));
  q.bindValue(3, encodeRaw(f.raw));
  q.bindValue(4, QByteArray(reinterpret_cast<const char*>(f.quantised.data()), qsizetype(f.quantised.size())));
  q.bindValue(5, qs(f.action));
  q.bindValue(6, f.reward);
  q.bindValue(7, f.attention);
  q.bindValue(8, f.hideScore);
  q.bindValue(9, f.drumScore);
  q.bindValue(10, f.experienceId ? QVariant(qlonglong(*f.experienceId)) : QVariant());
  q.bindValue(11, f.currentExperienceId ? QVariant(qlonglong(*f.currentExperienceId)) : QVariant());
  q.bindValue(12, toVariant(f.chosenAction));
  q.bindValue(13, toVariant(f.temperature));
  execOrThrow(q, "inserting a frame");
}

void FrameDao::insertNeighbour(int64_t trialId, const NeighbourRow& n) {
  QSqlQuery& q = insertNeighbour_;
  q.bindValue(0, qlonglong(trialId));
  q.bindValue(1, qlonglong(n.step));
  q.bindValue(2, n.rank);
  q.bindValue(3, qlonglong(n.experienceId));
  q.bindValue(4, n.distance);
  q.bindValue(5, n.value);
  q.bindValue(6, qlonglong(n.mass));
  execOrThrow(q, "inserting a neighbour");
}

std::vector<FrameRow> FrameDao::frames(int64_t trialId, int64_t fromStep, int64_t toStep) {
  QSqlQuery q(db_);
  q.setForwardOnly(true);
  q.prepare(
      "SELECT step, t_ms, raw, quantised, action, reward, attention, hide_score, drum_score, experience_id, "
      "current_experience_id, chosen_action, temperature FROM frame WHERE trial_id = ? AND step BETWEEN ? AND ? "
      "ORDER BY step");
  q.addBindValue(qlonglong(trialId));
  q.addBindValue(qlonglong(fromStep));
  q.addBindValue(qlonglong(toStep));
  execOrThrow(q, "reading frames");
  std::vector<FrameRow> rows;
  while (q.next()) {
    FrameRow f;
    f.step = q.value(0).toLongLong();
    f.t_ms = q.value(1).toLongLong();
    f.raw = decodeRaw(q.value(2).toByteArray());
    const QByteArray bins = q.value(3).toByteArray();
    f.quantised.assign(bins.begin(), bins.end());
    f.action = q.value(4).toString().toStdString();
    f.reward = q.value(5).toDouble();
    f.attention = q.value(6).toDouble();
    f.hideScore = q.value(7).toDouble();
    f.drumScore = q.value(8).toDouble();
    f.experienceId = optionalInt(q.value(9));
    f.currentExperienceId = optionalInt(q.value(10));
    f.chosenAction = optionalString(q.value(11));
    f.temperature = optionalDouble(q.value(12));
    rows.push_back(std::move(f));
  }
  return rows;
}

std::vector<NeighbourRow> FrameDao::neighbours(int64_t trialId) {
  QSqlQuery q(db_);
  q.setForwardOnly(true);
  q.prepare(
      "SELECT step, rank, experience_id, distance, value, mass FROM neighbour WHERE trial_id = ? ORDER BY step, rank");
  q.addBindValue(qlonglong(trialId));
  execOrThrow(q, "reading neighbours");
  std::vector<NeighbourRow> rows;
  while (q.next())
    rows.push_back({q.value(0).toLongLong(), q.value(1).toInt(), q.value(2).toLongLong(), q.value(3).toDouble(),
                    q.value(4).toDouble(), q.value(5).toLongLong()});
  return rows;
}

int64_t FrameDao::frameCount(int64_t trialId) {
  QSqlQuery q(db_);
  q.prepare("SELECT count(*) FROM frame WHERE trial_id = ?");
  q.addBindValue(qlonglong(trialId));
  execOrThrow(q, "counting frames");
  return q.next() ? q.value(0).toLongLong() : 0;
}

}  // namespace eiha::sessions
