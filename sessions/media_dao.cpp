#include "sessions/media_dao.h"

#include <QVariant>

#include "sessions/sql_util.h"

namespace eiha::sessions {

MediaDao::MediaDao(QSqlDatabase& db) : db_(db), insertFrame_(db) {
  insertFrame_.prepare("INSERT INTO media_frame(media_id, idx, t_ms) VALUES (?, ?, ?)");
}

int64_t MediaDao::insert(const MediaRow& m) {
  QSqlQuery q(db_);
  q.prepare(
      "INSERT INTO media(trial_id, kind, path, mime_type, width, height, nominal_fps) VALUES (?, ?, ?, ?, ?, ?, ?)");
  q.addBindValue(qlonglong(m.trialId));
  q.addBindValue(qs(m.kind));
  q.addBindValue(qs(m.path));
  q.addBindValue(qs(m.mimeType));
  q.addBindValue(toVariant(m.width));
  q.addBindValue(toVariant(m.height));
  q.addBindValue(toVariant(m.nominalFps));
  execOrThrow(q, "inserting a media file");
  return q.lastInsertId().toLongLong();
}

void MediaDao::setGeometry(int64_t mediaId, int width, int height, double nominalFps) {
  QSqlQuery q(db_);
  q.prepare("UPDATE media SET width = ?, height = ?, nominal_fps = ? WHERE id = ?");
  q.addBindValue(width);
  q.addBindValue(height);
  q.addBindValue(nominalFps);
  q.addBindValue(qlonglong(mediaId));
  execOrThrow(q, "updating a media file");
}

void MediaDao::insertFrame(int64_t mediaId, int64_t index, int64_t t_ms) {
  insertFrame_.bindValue(0, qlonglong(mediaId));
  insertFrame_.bindValue(1, qlonglong(index));
  insertFrame_.bindValue(2, qlonglong(t_ms));
  execOrThrow(insertFrame_, "inserting a media frame");
}

std::vector<MediaRow> MediaDao::media(int64_t trialId) {
  QSqlQuery q(db_);
  q.prepare(
      "SELECT id, trial_id, kind, path, mime_type, width, height, nominal_fps FROM media WHERE trial_id = ? ORDER BY "
      "id");
  q.addBindValue(qlonglong(trialId));
  execOrThrow(q, "reading media");
  std::vector<MediaRow> rows;
  while (q.next()) {
    MediaRow m;
    m.id = q.value(0).toLongLong();
    m.trialId = q.value(1).toLongLong();
    m.kind = q.value(2).toString().toStdString();
    m.path = q.value(3).toString().toStdString();
    m.mimeType = q.value(4).toString().toStdString();
    if (!q.value(5).isNull()) m.width = q.value(5).toInt();
    if (!q.value(6).isNull()) m.height = q.value(6).toInt();
    m.nominalFps = optionalDouble(q.value(7));
    rows.push_back(m);
  }
  return rows;
}

std::vector<int64_t> MediaDao::frameTimes(int64_t mediaId) {
  QSqlQuery q(db_);
  q.prepare("SELECT t_ms FROM media_frame WHERE media_id = ? ORDER BY idx");
  q.addBindValue(qlonglong(mediaId));
  execOrThrow(q, "reading media frames");
  std::vector<int64_t> times;
  while (q.next()) times.push_back(q.value(0).toLongLong());
  return times;
}

}  // namespace eiha::sessions
