#include "sessions/boris_export.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "sessions/annotation_dao.h"
#include "sessions/coding_dao.h"
#include "sessions/event_dao.h"
#include "sessions/frame_dao.h"
#include "sessions/sql_util.h"
#include "sessions/trial_dao.h"
#include "sessions/trial_tracks.h"

namespace eiha::sessions {
namespace {

/// One row of a BORIS observation's events.
struct BorisEvent {
  int64_t t_ms;
  std::string subject, code, comment;
};

/// An ethogram entry.
struct Behaviour {
  std::string code, type, key, colour;
};

/// The frame rate written for a video whose rate is unknown (BORIS needs one): the recorder's 10 Hz.
constexpr int kUnknownFps = 10;

void addBehaviour(std::vector<Behaviour>& behaviours, Behaviour b) {
  for (const Behaviour& known : behaviours)
    if (known.code == b.code) return;
  behaviours.push_back(std::move(b));
}

}  // namespace

ExportResult BorisExport::exportTrial(int64_t trialId, const std::string& path, const ExportOptions& options) {
  const TrialRow trial = TrialDao(db_.connection()).get(trialId);
  const auto frames = FrameDao(db_.connection()).frames(trialId);
  const auto events = EventDao(db_.connection()).events(trialId);
  const auto annotations = AnnotationDao(db_.connection()).annotationsByTime(trialId, std::nullopt);
  std::vector<TrialVideo> videos = trialVideos(db_, trialId);
  if (videos.size() > 8) videos.resize(8);  // BORIS has 8 players
  ExportResult result;
  const std::vector<int64_t> frameTimes = videos.empty() ? std::vector<int64_t>{} : videos.front().frameTimes;
  // The first video's frame at a trial time: from its frame list, or (an external video) from its frame rate.
  auto frameIndex = [&](int64_t t_ms) -> QJsonValue {
    if (frameTimes.empty()) {
      if (videos.empty() || !videos.front().measured || !videos.front().fps) return QString("NA");
      const double videoTime_s = (t_ms - videos.front().offset_ms) / 1000.0;
      return static_cast<qint64>(std::max(0.0, std::floor(videoTime_s * *videos.front().fps + 1e-6)));
    }
    auto it = std::upper_bound(frameTimes.begin(), frameTimes.end(), t_ms);
    return static_cast<qint64>(it == frameTimes.begin() ? 0 : (it - frameTimes.begin()) - 1);
  };

  std::vector<Behaviour> behaviours;
  for (const Code& c : CodingDao(db_).codes(trial.study))
    addBehaviour(behaviours, {c.name, c.kind == CodeKind::Point ? "Point event" : "State event", c.key, c.colour});
  std::vector<BorisEvent> coded;
  std::vector<std::string> coders;
  for (const AnnotationRow& a : annotations) {
    const std::string subject = a.coder.empty() ? "coder" : a.coder;
    const bool point = a.end_ms == a.start_ms;
    addBehaviour(behaviours, {a.label, point ? "Point event" : "State event", "", ""});
    coded.push_back({a.start_ms, subject, a.label, a.comment});
    if (!point) coded.push_back({a.end_ms, subject, a.label, ""});
    if (std::find(coders.begin(), coders.end(), subject) == coders.end()) coders.push_back(subject);
    ++result.written;
  }
  if (options.progress) options.progress(0, result.written);
  // The log: actions as state events of the robot, face hidden and beats of the partner.
  for (const TrackInterval& run : actionRuns(frames)) {
    coded.push_back({run.start_ms, kRobotSubject, run.label, ""});
    coded.push_back({run.end_ms, kRobotSubject, run.label, ""});
    addBehaviour(behaviours, {run.label, "State event", "", ""});
  }
  for (const TrackInterval& h : faceHiddenIntervals(events, recordEnd_ms(frames, events))) {
    coded.push_back({h.start_ms, kPartnerSubject, "face-hidden", ""});
    coded.push_back({h.end_ms, kPartnerSubject, "face-hidden", ""});
    addBehaviour(behaviours, {"face-hidden", "State event", "", ""});
  }
  for (const EventRow& e : events)
    if (e.kind == "beat") {
      coded.push_back({e.t_ms, kPartnerSubject, "beat", ""});
      addBehaviour(behaviours, {"beat", "Point event", "", ""});
    }
  std::stable_sort(coded.begin(), coded.end(),
                   [](const BorisEvent& a, const BorisEvent& b) { return a.t_ms < b.t_ms; });

  QJsonObject behaviorsConf;
  int index = 0;
  for (const Behaviour& b : behaviours)
    behaviorsConf[QString::number(index++)] = QJsonObject{
        {"type", qs(b.type)}, {"key", qs(b.key)}, {"code", qs(b.code)}, {"description", ""}, {"color", qs(b.colour)},
        {"category", ""},     {"modifiers", ""},  {"excluded", ""},     {"coding map", ""}};
  QJsonObject subjectsConf;
  index = 0;
  std::vector<std::string> subjects = {kRobotSubject, kPartnerSubject};
  subjects.insert(subjects.end(), coders.begin(), coders.end());
  for (const std::string& s : subjects)
    subjectsConf[QString::number(index++)] = QJsonObject{{"key", ""}, {"name", qs(s)}, {"description", ""}};

  QJsonArray eventArray;
  for (const BorisEvent& c : coded)
    eventArray.append(QJsonArray{c.t_ms / 1000.0, qs(c.subject), qs(c.code), "", qs(c.comment), frameIndex(c.t_ms)});

  QJsonObject files;
  for (int player = 1; player <= 8; ++player) files[QString::number(player)] = QJsonArray();
  QJsonObject length, fps, hasVideo, hasAudio, offsets;
  const QDir projectFolder = QFileInfo(qs(path)).absoluteDir();
  for (size_t i = 0; i < videos.size(); ++i) {
    const TrialVideo& v = videos[i];
    const std::string placed = placeMedia(v, path, options, result);
    // Relative to the project's folder, where BORIS resolves a relative media path
    // (project_functions.full_path); absolute only where no relative path exists.
    const QString named = projectFolder.relativeFilePath(qs(placed));
    const QString player = QString::number(i + 1);
    files[player] = QJsonArray{named};
    if (!v.measured && QFileInfo::exists(qs(placed)))
      result.warnings.push_back("cannot read the frame count and rate of " + placed +
                                " (OpenCV does not open it as a video); the project gives it length 0 and " +
                                std::to_string(kUnknownFps) + " frames/s, which BORIS will use for it");
    length[named] = v.duration_ms / 1000.0;
    fps[named] = v.fps.value_or(kUnknownFps);
    hasVideo[named] = true;
    hasAudio[named] = false;
    offsets[player] = (v.offset_ms - videos.front().offset_ms) / 1000.0;
  }
  const double offset_s = videos.empty() ? 0.0 : videos.front().offset_ms / 1000.0;
  QJsonObject observation{
      {"file", files},
      {"type", videos.empty() ? "LIVE" : "MEDIA"},
      {"date", qs(trial.startedAt)},
      {"description", qs("EIHA trial " + std::to_string(trialId) + ", study " + trial.study + ", participant " +
                         trial.participant + ", condition " + trial.condition)},
      {"time offset", offset_s},
      {"events", eventArray},
      {"observation time interval", QJsonArray{0, 0}},
      {"independent_variables", QJsonObject{}},
      {"visualize_spectrogram", false},
      {"visualize_waveform", false},
      {"close_behaviors_between_videos", false},
      {"media_info",
       QJsonObject{
           {"length", length}, {"fps", fps}, {"hasVideo", hasVideo}, {"hasAudio", hasAudio}, {"offset", offsets}}}};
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
  if (options.progress) options.progress(result.written, result.written);
  return result;
}

}  // namespace eiha::sessions
