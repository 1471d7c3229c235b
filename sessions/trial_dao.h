#pragma once

#include <optional>
#include <vector>

#include <QSqlDatabase>

#include "sessions/records.h"

namespace eiha::sessions {

/// The `trial` table (all its SQL lives here). Connection's thread only.
class TrialDao {
 public:
  explicit TrialDao(QSqlDatabase& db) : db_(db) {}

  /// Inserts a running trial started now; returns its id. `recorderToken` names the recorder's liveness lock.
  int64_t insert(const TrialStart& start, const std::string& recorderToken);
  /// Ends a trial: status, outcome, ended_at = started_at + endedAt_ms.
  void finish(int64_t trialId, const TrialFinish& finish);
  /// Records why recording stopped early and sets the status (interrupted).
  void markFailed(int64_t trialId, const std::string& failure);
  void setNotes(int64_t trialId, const std::string& notes);

  std::optional<TrialRow> find(int64_t trialId);
  /// Throws std::runtime_error "no trial N in FILE" when absent.
  TrialRow get(int64_t trialId);
  std::vector<TrialRow> all();
  /// Every trial with its frame count and duration, in id order.
  std::vector<TrialSummary> summaries();

 private:
  QSqlDatabase& db_;
};

}  // namespace eiha::sessions
