#include "app/workbench/live_trial_controller.h"

#include <QMessageBox>

#include "app/workbench/live_trial_worker.h"
#include "app/workbench/run_page.h"
#include "app/workbench/trial_controls.h"
#include "widgets/device_status_strip.h"
#include "widgets/experience_map_view.h"
#include "widgets/robot_camera_view.h"
#include "widgets/scene_view.h"

namespace eiha::app {

LiveTrialController::LiveTrialController(RunPage* page, widgets::DeviceStatusStrip* status, QObject* parent)
    : QObject(parent), page_(page), status_(status), worker_(new LiveTrialWorker()) {
  thread_.setObjectName(QStringLiteral("trial"));
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_.start();

  connect(worker_, &LiveTrialWorker::started, this, [this](qint64 id) {
    trialId_ = id;
    emit trialStarted(id);
  });
  connect(worker_, &LiveTrialWorker::finished, this, [this](const QString& status, const QString& outcome, qint64 id) {
    drain();
    setRunning(false);
    status_->setDeviceState(QStringLiteral("simulation"), QStringLiteral("stopped"));
    emit trialFinished(status, outcome, id);
  });
  connect(worker_, &LiveTrialWorker::deviceStateChanged, this,
          [this](const QString& device, const QString& state, const QString& reason) {
            status_->setDeviceState(device, state);
            status_->setToolTip(reason.isEmpty() ? QString() : device + QStringLiteral(": ") + reason);
          });
  connect(worker_, &LiveTrialWorker::failed, this, &LiveTrialController::trialFailed);
  // Nothing runs after a failed start: back to idle (Start enabled, setup editable).
  connect(worker_, &LiveTrialWorker::startFailed, this, [this](const QString& message) {
    setRunning(false);
    status_->setDeviceState(QStringLiteral("simulation"), QStringLiteral("stopped"));
    emit trialFailed(message);
  });

  drainTimer_.setInterval(33);
  connect(&drainTimer_, &QTimer::timeout, this, &LiveTrialController::drain);

  TrialControls* controls = page_->controls();
  connect(controls, &TrialControls::startRequested, this, &LiveTrialController::start);
  connect(controls, &TrialControls::pauseToggled, this, &LiveTrialController::setPaused);
  connect(controls, &TrialControls::stopRequested, this, &LiveTrialController::stop);
  connect(controls, &TrialControls::speedChanged, this, &LiveTrialController::setSpeed);
  connect(page_->setup(), &TrialSetupPanel::validityChanged, controls, &TrialControls::setStartAllowed);
  controls->setStartAllowed(page_->setup()->isValid());
  connect(page_->setup(), &TrialSetupPanel::realSourcesChanged, controls, &TrialControls::setRealTimeOnly);
  connect(page_, &RunPage::emergencyStopRequested, this,
          [this] { QMetaObject::invokeMethod(worker_, &LiveTrialWorker::emergencyStop, Qt::QueuedConnection); });
  controls->setRealTimeOnly(page_->setup()->usesRealSources());
}

LiveTrialController::~LiveTrialController() {
  // At shutdown only: wait until the worker has completed the record of a running trial.
  QMetaObject::invokeMethod(worker_, &LiveTrialWorker::abort, Qt::BlockingQueuedConnection);
  thread_.quit();
  thread_.wait();
}

bool LiveTrialController::confirmRestMove(const eiha::devices::yarp::YarpRobotConfig& robot) {
  const auto answer = QMessageBox::question(
      page_, tr("Move the robot"),
      tr("The trial starts by moving %1 (via %2) to the rest pose at %3 deg/s.\n\nClear the space around the robot. "
         "Esc stops every part at any time.\n\nMove the robot now?")
          .arg(QString::fromStdString(robot.robotPrefix), QString::fromStdString(robot.nameServer.text()))
          .arg(robot.restSpeed_deg_s),
      QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
  return answer == QMessageBox::Yes;
}

void LiveTrialController::start() {
  if (running_) return;
  const std::optional<TrialRequest> request = page_->setup()->request();
  if (!request) return;
  if (request->devices.robot && !confirmRestMove(*request->devices.robot)) return;
  page_->setup()->saveSettings();
  page_->clearViews();
  stepsShown_ = 0;
  timeShown_s_ = 0.0;
  trialId_ = -1;
  rateSteps_ = 0;
  rateClock_.start();
  setRunning(true);
  status_->clearDevices();
  status_->setToolTip(QString());
  status_->setDeviceState(QStringLiteral("simulation"), QStringLiteral("live"));
  // Views fed by a real device say what they wait for until its first image.
  page_->robotCamera()->setPlaceholderText(request->devices.camera ? tr("waiting for the camera...") : QString());
  page_->scene()->setPlaceholderText(
      request->devices.eyeTracker ? tr("waiting for Pupil Capture's scene image (Frame Publisher)...")
      : request->devices.gazeCsv  ? tr("gaze replayed from a CSV file: attention only, no live scene image")
                                  : QString());
  const double speed = request->usesRealSources() ? 1.0 : page_->controls()->speed();
  const int limit = page_->controls()->timeLimitMinutes();
  QMetaObject::invokeMethod(
      worker_, [worker = worker_, request = *request, speed, limit] { worker->start(request, speed, limit); },
      Qt::QueuedConnection);
}

void LiveTrialController::setPaused(bool paused) {
  if (!running_) return;
  paused_ = paused;
  page_->controls()->setState(true, paused);
  QMetaObject::invokeMethod(
      worker_, [worker = worker_, paused] { worker->setPaused(paused); }, Qt::QueuedConnection);
  emit pausedChanged(paused);
}

void LiveTrialController::stop() {
  if (!running_) return;
  QMetaObject::invokeMethod(worker_, &LiveTrialWorker::stop, Qt::QueuedConnection);
}

void LiveTrialController::abort() {
  if (!running_) return;
  QMetaObject::invokeMethod(worker_, &LiveTrialWorker::abort, Qt::QueuedConnection);
}

void LiveTrialController::setSpeed(double factor) {
  QMetaObject::invokeMethod(
      worker_, [worker = worker_, factor] { worker->setSpeed(factor); }, Qt::QueuedConnection);
}

void LiveTrialController::setRunning(bool running) {
  running_ = running;
  if (!running) paused_ = false;
  page_->controls()->setState(running, paused_);
  page_->setup()->setLocked(running);
  if (running)
    drainTimer_.start();
  else
    drainTimer_.stop();
}

void LiveTrialController::drain() {
  LiveBatch batch = worker_->takeBatch();
  if (!batch.hasState && batch.scores.empty() && !batch.mapChanged) return;
  const bool hasState = batch.hasState;
  const qint64 steps = batch.steps;
  const double t_s = batch.t_s;
  const qint64 experiences = static_cast<qint64>(batch.experienceCount);
  page_->apply(batch);
  if (!hasState) return;
  stepsShown_ = steps;
  timeShown_s_ = t_s;
  page_->controls()->setElapsed(t_s);
  status_->setExperienceCount(experiences);
  if (rateClock_.elapsed() >= 500) {
    status_->setStepRate((steps - rateSteps_) * 1000.0 / rateClock_.elapsed());
    rateSteps_ = steps;
    rateClock_.restart();
  }
  emit stepsShownChanged(steps);
}

}  // namespace eiha::app
