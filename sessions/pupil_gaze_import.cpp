#include "sessions/pupil_gaze_import.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <stdexcept>

#include "sessions/csv_table.h"
#include "sessions/event_dao.h"
#include "sessions/sql_util.h"
#include "sessions/trial_dao.h"

namespace eiha::sessions {

PupilGazeImport::Result PupilGazeImport::importInto(int64_t trialId, const std::string& path, const Options& options) {
  TrialDao(db_.connection()).get(trialId);
  EventDao events(db_.connection());
  double origin_s = 0;
  if (options.pupilTimeAtTrialStart_s) {
    origin_s = *options.pupilTimeAtTrialStart_s;
  } else {
    const auto sync = events.events(trialId, "pupil_sync");
    if (sync.empty())
      throw std::runtime_error("cannot place " + path + " on the trial clock: trial " + std::to_string(trialId) +
                               " has no pupil_sync event; give the Pupil time at trial start");
    const QJsonObject detail = QJsonDocument::fromJson(QByteArray::fromStdString(sync.front().detailJson)).object();
    if (!detail.contains("pupil_time_s")) throw std::runtime_error("the pupil_sync event has no pupil_time_s");
    origin_s = detail.value("pupil_time_s").toDouble() - sync.front().t_ms / 1000.0;
  }
  const CsvTable table = CsvTable::read(path);
  const size_t ts = table.requireColumn("gaze_timestamp", path), conf = table.requireColumn("confidence", path),
               x = table.requireColumn("norm_pos_x", path), y = table.requireColumn("norm_pos_y", path);
  const auto world = table.column("world_index");
  struct Gaze {
    int64_t t_ms;
    double x, y, confidence;
    std::optional<int64_t> worldIndex;
  };
  std::vector<Gaze> samples;
  Result result;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const auto& r = table.rows[i];
    const int line = table.rowLines[i];
    const double t = CsvTable::parseNumber(r[ts], path, line, "gaze_timestamp");
    const double c = CsvTable::parseNumber(r[conf], path, line, "confidence");
    const double gx = CsvTable::parseNumber(r[x], path, line, "norm_pos_x");
    const double gy = CsvTable::parseNumber(r[y], path, line, "norm_pos_y");
    std::optional<int64_t> w;
    if (world && !r[*world].empty()) w = CsvTable::parseInteger(r[*world], path, line, "world_index");
    if (!std::isfinite(t))
      throw std::runtime_error(path + ": line " + std::to_string(line) + ": gaze_timestamp is not finite");
    if (c < options.minConfidence || std::isnan(c)) {
      ++result.skippedLowConfidence;
      continue;
    }
    const int64_t t_ms = std::llround((t - origin_s) * 1000.0);
    if (t_ms < 0) {
      ++result.skippedBeforeStart;
      continue;
    }
    samples.push_back({t_ms, gx, gy, c, w});
  }
  WriteTransaction transaction(db_.connection());
  for (const Gaze& g : samples) {
    QJsonObject detail{{"x", g.x}, {"y", g.y}, {"confidence", g.confidence}, {"source", "pupil_player"}};
    if (g.worldIndex) detail["world_index"] = static_cast<qint64>(*g.worldIndex);
    events.insert(trialId, g.t_ms, "gaze", g.x, QJsonDocument(detail).toJson(QJsonDocument::Compact).toStdString());
  }
  transaction.commit();
  result.imported = static_cast<int64_t>(samples.size());
  return result;
}

}  // namespace eiha::sessions
