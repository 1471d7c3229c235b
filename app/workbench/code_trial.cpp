#include "app/workbench/code_trial.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>

#include "sessions/database.h"
#include "sessions/event_dao.h"
#include "sessions/frame_dao.h"
#include "sessions/media_dao.h"
#include "sessions/trial_dao.h"

namespace eiha::app {

const CodeTrial::Video* CodeTrial::video(const std::string& kind) const {
  for (const Video& v : videos)
    if (v.kind == kind) return &v;
  return nullptr;
}

CodeTrial loadCodeTrial(const std::string& databasePath, int64_t trialId) {
  sessions::Database database;
  sessions::StoreOptions options;
  options.recoverInterrupted = false;
  database.openOrThrow(databasePath, options);
  CodeTrial data;
  data.databasePath = databasePath;
  data.trial = sessions::TrialDao(database.connection()).get(trialId);
  for (const sessions::EventRow& e : sessions::EventDao(database.connection()).events(trialId))
    data.events.push_back({e.t_ms, e.kind, e.value, e.detailJson});
  for (const sessions::FrameRow& f : sessions::FrameDao(database.connection()).frames(trialId))
    data.scores.push_back({f.t_ms, f.attention, f.hideScore, f.drumScore});
  const QDir folder = QFileInfo(QString::fromStdString(databasePath)).absoluteDir();
  sessions::MediaDao media(database.connection());
  for (const sessions::MediaRow& row : media.media(trialId)) {
    if (row.kind == "audio") continue;
    QString path = QString::fromStdString(row.path);
    if (QFileInfo(path).isRelative()) path = folder.filePath(path);
    data.videos.push_back({row.kind, path, media.frameTimes(row.id)});
  }
  std::stable_sort(data.videos.begin(), data.videos.end(),
                   [](const CodeTrial::Video& a, const CodeTrial::Video& b) { return a.kind < b.kind; });
  sessions::CodingDao coding(database);
  data.links = coding.videoLinks(trialId);
  try {
    data.proposals = coding.proposedTurns(trialId);
  } catch (const std::exception& error) {
    data.proposalError = QString::fromStdString(error.what());
  }
  if (!data.scores.empty()) data.duration_ms = std::max(data.duration_ms, data.scores.back().t_ms);
  if (!data.events.empty()) data.duration_ms = std::max(data.duration_ms, data.events.back().t_ms);
  for (const CodeTrial::Video& v : data.videos)
    if (!v.frameTimes_ms.empty()) data.duration_ms = std::max(data.duration_ms, v.frameTimes_ms.back());
  return data;
}

}  // namespace eiha::app
