#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QStringList>

#include "widgets/action_timeline.h"
#include "widgets/experience_map_view.h"

namespace eiha::app {

/// Everything a running trial produced since the views were last fed, as
/// plain data: filled on the trial thread, handed to the GUI thread whole
/// (under a mutex, swapped), so the views repaint at most once per batch.
struct LiveBatch {
  /// One engine step's scores.
  struct ScoreSample {
    double t_s, attention, hide, drum, reward;
  };
  struct ActionChange {
    double t_s;
    int action;  ///< -1 = the action ended
    QString name;
  };

  std::vector<ScoreSample> scores;
  std::vector<ActionChange> actions;
  std::vector<std::pair<double, double>> humanBeats;  ///< (t_s, velocity)
  std::vector<double> robotHits;                      ///< t_s

  // Latest state (valid when hasState).
  bool hasState = false;
  int64_t steps = 0;  ///< engine steps so far
  double t_s = 0.0;   ///< trial time of the latest step
  size_t experienceCount = 0;
  QImage robotCamera;                  ///< latest robot-camera image (null = none new)
  QImage sceneCamera;                  ///< latest scene image (null = none new)
  std::optional<QRectF> faceBox;       ///< in robot-camera pixels
  std::optional<QPointF> gazePoint;    ///< in scene pixels
  std::optional<QRectF> robotFaceBox;  ///< in scene pixels
  bool attention = false;
  std::vector<double> gridCells;   ///< image_00..image_63
  std::vector<double> joints_deg;  ///< 38 joint angles
  QString currentAction;

  // Experience map (replaced when `mapChanged`).
  bool mapChanged = false;
  std::vector<widgets::MapPoint> mapPoints;
  std::optional<int64_t> currentExperience;
  std::vector<int64_t> neighbours;

  // Turn analysis (replaced when `turnsChanged`).
  bool turnsChanged = false;
  std::vector<widgets::ActionTimeline::Turn> turns;
  std::vector<widgets::ActionTimeline::LearnedMarker> learned;

  /// Appends a later batch to this one (keeps the newest state).
  void absorb(LiveBatch&& later);
};

/// The 11 action names in core::ActionId order, for views that show names.
QStringList actionNameList();

}  // namespace eiha::app
