#pragma once

#include <QSqlDatabase>
#include <QSqlQuery>
#include <vector>

#include "sessions/records.h"

namespace eiha::sessions {

/// The `frame` and `neighbour` tables. raw is stored as little-endian float32
/// per variable in layout order, quantised as one byte per variable.
/// Holds prepared statements; connection's thread only.
class FrameDao {
 public:
  explicit FrameDao(QSqlDatabase& db);
  void insert(int64_t trialId, const FrameRow& frame);
  void insertNeighbour(int64_t trialId, const NeighbourRow& neighbour);

  /// Frames of a trial in step order (steps in [fromStep, toStep]).
  std::vector<FrameRow> frames(int64_t trialId, int64_t fromStep = 0, int64_t toStep = INT64_MAX);
  std::vector<NeighbourRow> neighbours(int64_t trialId);
  int64_t frameCount(int64_t trialId);

  static QByteArray encodeRaw(const std::vector<float>& raw);
  static std::vector<float> decodeRaw(const QByteArray& blob);

 private:
  QSqlDatabase& db_;
  QSqlQuery insertFrame_;
  QSqlQuery insertNeighbour_;
};

}  // namespace eiha::sessions
