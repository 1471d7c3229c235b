#include "app/workbench/live_batch.h"

#include "core/action_repertoire.h"

namespace eiha::app {

namespace {
template <typename T>
void append(std::vector<T>& to, std::vector<T>& from) {
  to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
}
}  // namespace

void LiveBatch::absorb(LiveBatch&& later) {
  append(scores, later.scores);
  append(actions, later.actions);
  append(humanBeats, later.humanBeats);
  append(robotHits, later.robotHits);
  if (later.hasState) {
    const QImage camera = later.robotCamera.isNull() ? robotCamera : later.robotCamera;
    const QImage scene = later.sceneCamera.isNull() ? sceneCamera : later.sceneCamera;
    hasState = true;
    steps = later.steps;
    t_s = later.t_s;
    experienceCount = later.experienceCount;
    robotCamera = camera;
    sceneCamera = scene;
    faceBox = later.faceBox;
    gazePoint = later.gazePoint;
    robotFaceBox = later.robotFaceBox;
    attention = later.attention;
    gridCells = std::move(later.gridCells);
    joints_deg = std::move(later.joints_deg);
    currentAction = later.currentAction;
  }
  if (later.mapChanged) {
    mapChanged = true;
    mapPoints = std::move(later.mapPoints);
    currentExperience = later.currentExperience;
    neighbours = std::move(later.neighbours);
  }
  if (later.turnsChanged) {
    turnsChanged = true;
    turns = std::move(later.turns);
    learned = std::move(later.learned);
  }
}

QStringList actionNameList() {
  QStringList names;
  for (eiha::core::ActionId action : eiha::core::ActionRepertoire::all())
    names << QString::fromUtf8(eiha::core::ActionRepertoire::name(action).data(),
                               static_cast<qsizetype>(eiha::core::ActionRepertoire::name(action).size()));
  return names;
}

}  // namespace eiha::app
