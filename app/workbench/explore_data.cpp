#include "app/workbench/explore_data.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <functional>

#include "app/workbench/experience_projector.h"
#include "core/analysis/interaction_log.h"
#include "core/analysis/turn_analysis.h"
#include "core/experience_window.h"
#include "sessions/database.h"
#include "sessions/event_dao.h"
#include "sessions/experience_dao.h"
#include "sessions/frame_dao.h"
#include "sessions/media_dao.h"
#include "sessions/trial_dao.h"

namespace eiha::app {

size_t ExploreData::frameIndexAt(int64_t t_ms) const {
  auto it = std::upper_bound(frames.begin(), frames.end(), t_ms,
                             [](int64_t t, const sessions::FrameRow& f) { return t < f.t_ms; });
  return it == frames.begin() ? 0 : static_cast<size_t>(it - frames.begin()) - 1;
}

std::optional<size_t> ExploreData::videoFrameAt(int64_t t_ms) const {
  if (robotVideoPath.isEmpty() || robotVideoFrameTimes.empty()) return std::nullopt;
  auto it = std::upper_bound(robotVideoFrameTimes.begin(), robotVideoFrameTimes.end(), t_ms);
  return it == robotVideoFrameTimes.begin() ? 0 : static_cast<size_t>(it - robotVideoFrameTimes.begin()) - 1;
}

std::shared_ptr<ExploreData> loadExploreData(const std::string& databasePath, int64_t trialId,
                                             const std::function<void(int)>& progress) {
  auto report = [&](int percent) {
    if (progress) progress(percent);
  };
  sessions::Database database;
  sessions::StoreOptions options;
  options.recoverInterrupted = false;
  database.openOrThrow(databasePath, options);
  auto data = std::make_shared<ExploreData>();
  data->trial = sessions::TrialDao(database.connection()).get(trialId);
  report(5);
  data->frames = sessions::FrameDao(database.connection()).frames(trialId);
  report(35);
  data->events = sessions::EventDao(database.connection()).events(trialId);
  std::vector<core::TrialEvent> events;
  for (const auto& e : data->events) events.push_back({e.t_ms, e.kind, e.value, e.detailJson});
  data->blocks = blocksOfEvents(events);
  try {
    // Turns still open at the end close at the last frame, as the running trial closed them.
    const int64_t end_ms = data->frames.empty() ? 0 : data->frames.back().t_ms;
    const core::TurnAnalysis analysis = core::analyseTurns(core::InteractionLog::fromEvents(events, end_ms));
    data->turns = turnBlocks(analysis);
    data->learned = learnedMarkers(analysis);
  } catch (const std::exception&) {
    // A log the analysis cannot read still shows its actions.
  }
  data->experiences = sessions::ExperienceDao(database.connection()).experiences(trialId);
  for (const sessions::NeighbourRow& n : sessions::FrameDao(database.connection()).neighbours(trialId)) {
    data->neighboursByStep[n.step].push_back(n);
    data->observations[n.experienceId].push_back({n.step, n.value, n.mass});
  }
  for (auto& [id, list] : data->observations)
    std::stable_sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.step < b.step; });
  report(50);
  for (const sessions::MediaRow& media : sessions::MediaDao(database.connection()).media(trialId)) {
    if (media.kind != "robot_camera") continue;
    QString path = QString::fromStdString(media.path);
    if (QFileInfo(path).isRelative())
      path = QFileInfo(QString::fromStdString(databasePath)).absoluteDir().filePath(path);
    data->robotVideoPath = path;
    data->robotVideoFrameTimes = sessions::MediaDao(database.connection()).frameTimes(media.id);
  }

  // Experience windows from the recorded quantised frames: the experience
  // created at step s holds frames s-h+1 .. s.
  const QJsonObject parameters =
      QJsonDocument::fromJson(QByteArray::fromStdString(data->trial.parametersJson)).object();
  const int horizon =
      parameters.value(QStringLiteral("experience")).toObject().value(QStringLiteral("horizon")).toInt(20);
  std::unordered_map<int64_t, size_t> frameOfStep;
  for (size_t i = 0; i < data->frames.size(); ++i) frameOfStep[data->frames[i].step] = i;
  std::vector<const sessions::ExperienceRow*> byCreation;
  for (const auto& e : data->experiences) byCreation.push_back(&e);
  std::sort(byCreation.begin(), byCreation.end(), [](auto* a, auto* b) { return a->id < b->id; });
  ExperienceProjector projector;
  size_t done = 0;
  for (const sessions::ExperienceRow* e : byCreation) {
    std::vector<const std::vector<uint8_t>*> window;
    for (int64_t s = e->createdStep - horizon + 1; s <= e->createdStep; ++s) {
      auto it = frameOfStep.find(s);
      if (it == frameOfStep.end()) break;
      window.push_back(&data->frames[it->second].quantised);
    }
    if (static_cast<int>(window.size()) == horizon) projector.add(e->id, core::ExperienceWindow(window));
    if (++done % 256 == 0) report(50 + static_cast<int>(50 * done / byCreation.size()));
  }
  for (const auto& [id, p] : projector.positions()) data->positions[id] = {p(0), p(1)};
  report(100);
  return data;
}

}  // namespace eiha::app
