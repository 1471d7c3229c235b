#pragma once

#include <QWidget>

class QAction;
class QComboBox;
class QLabel;
class QSpinBox;
class QToolButton;

namespace eiha::app {

/// Start / pause / stop, the time limit with its countdown, the elapsed
/// trial time and, for simulation, the speed (1x, 2x, 5x, 10x, as fast as
/// possible). Every control is a QAction with a keyboard shortcut (F5 start,
/// Space pause / resume, Shift+F5 stop, Ctrl+1..5 speeds) that the main window
/// adds to itself so the shortcuts work from anywhere. The controls only
/// signal requests; the trial controller answers with setRunning() etc.
/// GUI thread only.
class TrialControls : public QWidget {
  Q_OBJECT
 public:
  /// Speed factors offered, 0 = as fast as possible.
  static const QList<double>& speeds();

  explicit TrialControls(QWidget* parent = nullptr);

  QAction* startAction() const { return start_; }
  QAction* pauseAction() const { return pause_; }
  QAction* stopAction() const { return stop_; }
  /// The speed actions (Ctrl+1..5), in speeds() order.
  const QList<QAction*>& speedActions() const { return speedActions_; }

  /// Speed factor chosen (0 = as fast as possible).
  double speed() const;
  void setSpeed(double factor);
  /// Time limit in minutes (1..180).
  int timeLimitMinutes() const;
  void setTimeLimitMinutes(int minutes);
  /// Shows the elapsed trial time (s) and the time left before the limit.
  void setElapsed(double elapsed_s);
  /// Enables the actions for the trial state.
  void setState(bool running, bool paused);
  /// Whether starting is possible (a valid setup).
  void setStartAllowed(bool allowed);
  /// Real devices pace a trial with the wall clock: while on, the speed is 1x
  /// and the other choices are disabled; turning it off brings the last
  /// simulation speed back.
  void setRealTimeOnly(bool on);
  bool realTimeOnly() const { return realTimeOnly_; }
  /// The simulation speed chosen (kept while real-time-only forces 1x), for the settings.
  double simulationSpeed() const { return realTimeOnly_ ? simulationSpeed_ : speed(); }
  QString elapsedText() const;
  QString countdownText() const;

 signals:
  void startRequested();
  void pauseToggled(bool paused);
  void stopRequested();
  void speedChanged(double factor);
  void timeLimitChanged(int minutes);

 private:
  void updateEnabled();
  QAction* start_;
  QAction* pause_;
  QAction* stop_;
  QList<QAction*> speedActions_;
  QComboBox* speedCombo_;
  QSpinBox* limit_;
  QLabel* elapsed_;
  QLabel* countdown_;
  bool running_ = false;
  bool paused_ = false;
  bool startAllowed_ = true;
  bool realTimeOnly_ = false;
  double simulationSpeed_ = 1.0;  // the choice to bring back after real-time-only
};

}  // namespace eiha::app
