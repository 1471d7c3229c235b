#include "sessions/boris_import.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "sessions/annotation_import.h"
#include "sessions/boris_export.h"
#include "sessions/sql_util.h"

namespace eiha::sessions {

std::vector<AnnotationRow> BorisImport::parse(const std::string& path, const std::string& observationId) {
  QFile file(qs(path));
  if (!file.open(QIODevice::ReadOnly)) throw ImportError(path, 0, "cannot read: " + file.errorString().toStdString());
  const QByteArray bytes = file.readAll();
  QJsonParseError error;
  const QJsonDocument document = QJsonDocument::fromJson(bytes, &error);
  if (error.error != QJsonParseError::NoError) {
    const int line = 1 + static_cast<int>(std::count(bytes.begin(), bytes.begin() + error.offset, '\n'));
    throw ImportError(path, line, "not a BORIS project (JSON: " + error.errorString().toStdString() + ")");
  }
  const QJsonObject project = document.object();
  if (!project.contains("observations") || !project.value("observations").isObject())
    throw ImportError(path, 0, "not a BORIS project (no \"observations\")");
  const QJsonObject observations = project.value("observations").toObject();
  QString chosen = qs(observationId);
  if (chosen.isEmpty()) {
    if (observations.size() != 1) {
      std::string ids;
      for (const QString& id : observations.keys()) ids += (ids.empty() ? "" : ", ") + id.toStdString();
      throw ImportError(path, 0,
                        "the project has " + std::to_string(observations.size()) +
                            " observations; name the one to import (" + (ids.empty() ? "none" : ids) + ")");
    }
    chosen = observations.keys().front();
  }
  if (!observations.contains(chosen))
    throw ImportError(path, 0, "the project has no observation '" + chosen.toStdString() + "'");
  std::map<std::string, bool> isPoint;  // behaviour code -> point event
  const QJsonObject behaviours = project.value("behaviors_conf").toObject();
  for (const QString& k : behaviours.keys()) {
    const QJsonObject b = behaviours.value(k).toObject();
    isPoint[b.value("code").toString().toStdString()] = b.value("type").toString().contains("Point");
  }
  const bool ours = project.value("project_description").toString() == "Exported by EIHA Workbench";
  const QJsonArray events = observations.value(chosen).toObject().value("events").toArray();
  const std::string where = "observation '" + chosen.toStdString() + "', event ";

  std::vector<AnnotationRow> rows;
  std::map<std::pair<std::string, std::string>, size_t> open;  // (subject, code) -> row of its open state event
  for (qsizetype i = 0; i < events.size(); ++i) {
    const QJsonArray e = events.at(i).toArray();
    // The upper bound keeps the time in milliseconds far inside int64 (1e9 s is 31 years).
    constexpr double kLatest_s = 1e9;
    if (e.size() < 3 || !e.at(0).isDouble() || !std::isfinite(e.at(0).toDouble()) || e.at(0).toDouble() < 0 ||
        e.at(0).toDouble() > kLatest_s)
      throw ImportError(path, 0,
                        where + std::to_string(i) + ": expected [time_s from 0 to 1e9, subject, code, ...]");
    const std::string subject = e.at(1).toString().toStdString(), code = e.at(2).toString().toStdString();
    if (code.empty()) throw ImportError(path, 0, where + std::to_string(i) + ": no behaviour code");
    if (ours && (subject == BorisExport::kRobotSubject || subject == BorisExport::kPartnerSubject)) continue;
    const int64_t t_ms = std::llround(e.at(0).toDouble() * 1000.0);
    const std::string comment = e.size() > 4 ? e.at(4).toString().toStdString() : "";
    auto known = isPoint.find(code);
    if (known == isPoint.end())
      throw ImportError(path, 0, where + std::to_string(i) + ": behaviour '" + code + "' is not in behaviors_conf");
    const auto key = std::make_pair(subject, code);
    auto started = open.find(key);
    if (!known->second && started != open.end()) {
      const AnnotationRow& start = rows[started->second];
      if (t_ms < start.start_ms)
        throw ImportError(path, 0,
                          where + std::to_string(i) + ": state event '" + code + "' of '" + subject + "' stopped at " +
                              std::to_string(t_ms / 1000.0) + " s, before its start at " +
                              std::to_string(start.start_ms / 1000.0) + " s (events must be in time order)");
      rows[started->second].end_ms = t_ms;
      open.erase(started);
      continue;
    }
    AnnotationRow a;
    a.coder = subject;
    a.tier = code;
    a.label = code;
    a.start_ms = t_ms;
    a.end_ms = t_ms;
    a.comment = comment;
    rows.push_back(a);
    if (!known->second) open[key] = rows.size() - 1;
  }
  if (!open.empty()) {
    const AnnotationRow& a = rows[open.begin()->second];
    throw ImportError(path, 0,
                      "observation '" + chosen.toStdString() + "': state event '" + a.label + "' of '" + a.coder +
                          "' started at " + std::to_string(a.start_ms / 1000.0) + " s is never stopped");
  }
  return rows;
}

ImportResult BorisImport::importInto(int64_t trialId, const std::string& path, const ImportOptions& options,
                                     const std::string& observation) {
  std::vector<AnnotationRow> rows = parse(path, observation);
  if (!options.coder.empty())
    for (AnnotationRow& a : rows) a.coder = options.coder;
  return storeImportedAnnotations(db_, trialId, "boris", path, std::move(rows), options);
}

}  // namespace eiha::sessions
