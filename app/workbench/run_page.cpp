#include "app/workbench/run_page.h"

#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QScrollArea>
#include <QShortcut>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

#include "app/workbench/trial_controls.h"
#include "app/workbench/trial_setup_panel.h"
#include "app/workbench/workbench_settings.h"
#include "widgets/action_timeline.h"
#include "widgets/drum_strip.h"
#include "widgets/experience_map_view.h"
#include "widgets/robot_camera_view.h"
#include "widgets/robot_pose_view.h"
#include "widgets/scene_view.h"
#include "widgets/scores_plot.h"

namespace eiha::app {

RunPage::RunPage(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("runPage"));
  setDockNestingEnabled(true);
  setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);
  // Emergency stop of the real robot: Esc anywhere in the Run mode.
  emergencyStop_ = new QShortcut(QKeySequence(Qt::Key_Escape), this);
  emergencyStop_->setObjectName(QStringLiteral("emergencyStopShortcut"));
  emergencyStop_->setContext(Qt::WidgetWithChildrenShortcut);
  connect(emergencyStop_, &QShortcut::activated, this, &RunPage::emergencyStopRequested);

  // Left: controls above the setup.
  auto* trialBox = new QWidget(this);
  auto* trialLayout = new QVBoxLayout(trialBox);
  trialLayout->setContentsMargins(0, 0, 0, 0);
  controls_ = new TrialControls(trialBox);
  setup_ = new TrialSetupPanel(trialBox);
  trialLayout->addWidget(controls_);
  trialLayout->addWidget(setup_, 1);
  QDockWidget* trialDock = addDock(trialBox, tr("Trial"), QStringLiteral("trialDock"), Qt::LeftDockWidgetArea);
  trialBox->setMinimumWidth(340);

  // Centre: the experience map with its colour switch.
  auto* mapBox = new QWidget(this);
  auto* mapLayout = new QVBoxLayout(mapBox);
  mapLayout->setContentsMargins(2, 2, 2, 2);
  auto* colourBy = new QComboBox(mapBox);
  colourBy->setObjectName(QStringLiteral("mapColourCombo"));
  colourBy->addItem(tr("colour by value"), QStringLiteral("value"));
  colourBy->addItem(tr("colour by dominant action"), QStringLiteral("action"));
  map_ = new widgets::ExperienceMapView(mapBox);
  map_->setActionNames(actionNameList());
  auto* mapTitle = new QHBoxLayout();
  auto* mapLabel = new QLabel(tr("<b>Experience space</b> (landmark MDS; ring = current, pink = neighbours)"), mapBox);
  mapTitle->addWidget(mapLabel, 1);
  mapTitle->addWidget(colourBy);
  mapLayout->addLayout(mapTitle);
  mapLayout->addWidget(map_, 1);
  setCentralWidget(mapBox);
  connect(colourBy, &QComboBox::currentIndexChanged, this, [this, colourBy] {
    const bool byAction = colourBy->currentData().toString() == QLatin1String("action");
    map_->setColourMode(byAction ? widgets::ExperienceMapView::ColourMode::DominantAction
                                 : widgets::ExperienceMapView::ColourMode::Value);
    WorkbenchSettings::setValue(WorkbenchSettings::MapColourMode, colourBy->currentData());
  });
  colourBy->setCurrentIndex(
      WorkbenchSettings::value(WorkbenchSettings::MapColourMode).toString() == QLatin1String("action") ? 1 : 0);

  camera_ = new widgets::RobotCameraView(this);
  camera_->setGridVisible(WorkbenchSettings::value(WorkbenchSettings::GridVisible).toBool());
  connect(camera_, &widgets::RobotCameraView::gridVisibleChanged, this,
          [](bool visible) { WorkbenchSettings::setValue(WorkbenchSettings::GridVisible, visible); });
  scene_ = new widgets::SceneView(this);
  pose_ = new widgets::RobotPoseView(this);
  scores_ = new widgets::ScoresPlot(this);
  timeline_ = new widgets::ActionTimeline(this);
  drum_ = new widgets::DrumStrip(this);

  QDockWidget* cameraDock =
      addDock(camera_, tr("Robot camera"), QStringLiteral("robotCameraDock"), Qt::RightDockWidgetArea);
  QDockWidget* sceneDock =
      addDock(scene_, tr("Scene (eye tracker)"), QStringLiteral("sceneDock"), Qt::RightDockWidgetArea);
  QDockWidget* poseDock = addDock(pose_, tr("Robot pose"), QStringLiteral("poseDock"), Qt::RightDockWidgetArea);
  splitDockWidget(cameraDock, sceneDock, Qt::Vertical);
  splitDockWidget(sceneDock, poseDock, Qt::Vertical);
  QDockWidget* scoresDock = addDock(scores_, tr("Scores"), QStringLiteral("scoresDock"), Qt::BottomDockWidgetArea);
  QDockWidget* timelineDock =
      addDock(timeline_, tr("Action timeline"), QStringLiteral("timelineDock"), Qt::BottomDockWidgetArea);
  QDockWidget* drumDock = addDock(drum_, tr("Drum"), QStringLiteral("drumDock"), Qt::BottomDockWidgetArea);
  splitDockWidget(scoresDock, timelineDock, Qt::Vertical);
  splitDockWidget(timelineDock, drumDock, Qt::Vertical);
  scores_->setMinimumHeight(170);
  timeline_->setMinimumHeight(80);
  drum_->setMinimumHeight(60);
  camera_->setMinimumSize(300, 225);
  scene_->setMinimumSize(300, 225);
  resizeDocks({trialDock, cameraDock}, {380, 330}, Qt::Horizontal);
  resizeDocks({cameraDock, sceneDock, poseDock}, {260, 260, 240}, Qt::Vertical);
  resizeDocks({scoresDock, timelineDock, drumDock}, {200, 90, 70}, Qt::Vertical);
  clearViews();
}

