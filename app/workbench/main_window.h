#pragma once

#include <vector>

#include <QMainWindow>

#include "app/workbench/code_shortcuts_dialog.h"

class QAction;
class QMenu;
class QTabWidget;

namespace eiha::widgets {
class DeviceStatusStrip;
}

namespace eiha::app {

class CodePage;
class ExplorePage;
class LinkVideoDialog;
class LiveTrialController;
class ResultsPage;
class RunPage;

/// The workbench's main window: a thin shell that assembles the modes (Run,
/// Explore, Code, Results), the status bar
/// and the window-wide shortcuts, and restores the window layout and last
/// choices from the settings. GUI thread only.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  enum class Mode { Run = 0, Explore = 1, Code = 2, Results = 3 };

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  void setMode(Mode mode);
  Mode mode() const;
  RunPage* runPage() const { return run_; }
  ExplorePage* explorePage() const { return explore_; }
  CodePage* codePage() const { return code_; }
  /// Help > Keyboard shortcuts (not modal: it can stay open beside the window).
  void showKeyboardShortcuts();
  /// Every binding of the window, the Run mode and the Code mode, grouped as the dialog shows them.
  std::vector<KeyboardShortcutsDialog::Group> keyBindings() const;
  /// Trial > Link external video: the dialog for the trial open in Code mode (not modal; nullptr without one).
  LinkVideoDialog* showLinkVideo();
  /// The trial Trial > Export and Import work on: the one open in Code mode, else in Explore (0 = none).
  qint64 interchangeTrial() const;
  ResultsPage* resultsPage() const { return results_; }
  LiveTrialController* trialController() const { return controller_; }
  widgets::DeviceStatusStrip* statusStrip() const { return statusStrip_; }
  /// Saves geometry, dock layout, mode and the setup's choices (also done on close).
  void saveSettings() const;

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void addInterchangeMenus(QMenu* trialMenu);
  void addVideoLinkMenus(QMenu* trialMenu);
  /// The window's own keys (menus, with Pause's key even while Code mode lends it to the player).
  std::vector<KeyBinding> windowKeyBindings() const;
  /// Space is Pause outside Code mode and the player's play / pause in it (two owners would cancel out).
  void updateModeKeys();

 private:
  QTabWidget* modes_;
  QAction* linkVideo_ = nullptr;
  QAction* unlinkVideo_ = nullptr;
  RunPage* run_;
  ExplorePage* explore_;
  CodePage* code_;
  ResultsPage* results_;
  widgets::DeviceStatusStrip* statusStrip_;
  LiveTrialController* controller_;
  QString lastFailure_;     // why the running trial failed, shown with its end
  qint64 liveTrialId_ = 0;  // id of the trial running in Run mode (0 = none)
};

}  // namespace eiha::app
