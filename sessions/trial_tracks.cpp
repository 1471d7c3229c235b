#include "sessions/trial_tracks.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <opencv2/videoio.hpp>
#include <optional>
#include <stdexcept>

#include "sessions/coding_dao.h"
#include "sessions/media_dao.h"
#include "sessions/sql_util.h"

namespace eiha::sessions {
namespace {

/// Reads an external video's frame rate and length from its container (OpenCV);
/// leaves `video` unmeasured when the file cannot be opened or gives neither.
void probeExternalVideo(TrialVideo& video) {
  cv::VideoCapture capture(video.absolutePath);
  if (!capture.isOpened()) return;
  const double fps = capture.get(cv::CAP_PROP_FPS);
  const double frames = capture.get(cv::CAP_PROP_FRAME_COUNT);
  if (!(fps > 0) || !(frames > 0)) return;
  video.fps = fps;
  video.duration_ms = std::llround(frames * 1000.0 / fps);
  video.measured = true;
}

/// Whether two files hold the same bytes. Throws std::runtime_error naming a file it cannot read.
bool sameContent(const QString& a, const QString& b) {
  QFile fileA(a), fileB(b);
  if (fileA.size() != fileB.size()) return false;
  for (QFile* f : {&fileA, &fileB})
    if (!f->open(QIODevice::ReadOnly))
      throw std::runtime_error("cannot read " + f->fileName().toStdString() + ": " + f->errorString().toStdString());
  constexpr qint64 kBlock = 1 << 20;
  while (!fileA.atEnd())
    if (fileA.read(kBlock) != fileB.read(kBlock)) return false;
  return true;
}

}  // namespace

std::vector<TrackInterval> actionRuns(const std::vector<FrameRow>& frames, int64_t step_ms) {
  std::vector<TrackInterval> runs;
  for (size_t i = 0; i < frames.size();) {
    size_t j = i;
    while (j < frames.size() && frames[j].action == frames[i].action) ++j;
    const int64_t end = j < frames.size() ? frames[j].t_ms : frames[j - 1].t_ms + step_ms;
    runs.push_back({frames[i].t_ms, std::max(end, frames[i].t_ms + 1), frames[i].action});
    i = j;
  }
  return runs;
}

std::vector<TrackInterval> faceHiddenIntervals(const std::vector<EventRow>& events, int64_t trialEnd_ms) {
  std::vector<TrackInterval> hidden;
  std::optional<int64_t> lostAt;
  for (const EventRow& e : events) {
    if (e.kind == "face_lost" && !lostAt) lostAt = e.t_ms;
    if (e.kind == "face_found" && lostAt) {
      hidden.push_back({*lostAt, std::max(e.t_ms, *lostAt + 1), "face hidden"});
      lostAt.reset();
    }
  }
  if (lostAt) hidden.push_back({*lostAt, std::max(trialEnd_ms, *lostAt + 1), "face hidden"});
  return hidden;
}

int64_t recordEnd_ms(const std::vector<FrameRow>& frames, const std::vector<EventRow>& events, int64_t step_ms) {
  int64_t end = frames.empty() ? 0 : frames.back().t_ms + step_ms;
  for (const EventRow& e : events) end = std::max(end, e.t_ms);
  return end;
}

std::vector<TrialVideo> trialVideos(Database& db, int64_t trialId) {
  const QDir databaseFolder(qs(db.folder()));  // "" (PostgreSQL: absolute paths) = the current folder
  MediaDao mediaDao(db.connection());
  std::vector<TrialVideo> videos;
  for (const MediaRow& m : mediaDao.media(trialId)) {
    if (m.kind == "audio") continue;
    TrialVideo v;
    v.absolutePath = QDir::cleanPath(databaseFolder.absoluteFilePath(qs(m.path))).toStdString();
    v.kind = m.kind;
    v.fps = m.nominalFps;
    v.frameTimes = mediaDao.frameTimes(m.id);
    if (!v.frameTimes.empty()) {
      v.offset_ms = v.frameTimes.front();
      v.duration_ms = v.frameTimes.back() - v.frameTimes.front();
      v.measured = true;
    }
    videos.push_back(std::move(v));
  }
  CodingDao coding(db);
  for (const VideoLink& link : coding.videoLinks(trialId)) {
    TrialVideo v;
    v.absolutePath = coding.absoluteVideoPath(link);
    v.kind = "external";
    v.offset_ms = link.offset_ms;
    probeExternalVideo(v);
    videos.push_back(std::move(v));
  }
  return videos;
}

std::string placeMedia(const TrialVideo& video, const std::string& exportPath, const ExportOptions& options,
                       ExportResult& result) {
  const QFileInfo source(qs(video.absolutePath));
  if (!source.exists() || !options.withMedia) {
    if (!source.exists())
      result.warnings.push_back("the video " + video.absolutePath +
                                " does not exist; the export names it all the same");
    result.mediaFiles.push_back(video.absolutePath);
    return video.absolutePath;
  }
  const QDir folder = QFileInfo(qs(exportPath)).absoluteDir();
  QString target = folder.absoluteFilePath(source.fileName());
  auto taken = [&](const QString& candidate) {
    return std::find(result.mediaFiles.begin(), result.mediaFiles.end(), candidate.toStdString()) !=
           result.mediaFiles.end();
  };
  for (int n = 2; taken(target); ++n)
    target = folder.absoluteFilePath(source.completeBaseName() + QString("-%1.").arg(n) + source.suffix());
  const QFileInfo existing(target);
  if (existing.exists()) {
    // A file of that name is there: the same video (an earlier export's copy) is kept; another is never overwritten.
    if (existing.canonicalFilePath() != source.canonicalFilePath() && !sameContent(target, source.absoluteFilePath()))
      throw std::runtime_error("cannot copy the video " + video.absolutePath + " beside the export: " +
                               target.toStdString() +
                               " is a different file of the same name (nothing was overwritten); move or rename it, "
                               "or export into another folder");
  } else {
    // Copied under a temporary name first, so an interrupted copy never looks like the video.
    const QString partial = target + ".part";
    QFile::remove(partial);
    if (!QFile::copy(source.absoluteFilePath(), partial) || !QFile::rename(partial, target)) {
      QFile::remove(partial);
      throw std::runtime_error("cannot copy the video " + video.absolutePath + " to " + target.toStdString());
    }
  }
  result.mediaFiles.push_back(target.toStdString());
  return target.toStdString();
}

}  // namespace eiha::sessions
