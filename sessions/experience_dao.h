#pragma once

#include <QSqlDatabase>
#include <QSqlQuery>
#include <vector>

#include "sessions/records.h"

namespace eiha::sessions {

/// The `experience` table, maintained from the agent's experience changes and
/// neighbour lists (see docs/schema.md). Holds prepared statements;
/// connection's thread only.
class ExperienceDao {
 public:
  explicit ExperienceDao(QSqlDatabase& db);
  /// A new experience (ignored if the id exists already).
  void insertCreated(int64_t trialId, int64_t id, int64_t createdStep, double value);
  void markMerged(int64_t trialId, int64_t id, int64_t into, int64_t step);
  void markForgotten(int64_t trialId, int64_t id, int64_t step);
  /// Value, mass and action counts as known at `step` (only if newer than what is stored).
  void updateState(int64_t trialId, int64_t id, double value, int64_t mass, const ActionCounts& counts, int64_t step);
  /// Inserts or replaces a whole row (imports, final states of experiences not seen before).
  void upsert(int64_t trialId, const ExperienceRow& row);

  std::vector<ExperienceRow> experiences(int64_t trialId);

 private:
  QSqlDatabase& db_;
  QSqlQuery insert_, merged_, forgotten_, update_;
};

}  // namespace eiha::sessions
