#pragma once

#include <vector>

#include <QMainWindow>

#include "app/workbench/key_binding.h"
#include "app/workbench/live_batch.h"

class QDockWidget;
class QShortcut;

namespace eiha::widgets {
class ActionTimeline;
class DrumStrip;
class ExperienceMapView;
class RobotCameraView;
class RobotPoseView;
class SceneView;
class ScoresPlot;
}  // namespace eiha::widgets

namespace eiha::app {

class TrialControls;
class TrialSetupPanel;

/// The Run mode: trial setup and controls, and every live view as a dock
/// panel that can be moved, floated or closed (layout saved in the settings).
/// It only assembles and feeds the views: apply() takes one batch. GUI thread only.
class RunPage : public QMainWindow {
  Q_OBJECT
 public:
  /// Seconds of trial time the scrolling views show.
  static constexpr double kScrollWindow_s = 30.0;

  explicit RunPage(QWidget* parent = nullptr);

  /// Feeds the views with one batch (at most ~30 per second).
  void apply(LiveBatch& batch);
  /// Empties every view for a new trial.
  void clearViews();
  void restoreLayout();
  void saveLayout() const;

  TrialSetupPanel* setup() const { return setup_; }
  TrialControls* controls() const { return controls_; }
  widgets::RobotCameraView* robotCamera() const { return camera_; }
  widgets::SceneView* scene() const { return scene_; }
  widgets::DrumStrip* drumStrip() const { return drum_; }
  widgets::ScoresPlot* scores() const { return scores_; }
  widgets::ActionTimeline* timeline() const { return timeline_; }
  widgets::RobotPoseView* pose() const { return pose_; }
  widgets::ExperienceMapView* map() const { return map_; }
  QList<QDockWidget*> docks() const;
  /// The Run mode's own keys (Esc, the emergency stop), for Help > Keyboard shortcuts.
  std::vector<KeyBinding> keyBindings() const;

 signals:
  /// The emergency stop key (Esc) was pressed in Run mode: stop every part of the real robot.
  void emergencyStopRequested();

 private:
  QDockWidget* addDock(QWidget* content, const QString& title, const QString& name, Qt::DockWidgetArea area);
  QShortcut* emergencyStop_;
  TrialSetupPanel* setup_;
  TrialControls* controls_;
  widgets::RobotCameraView* camera_;
  widgets::SceneView* scene_;
  widgets::DrumStrip* drum_;
  widgets::ScoresPlot* scores_;
  widgets::ActionTimeline* timeline_;
  widgets::RobotPoseView* pose_;
  widgets::ExperienceMapView* map_;
};

}  // namespace eiha::app
