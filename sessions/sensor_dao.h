#pragma once

#include <QSqlDatabase>

#include "core/sensor_layout.h"

namespace eiha::sessions {

/// The `sensor` table: the layout a trial ran with. Connection's thread only.
class SensorDao {
 public:
  explicit SensorDao(QSqlDatabase& db) : db_(db) {}
  void insertLayout(int64_t trialId, const core::SensorLayout& layout);
  /// The trial's layout (empty when none was recorded).
  core::SensorLayout layout(int64_t trialId);

 private:
  QSqlDatabase& db_;
};

}  // namespace eiha::sessions
