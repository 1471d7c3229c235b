#pragma once
// The study database of the importer fuzz targets.

#include <QSqlQuery>
#include <cstdint>

#include "fuzz/fuzz_support.h"
#include "sessions/database.h"
#include "sessions/trial_dao.h"

namespace eiha::fuzz {

/// A real study database (SQLite file in the scratch folder) with one trial;
/// clear() removes what an import inserted (and the record of the import, so the
/// next input is not refused as a duplicate) so the file stays small.
class FuzzStudy {
 public:
  FuzzStudy() {
    ensureQtApplication();
    db_.openOrThrow(scratchDir().filePath("study.sqlite").toStdString());
    trial_ = sessions::TrialDao(db_.connection()).insert({"fuzz", "P01", "stm", "{}", 1, "{}", ""}, "");
  }
  sessions::Database& db() { return db_; }
  int64_t trial() const { return trial_; }
  void clear() {
    QSqlQuery query(db_.connection());
    for (const char* table : {"annotation", "annotation_import", "event"}) {
      if (!query.exec(QStringLiteral("DELETE FROM %1 WHERE trial_id = %2").arg(table).arg(trial_))) __builtin_trap();
    }
  }

 private:
  sessions::Database db_;
  int64_t trial_ = 0;
};

}  // namespace eiha::fuzz
