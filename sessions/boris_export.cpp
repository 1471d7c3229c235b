#include "sessions/boris_export.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <algorithm>
#include <map>
#include <stdexcept>

#include "sessions/annotation_dao.h"
#include "sessions/event_dao.h"
#include "sessions/frame_dao.h"
#include "sessions/media_dao.h"
#include "sessions/sql_util.h"
#include "sessions/trial_dao.h"

namespace eiha::sessions {

int64_t BorisExport::exportTrial(int64_t trialId, const std::string& path) {
  const TrialRow trial = TrialDao(db_.connection()).get(trialId);
  const auto frames = FrameDao(db_.connection()).frames(trialId);
  const auto events = EventDao(db_.connection()).events(trialId);
  const auto annotations = AnnotationDao(db_.connection()).annotations(trialId);
  MediaDao mediaDao(db_.connection());
  std::vector<MediaRow> videos;
  for (const MediaRow& m : mediaDao.media(trialId))
    if (m.kind != "audio") videos.push_back(m);
  std::vector<int64_t> frameTimes = videos.empty() ? std::vector<int64_t>{} : mediaDao.frameTimes(videos.front().id);
  auto frameIndex = [&](int64_t t_ms) -> QJsonValue {
    if (frameTimes.empty()) return QString("NA");
    auto it = std::upper_bound(frameTimes.begin(), frameTimes.end(), t_ms);
    return static_cast<qint64>(it == frameTimes.begin() ? 0 : (it - frameTimes.begin()) - 1);
  };

  struct Coded {
    int64_t t_ms;
    std::string subject, code;
  };
  std::vector<Coded> coded;
  std::map<std::string, std::string> behaviours;  // code -> type
  // Robot actions: a state event starts and stops at the edges of each run.
  for (size_t i = 0; i < frames.size();) {
    size_t j = i;
    while (j < frames.size() && frames[j].action == frames[i].action) ++j;
    const int64_t end = j < frames.size() ? frames[j].t_ms : frames[j - 1].t_ms + 100;
    coded.push_back({frames[i].t_ms, "robot", frames[i].action});
    coded.push_back({end, "robot", frames[i].action});
    behaviours[frames[i].action] = "State event";
    i = j;
  }
  std::optional<int64_t> lostAt;
  int64_t lastTime = frames.empty() ? 0 : frames.back().t_ms + 100;
  for (const EventRow& e : events) {
    lastTime = std::max(lastTime, e.t_ms);
    if (e.kind == "face_lost" && !lostAt) {
      lostAt = e.t_ms;
      coded.push_back({e.t_ms, "partner", "face-hidden"});
      behaviours["face-hidden"] = "State event";
    } else if (e.kind == "face_found" && lostAt) {
      coded.push_back({e.t_ms, "partner", "face-hidden"});
      lostAt.reset();
    } else if (e.kind == "beat") {
      coded.push_back({e.t_ms, "partner", "beat"});
      behaviours["beat"] = "Point event";
    }
  }
  if (lostAt) coded.push_back({lastTime, "partner", "face-hidden"});
  std::vector<std::string> coders;
  for (const AnnotationRow& a : annotations) {
    const std::string code = a.tier + ":" + a.label;
    const std::string subject = a.coder.empty() ? "coder" : a.coder;
    coded.push_back({a.start_ms, subject, code});
    coded.push_back({std::max(a.end_ms, a.start_ms + 1), subject, code});
    behaviours[code] = "State event";
    if (std::find(coders.begin(), coders.end(), subject) == coders.end()) coders.push_back(subject);
  }
  std::stable_sort(coded.begin(), coded.end(), [](const Coded& a, const Coded& b) { return a.t_ms < b.t_ms; });

  QJsonObject behaviorsConf;
  int index = 0;
  for (const auto& [code, type] : behaviours) {
    QJsonObject b{{"type", qs(type)}, {"key", ""},       {"code", qs(code)}, {"description", ""}, {"color", ""},
                  {"category", ""},   {"modifiers", ""}, {"excluded", ""},   {"coding map", ""}};
    behaviorsConf[QString::number(index++)] = b;
  }
  QJsonObject subjectsConf;
  index = 0;
  std::vector<std::string> subjects = {"robot", "partner"};
  subjects.insert(subjects.end(), coders.begin(), coders.end());
  for (const std::string& s : subjects)
    subjectsConf[QString::number(index++)] = QJsonObject{{"key", ""}, {"name", qs(s)}, {"description", ""}};

  QJsonArray eventArray;
  for (const Coded& c : coded)
    eventArray.append(QJsonArray{c.t_ms / 1000.0, qs(c.subject), qs(c.code), "", "", frameIndex(c.t_ms)});

  const QString databaseFolder = QFileInfo(db_.connection().databaseName()).absolutePath();
  QJsonObject files;
  for (int player = 1; player <= 8; ++player) files[QString::number(player)] = QJsonArray();
  QJsonObject length, fps, hasVideo, hasAudio;
  if (!videos.empty()) {
    const QString absolute = QDir(databaseFolder).absoluteFilePath(qs(videos.front().path));
    files["1"] = QJsonArray{absolute};
    const double duration_s = frameTimes.empty() ? 0.0 : (frameTimes.back() - frameTimes.front()) / 1000.0;
    length[absolute] = duration_s;
    fps[absolute] = videos.front().nominalFps.value_or(10.0);
    hasVideo[absolute] = true;
    hasAudio[absolute] = false;
  }
  const double offset_s = frameTimes.empty() ? 0.0 : frameTimes.front() / 1000.0;
  QJsonObject observation{{"file", files},
                          {"type", "MEDIA"},
                          {"date", qs(trial.startedAt)},
                          {"description", qs("EIHA trial " + std::to_string(trialId) + ", study " + trial.study +
                                             ", participant " + trial.participant + ", condition " + trial.condition)},
                          {"time offset", offset_s},
                          {"events", eventArray},
                          {"observation time interval", QJsonArray{0, 0}},
                          {"independent_variables", QJsonObject{}},
                          {"visualize_spectrogram", false},
                          {"visualize_waveform", false},
                          {"close_behaviors_between_videos", false},
                          {"media_info", QJsonObject{{"length", length},
                                                     {"fps", fps},
                                                     {"hasVideo", hasVideo},
                                                     {"hasAudio", hasAudio},
                                                     {"offset", QJsonObject{{"1", 0.0}}}}}};
  QJsonObject project{{"time_format", "hh:mm:ss"},
                      {"project_date", QDateTime::currentDateTime().toString(Qt::ISODate)},
                      {"project_name", qs(trial.study.empty() ? "EIHA trials" : trial.study)},
                      {"project_description", "Exported by EIHA Workbench"},
                      {"project_format_version", "7.0"},
                      {"subjects_conf", subjectsConf},
                      {"behaviors_conf", behaviorsConf},
                      {"observations", QJsonObject{{QString("trial-%1").arg(trialId), observation}}},
                      {"behavioral_categories", QJsonArray{}},
                      {"independent_variables", QJsonObject{}},
                      {"coding_map", QJsonObject{}},
                      {"behaviors_coding_map", QJsonArray{}},
                      {"converters", QJsonObject{}}};
  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly))
    throw std::runtime_error("cannot write " + path + ": " + file.errorString().toStdString());
  file.write(QJsonDocument(project).toJson(QJsonDocument::Indented));
  if (!file.commit()) throw std::runtime_error("cannot write " + path + ": " + file.errorString().toStdString());
  return static_cast<int64_t>(coded.size());
}

}  // namespace eiha::sessions