QDockWidget* RunPage::addDock(QWidget* content, const QString& title, const QString& name, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);
  dock->setWidget(content);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                    QDockWidget::DockWidgetClosable);
  addDockWidget(area, dock);
  return dock;
}

QList<QDockWidget*> RunPage::docks() const { return findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly); }

std::vector<KeyBinding> RunPage::keyBindings() const {
  return {{emergencyStop_->key().toString(QKeySequence::NativeText),
           tr("Emergency stop: stop every part of the real robot at once")}};
}

void RunPage::clearViews() {
  scores_->clear();
  timeline_->clear();
  drum_->clear();
  map_->setPoints({});
  map_->setCurrent(std::nullopt);
  map_->setNeighbours({});
  camera_->setImage({});
  camera_->setFaceBox(std::nullopt);
  camera_->setGridCells({});
  scene_->setImage({});
  scene_->setGazePoint(std::nullopt);
  scene_->setRobotFaceBox(std::nullopt);
  scene_->setAttention(false);
  pose_->setActionName(QString());
  scores_->setTimeWindow(0, kScrollWindow_s);
  timeline_->setTimeWindow(0, kScrollWindow_s);
  drum_->setTimeWindow(0, kScrollWindow_s);
}

void RunPage::apply(LiveBatch& batch) {
  for (const auto& s : batch.scores) scores_->addSample(s.t_s, s.attention, s.hide, s.drum, s.reward);
  for (const auto& a : batch.actions) {
    if (a.action < 0)
      timeline_->endAction(a.t_s);
    else
      timeline_->startAction(a.t_s, a.action, a.name);
  }
  for (const auto& [t, velocity] : batch.humanBeats) drum_->addHumanBeat(t, velocity);
  for (double t : batch.robotHits) drum_->addRobotHit(t);
  if (batch.turnsChanged) {
    // The latest analysis replaces the turn lane and the markers.
    timeline_->setTurns(std::move(batch.turns));
    timeline_->setLearnedMarkers(std::move(batch.learned));
  }
  if (batch.hasState) {
    const double end = std::max(kScrollWindow_s, batch.t_s);
    scores_->setTimeWindow(end - kScrollWindow_s, end);
    timeline_->setTimeWindow(end - kScrollWindow_s, end);
    timeline_->setNow(batch.t_s);
    drum_->setTimeWindow(end - kScrollWindow_s, end);
    if (!batch.robotCamera.isNull()) camera_->setImage(batch.robotCamera);
    camera_->setFaceBox(batch.faceBox);
    camera_->setGridCells(batch.gridCells);
    if (!batch.sceneCamera.isNull()) scene_->setImage(batch.sceneCamera);
    scene_->setGazePoint(batch.gazePoint);
    scene_->setRobotFaceBox(batch.robotFaceBox);
    scene_->setAttention(batch.attention);
    pose_->setJointAngles(batch.joints_deg);
    pose_->setActionName(batch.currentAction);
  }
  if (batch.mapChanged) {
    map_->setPoints(std::move(batch.mapPoints));
    map_->setCurrent(batch.currentExperience);
    map_->setNeighbours(std::move(batch.neighbours));
  }
}

void RunPage::restoreLayout() {
  const QByteArray state = WorkbenchSettings::value(WorkbenchSettings::RunLayoutState).toByteArray();
  if (!state.isEmpty()) restoreState(state);
}

void RunPage::saveLayout() const { WorkbenchSettings::setValue(WorkbenchSettings::RunLayoutState, saveState()); }

}  // namespace eiha::app
