#include "sessions/trial_csv.h"

#include <QJsonDocument>

#include "sessions/annotation_dao.h"
#include "sessions/annotation_import.h"
#include "sessions/csv_table.h"
#include "sessions/event_dao.h"
#include "sessions/experience_dao.h"
#include "sessions/frame_dao.h"
#include "sessions/sensor_dao.h"
#include "sessions/sql_util.h"
#include "sessions/trial_dao.h"

namespace eiha::sessions {
namespace {

std::string optionalText(const std::optional<int64_t>& v) { return v ? std::to_string(*v) : ""; }

}  // namespace

int64_t TrialCsv::exportFrames(int64_t trialId, const std::string& path) {
  TrialDao(db_.connection()).get(trialId);
  const core::SensorLayout layout = SensorDao(db_.connection()).layout(trialId);
  CsvTable table;
  table.header = {"step", "t_ms", "action", "reward", "attention", "hide_score", "drum_score", "experience_id"};
  for (const auto& v : layout.variables()) table.header.push_back(v.name);
  for (const FrameRow& f : FrameDao(db_.connection()).frames(trialId)) {
    std::vector<std::string> row = {
        std::to_string(f.step),        std::to_string(f.t_ms),        f.action,
        CsvTable::number(f.reward),    CsvTable::number(f.attention), CsvTable::number(f.hideScore),
        CsvTable::number(f.drumScore), optionalText(f.experienceId)};
    for (size_t v = 0; v < layout.size(); ++v) row.push_back(v < f.raw.size() ? CsvTable::number(f.raw[v]) : "");
    table.rows.push_back(std::move(row));
  }
  table.write(path);
  return static_cast<int64_t>(table.rows.size());
}

int64_t TrialCsv::exportEvents(int64_t trialId, const std::string& path) {
  TrialDao(db_.connection()).get(trialId);
  CsvTable table;
  table.header = {"t_ms", "kind", "value", "detail"};
  for (const EventRow& e : EventDao(db_.connection()).events(trialId))
    table.rows.push_back({std::to_string(e.t_ms), e.kind, CsvTable::number(e.value), e.detailJson});
  table.write(path);
  return static_cast<int64_t>(table.rows.size());
}

int64_t TrialCsv::exportAnnotations(int64_t trialId, const std::string& path) {
  TrialDao(db_.connection()).get(trialId);
  CsvTable table;
  table.header = {"id",     "coder",  "tier",       "label",       "start_ms",
                  "end_ms", "source", "created_at", "modified_at", "comment"};
  for (const AnnotationRow& a : AnnotationDao(db_.connection()).annotations(trialId))
    table.rows.push_back({std::to_string(a.id), a.coder, a.tier, a.label, std::to_string(a.start_ms),
                          std::to_string(a.end_ms), a.source, a.createdAt, a.modifiedAt, a.comment});
  table.write(path);
  return static_cast<int64_t>(table.rows.size());
}

int64_t TrialCsv::exportExperiences(int64_t trialId, const std::string& path) {
  TrialDao(db_.connection()).get(trialId);
  CsvTable table;
  table.header = {"id",   "created_step", "value",          "value_step",
                  "mass", "merged_into",  "merged_at_step", "forgotten_at_step"};
  for (core::ActionId action : core::ActionRepertoire::all())
    table.header.push_back("count_" + std::string(core::ActionRepertoire::name(action)));
  for (const ExperienceRow& e : ExperienceDao(db_.connection()).experiences(trialId)) {
    std::vector<std::string> row = {std::to_string(e.id),         std::to_string(e.createdStep),
                                    CsvTable::number(e.value),    std::to_string(e.valueStep),
                                    std::to_string(e.mass),       optionalText(e.mergedInto),
                                    optionalText(e.mergedAtStep), optionalText(e.forgottenAtStep)};
    for (uint32_t count : e.actionCounts) row.push_back(std::to_string(count));
    table.rows.push_back(std::move(row));
  }
  table.write(path);
  return static_cast<int64_t>(table.rows.size());
}

ImportResult TrialCsv::importAnnotations(int64_t trialId, const std::string& path, const ImportOptions& options) {
  TrialDao(db_.connection()).get(trialId);
  const CsvTable table = CsvTable::read(path);
  const size_t label = table.requireColumn("label", path), start = table.requireColumn("start_ms", path),
               end = table.requireColumn("end_ms", path);
  const auto coder = table.column("coder"), tier = table.column("tier"), comment = table.column("comment");
  std::vector<AnnotationRow> rows;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const auto& r = table.rows[i];
    const int line = table.rowLines[i];
    AnnotationRow a;
    a.label = r[label];
    if (a.label.empty()) throw ImportError(path, line, "empty label");
    a.tier = tier && !r[*tier].empty() ? r[*tier] : a.label;
    a.start_ms = CsvTable::parseInteger(r[start], path, line, "start_ms");
    a.end_ms = CsvTable::parseInteger(r[end], path, line, "end_ms");
    if (a.end_ms < a.start_ms || a.start_ms < 0)
      throw ImportError(path, line,
                        "end_ms " + std::to_string(a.end_ms) + " before start_ms " + std::to_string(a.start_ms) +
                            " (or negative time)");
    if (coder) a.coder = r[*coder];
    if (comment) a.comment = r[*comment];
    rows.push_back(a);
  }
  return storeImportedAnnotations(db_, trialId, "annotations-csv", path, std::move(rows), options);
}

int64_t TrialCsv::importEvents(int64_t trialId, const std::string& path) {
  TrialDao(db_.connection()).get(trialId);
  const CsvTable table = CsvTable::read(path);
  const size_t time = table.requireColumn("t_ms", path), kind = table.requireColumn("kind", path);
  const auto value = table.column("value"), detail = table.column("detail");
  std::vector<EventRow> rows;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const auto& r = table.rows[i];
    const int line = table.rowLines[i];
    EventRow e;
    e.t_ms = CsvTable::parseInteger(r[time], path, line, "t_ms");
    e.kind = r[kind];
    if (e.kind.empty()) throw std::runtime_error(path + ": line " + std::to_string(line) + ": empty kind");
    e.value = value && !r[*value].empty() ? CsvTable::parseNumber(r[*value], path, line, "value") : 0.0;
    e.detailJson = detail && !r[*detail].empty() ? r[*detail] : "{}";
    if (!QJsonDocument::fromJson(QByteArray::fromStdString(e.detailJson)).isObject())
      throw std::runtime_error(path + ": line " + std::to_string(line) + ": detail is not a JSON object");
    rows.push_back(e);
  }
  WriteTransaction transaction(db_.connection());
  EventDao dao(db_.connection());
  for (const EventRow& e : rows) dao.insert(trialId, e.t_ms, e.kind, e.value, e.detailJson);
  transaction.commit();
  return static_cast<int64_t>(rows.size());
}

}  // namespace eiha::sessions
