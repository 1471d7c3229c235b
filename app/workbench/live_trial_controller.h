#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <QTimer>

#include "app/workbench/trial_setup_panel.h"

namespace eiha::widgets {
class DeviceStatusStrip;
}

namespace eiha::app {

class LiveTrialWorker;
class RunPage;

/// Connects the Run mode to a trial running on the trial thread: starts,
/// pauses, stops and changes the speed through queued calls to the
/// LiveTrialWorker, and feeds the views from its batches on a 33 ms timer
/// (at most ~30 repaints per second, whatever the simulation speed), so the
/// GUI thread never waits for the trial. Real devices' states go to the
/// status bar's device strip. GUI thread only.
class LiveTrialController : public QObject {
  Q_OBJECT
 public:
  LiveTrialController(RunPage* page, widgets::DeviceStatusStrip* status, QObject* parent = nullptr);
  ~LiveTrialController() override;

  bool isRunning() const { return running_; }
  bool isPaused() const { return paused_; }
  /// Engine steps the views have been fed so far in this trial.
  qint64 stepsShown() const { return stepsShown_; }
  /// Trial time shown, seconds.
  double timeShown_s() const { return timeShown_s_; }
  /// Database id of the running (or last) trial, -1 when none.
  qint64 trialId() const { return trialId_; }

 public slots:
  /// Starts a trial from the setup panel's request (nothing when invalid).
  void start();
  void setPaused(bool paused);
  /// The researcher's stop: the trial ends `complete` (outcome computed as usual).
  void stop();
  /// Ends the trial `aborted` (the window closes mid-trial).
  void abort();
  void setSpeed(double factor);

 signals:
  /// The views were fed up to this many steps (emitted at most ~30 times per second).
  void stepsShownChanged(qint64 steps);
  void trialStarted(qint64 trialId);
  /// The running trial was paused (true) or resumed (false).
  void pausedChanged(bool paused);
  /// The trial ended and its record is complete.
  void trialFinished(const QString& status, const QString& outcomeJson, qint64 trialId);
  /// The trial could not start (the window is idle again) or failed while running (it ends aborted).
  void trialFailed(const QString& message);

 private:
  /// Asks the researcher to confirm the real robot's first move (to the rest pose); false = cancelled.
  bool confirmRestMove(const eiha::devices::yarp::YarpRobotConfig& robot);
  void drain();
  void setRunning(bool running);

  RunPage* page_;
  widgets::DeviceStatusStrip* status_;
  QThread thread_;
  LiveTrialWorker* worker_;
  QTimer drainTimer_;
  QElapsedTimer rateClock_;
  qint64 rateSteps_ = 0;
  bool running_ = false;
  bool paused_ = false;
  qint64 stepsShown_ = 0;
  double timeShown_s_ = 0.0;
  qint64 trialId_ = -1;
};

}  // namespace eiha::app
