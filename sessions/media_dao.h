#pragma once

#include <QSqlDatabase>
#include <QSqlQuery>
#include <vector>

#include "sessions/records.h"

namespace eiha::sessions {

/// The `media` and `media_frame` tables. Connection's thread only.
class MediaDao {
 public:
  explicit MediaDao(QSqlDatabase& db);
  int64_t insert(const MediaRow& media);
  void setGeometry(int64_t mediaId, int width, int height, double nominalFps);
  /// Frame `index` (0-based, in file order) of the media was captured at session time t_ms.
  void insertFrame(int64_t mediaId, int64_t index, int64_t t_ms);

  std::vector<MediaRow> media(int64_t trialId);
  /// t_ms of every frame, by index.
  std::vector<int64_t> frameTimes(int64_t mediaId);

 private:
  QSqlDatabase& db_;
  QSqlQuery insertFrame_;
};

}  // namespace eiha::sessions
