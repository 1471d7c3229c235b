#include "app/workbench/live_trial_worker.h"

#include "app/workbench/trial_event_view.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

#include <opencv2/core/mat.hpp>

#include "app/runtime/device_sources.h"
#include "app/runtime/trial_runner.h"
#include "app/runtime/trial_recording.h"
#include "core/action_repertoire.h"
#include "devices/pupil_source.h"
#include "widgets/action_palette.h"

namespace eiha::app {

namespace {
constexpr int kPublishInterval_ms = 33;  // ~30 Hz
constexpr int kMapInterval_ms = 100;     // the map is rebuilt at most 10 times per second
constexpr int kTick_ms = 10;             // pacing timer
constexpr int kMaxSlice_ms = 12;         // longest stepping slice per timer event

QString actionName(core::ActionId action) {
  const auto name = core::ActionRepertoire::name(action);
  return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

QImage toImage(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return {};
  return QImage(bgr.data, bgr.cols, bgr.rows, static_cast<qsizetype>(bgr.step), QImage::Format_BGR888).copy();
}
}  // namespace

/// The observer that turns the trial's events and experience changes into
/// batch entries and map updates (runs inside stepFrame on the trial thread).
/// Registered before the recorder, so that its trialEnded can store the
/// final experience states before the recorder closes the trial.
class LiveTrialWorker::Feed : public TrialObserver {
 public:
  explicit Feed(LiveTrialWorker& worker) : worker_(worker) {}
  void trialStarted(const TrialInfo&, const core::SensorLayout&) override {}
  void agentStepped(const core::AgentSnapshot& snapshot) override {
    LiveBatch& batch = worker_.building_;
    batch.scores.push_back(
        {snapshot.t_ms / 1000.0, snapshot.attention, snapshot.hideScore, snapshot.drumScore, snapshot.reward});
    const auto& space = worker_.trial_->agent().experiences();
    for (const core::ExperienceChange& change : snapshot.changes) {
      if (change.kind == core::ExperienceChange::Kind::Created) {
        if (const core::Experience* e = space.find(change.id)) worker_.projector_.add(e->id, e->window);
      } else {
        worker_.projector_.remove(change.id);
      }
      worker_.mapDirty_ = true;
    }
    if (snapshot.current) worker_.mapDirty_ = true;
  }
  void eventHappened(const core::TrialEvent& event) override {
    LiveBatch& batch = worker_.building_;
    const double t_s = event.t_ms / 1000.0;
    const TrialEventView view = viewOfEvent(event);
    if (view.kind == TrialEventView::Kind::ActionStart) {
      batch.actions.push_back({t_s, view.actionColour, view.actionName});
    } else if (view.kind == TrialEventView::Kind::ActionEnd) {
      batch.actions.push_back({t_s, -1, {}});
    } else if (view.kind == TrialEventView::Kind::RobotHit) {
      batch.robotHits.push_back(t_s);
    } else if (view.kind == TrialEventView::Kind::HumanBeat ||
               (view.kind == TrialEventView::Kind::PartnerBeat && !worker_.realDrum_)) {
      batch.humanBeats.emplace_back(t_s, view.velocity);  // a real drum replaces the partner's
    } else if (event.kind == "gaze" && worker_.pupil_) {
      // Pupil gaze: {"x": norm_x, "y": norm_y, ...}, origin bottom left.
      const QJsonObject detail = QJsonDocument::fromJson(QByteArray::fromStdString(event.detail)).object();
      if (detail.contains(QStringLiteral("x")) && detail.contains(QStringLiteral("y")))
        worker_.realGaze_norm_ =
            QPointF(detail.value(QStringLiteral("x")).toDouble(), detail.value(QStringLiteral("y")).toDouble());
    }
  }
  void trialEnded(const TrialEnd&) override {
    if (worker_.recording_) worker_.recording_->recordFinalExperiences(worker_.trial_->agent().experiences());
  }

 private:
  LiveTrialWorker& worker_;
};

LiveTrialWorker::LiveTrialWorker() { qRegisterMetaType<eiha::app::TrialRequest>(); }

LiveTrialWorker::~LiveTrialWorker() {
  if (trial_ && !trial_->finished()) {
    trial_->abort();
    finishTrial();
  }
}

LiveBatch LiveTrialWorker::takeBatch() {
  std::lock_guard lock(batchMutex_);
  LiveBatch taken = std::move(pending_);
  pending_ = LiveBatch{};
  return taken;
}

void LiveTrialWorker::start(const TrialRequest& request, double speed, int timeLimitMinutes) {
  try {
    TrialRunnerConfig config;
    config.condition = request.info.condition;
    config.parameters = request.parameters;
    config.seed = request.info.seed;
    config.partner.profile = request.partner;
    config.robotProfile = request.robotProfile;
    config.timeLimit_s = timeLimitMinutes * 60.0;
    config.study = request.info.study;
    config.participant = request.info.participant;
    config.notes = request.info.notes;
    startDevices(request);
    if (devices_) {
      config.extraSources = devices_->frameSources();
      config.realTime = true;
      speed = 1.0;  // real devices run in real time
    }
    if (devices_ && devices_->robotBody()) {
      // The researcher confirmed the first move when starting: to the rest pose, slowly.
      waitForRobot(*devices_->robotBody());
      moveRobotToRest(*devices_->robotBody());
      config.robotBody = std::shared_ptr<eiha::devices::RobotBody>(devices_->robotBody(), [](eiha::devices::RobotBody*) {});
    }
    trial_ = std::make_unique<TrialRunner>(config);
    feed_ = std::make_unique<Feed>(*this);
    // An all-simulated trial has no real-time clock: it waits for the video encoder
    // rather than dropping frames; a trial with real devices must never wait.
    recorder_ = makeTrialRecorder(request.databasePath.toStdString(), /*waitForVideo=*/!devices_);
    recording_ = dynamic_cast<TrialRecording*>(recorder_.get());
    trial_->addObserver(feed_.get());
    trial_->addObserver(recorder_.get());  // real cameras' images replace the rendered ones (TrialRunner)
    if (devices_) trial_->addObserver(devices_->markerObserver());  // trial markers to Pupil Capture
    trial_->setRenderImages(true);
    trial_->start();
  } catch (const std::exception& error) {
    trial_.reset();
    recorder_.reset();
    recording_ = nullptr;
    feed_.reset();
    stopDevices();
    emit startFailed(QString::fromStdString(error.what()));
    return;
  }
  projector_ = ExperienceProjector();
  speed_ = speed;
  paused_ = false;
  runningBefore_ms_ = 0;
  framesAtSpeedChange_ = 0;
  turnsSeen_ = 0;
  learnedSeen_ = 0;
  steps_ = 0;
  runningClock_.start();
  sincePublish_.start();
  sinceMap_.start();
  if (!timer_) {
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    timer_->setSingleShot(true);
    connect(timer_, &QTimer::timeout, this, &LiveTrialWorker::tick);
  }
  emit started(recording_ && recording_->trialId() ? *recording_->trialId() : -1);
  scheduleNext();
}

void LiveTrialWorker::emergencyStop() {
  if (devices_ && devices_->robotBody()) devices_->robotBody()->emergencyStop();
}

void LiveTrialWorker::startDevices(const TrialRequest& request) {
  if (!request.usesRealSources()) return;
  devices_ = std::make_unique<DeviceSources>(request.devices);  // throws std::invalid_argument naming the source
  gazeReplay_ = request.devices.gazeCsv.has_value();
  realDrum_ = request.devices.drum.has_value();
  cameraShown_ = -1;
  sceneShown_ = -1;
  realGaze_norm_.reset();
  {
    std::lock_guard lock(sceneMutex_);
    sceneLatest_ = devices::CameraFrame{};
    sceneCount_ = 0;
  }
  // Device threads emit; this relay runs there and the controller receives queued.
  connect(
      &devices_->manager(), &devices::DeviceManager::deviceStateChanged, this,
      [this](const QString& device, devices::DeviceState state, const QString& reason) {
        emit deviceStateChanged(device, QString::fromLatin1(devices::deviceStateName(state)), reason);
      },
      Qt::DirectConnection);
  for (devices::LiveSource* source : devices_->manager().sources()) {
    if (auto* camera = dynamic_cast<devices::CameraSource*>(source)) camera_ = camera;
    if (auto* pupil = dynamic_cast<devices::PupilSource*>(source)) {
      pupil_ = pupil;
      connect(
          pupil, &devices::PupilSource::sceneFrameProcessed, this,
          [this](const devices::CameraFrame& frame) {
            std::lock_guard lock(sceneMutex_);
            sceneLatest_ = frame;
            ++sceneCount_;
          },
          Qt::DirectConnection);
    }
    emit deviceStateChanged(QString::fromStdString(source->name()),
                            QString::fromLatin1(devices::deviceStateName(source->state())),
                            QString::fromStdString(source->lastReason()));
  }
}

void LiveTrialWorker::stopDevices() {
  if (!devices_) return;
  std::vector<QString> names;
  for (devices::LiveSource* source : devices_->manager().sources())
    names.push_back(QString::fromStdString(source->name()));
  disconnect(&devices_->manager(), nullptr, this, nullptr);
  if (pupil_) disconnect(pupil_, nullptr, this, nullptr);
  camera_ = nullptr;
  pupil_ = nullptr;
  gazeReplay_ = false;
  realDrum_ = false;
  devices_.reset();  // stops every device and joins its thread
  for (const QString& name : names) emit deviceStateChanged(name, QStringLiteral("stopped"), QString());
}

void LiveTrialWorker::setSpeed(double speed) {
  if (devices_) speed = 1.0;  // real devices: real time only
  if (!trial_) {
    speed_ = speed;
    return;
  }
  // Restart the pacing from here so a speed change does not jump.
  runningBefore_ms_ = 0;
  runningClock_.restart();
  framesAtSpeedChange_ = trial_->framesStepped();
  speed_ = speed;
  scheduleNext();
}

void LiveTrialWorker::setPaused(bool paused) {
  if (!trial_ || paused == paused_) return;
  paused_ = paused;
  if (paused) {
    runningBefore_ms_ += runningClock_.elapsed();
  } else {
    runningClock_.restart();
    scheduleNext();
  }
}

void LiveTrialWorker::stop() { endTrial(true); }

void LiveTrialWorker::abort() { endTrial(false); }

void LiveTrialWorker::endTrial(bool complete) {
  if (!trial_) return;
  if (!trial_->finished()) {
    if (complete)
      trial_->stop();
    else
      trial_->abort();
  }
  finishTrial();
}

void LiveTrialWorker::scheduleNext() {
  if (!timer_ || !trial_ || paused_ || trial_->finished()) return;
  timer_->start(speed_ > 0 ? kTick_ms : 0);
}

void LiveTrialWorker::tick() {
  if (!trial_ || paused_) return;
  QElapsedTimer slice;
  slice.start();
  bool running = !trial_->finished();
  try {
    if (speed_ > 0) {
      // Frames due: real time elapsed x speed at 10 frames per second.
      const double running_ms = static_cast<double>(runningBefore_ms_ + runningClock_.elapsed());
      const auto due = framesAtSpeedChange_ + static_cast<int64_t>(running_ms * speed_ / 100.0);
      while (running && trial_->framesStepped() < due && slice.elapsed() < kMaxSlice_ms) running = trial_->stepFrame();
    } else {
      while (running && slice.elapsed() < kMaxSlice_ms) running = trial_->stepFrame();
    }
    if (running && recording_ && recording_->failure())
      throw std::runtime_error("recording stopped: " + *recording_->failure());
  } catch (const std::exception& error) {
    // An error ends the trial as aborted; what was recorded up to here is kept.
    emit failed(tr("trial aborted at %1 s: %2").arg(trial_->now_ms() / 1000.0, 0, 'f', 1).arg(error.what()));
    if (!trial_->finished()) trial_->abort();
    finishTrial();
    return;
  }
  steps_ = trial_->framesStepped();
  publish(!running);
  if (!running)
    finishTrial();
  else
    scheduleNext();
}

void LiveTrialWorker::publish(bool force) {
  if (!trial_ || (!force && sincePublish_.elapsed() < kPublishInterval_ms)) return;
  sincePublish_.restart();
  LiveBatch& batch = building_;
  if (trial_->started() && trial_->framesStepped() > 0) {
    batch.hasState = true;
    batch.steps = trial_->framesStepped();
    batch.t_s = trial_->now_ms() / 1000.0;
    const core::Agent& agent = trial_->agent();
    batch.experienceCount = agent.experiences().size();
    if (!camera_) {
      batch.robotCamera = toImage(trial_->robotCameraImage());
      const auto& faces = trial_->world().faces();
      if (!faces.empty() && trial_->world().faceDetected())
        batch.faceBox = QRectF(faces.front().x, faces.front().y, faces.front().width, faces.front().height);
    }
    if (!pupil_ && !gazeReplay_) {
      batch.sceneCamera = toImage(trial_->sceneImage());
      if (const auto gaze = trial_->gazePoint()) batch.gazePoint = QPointF(gaze->x, gaze->y);
      if (const auto box = trial_->robotFaceBox()) batch.robotFaceBox = QRectF(box->x, box->y, box->width, box->height);
      batch.attention = trial_->world().attention();
    }
    publishDeviceViews(batch);
    const auto& raw = agent.snapshot().raw;
    if (raw.size() >= 64) batch.gridCells.assign(raw.begin(), raw.begin() + 64);
    batch.joints_deg = trial_->jointAngles_deg();
    batch.currentAction = actionName(agent.executing());

    if (force || (mapDirty_ && sinceMap_.elapsed() >= kMapInterval_ms)) {
      sinceMap_.restart();
      mapDirty_ = false;
      batch.mapChanged = true;
      batch.mapPoints.clear();
      batch.mapPoints.reserve(agent.experiences().size());
      for (const core::Experience* e : agent.experiences().experiences()) {
        const auto at = projector_.position(e->id);
        if (!at) continue;
        widgets::MapPoint p;
        p.id = e->id;
        p.x = (*at)(0);
        p.y = (*at)(1);
        p.value = e->value;
        p.mass = e->mass();
        const auto dominant = e->dominantAction();
        p.dominantAction = dominant ? core::ActionRepertoire::index(*dominant) : -1;
        for (size_t a = 0; a < p.actionCounts.size(); ++a) p.actionCounts[a] = e->actionCounts[a];
        batch.mapPoints.push_back(p);
      }
      batch.currentExperience = agent.experiences().current();
      batch.neighbours.clear();
      for (const core::Neighbour& n : agent.snapshot().neighbours) batch.neighbours.push_back(n.id);
    }
    // Turns and learned markers, when the analysis changed.
    const core::TurnAnalysis& turns = trial_->turns();
    int learned = 0;
    for (const auto& outcome : turns.outcomes) learned += outcome.learned ? 1 : 0;
    if (turns.robotTurns.size() != turnsSeen_ || learned != learnedSeen_) {
      turnsSeen_ = turns.robotTurns.size();
      learnedSeen_ = learned;
      batch.turnsChanged = true;
      batch.turns = turnBlocks(turns);
      batch.learned = learnedMarkers(turns);
    }
  }
  std::lock_guard lock(batchMutex_);
  pending_.absorb(std::move(batch));
  building_ = LiveBatch{};
}

void LiveTrialWorker::publishDeviceViews(LiveBatch& batch) {
  if (camera_) {
    // The camera's latest image and the largest face the detector found in it.
    const devices::CameraFrame frame = camera_->latestFrame();
    if (!frame.image.empty() && frame.index != cameraShown_) {
      cameraShown_ = frame.index;
      batch.robotCamera = toImage(frame.image);
    }
    if (!frame.faces.empty() && camera_->state() == devices::DeviceState::Live) {
      const cv::Rect& face = frame.faces.front();
      batch.faceBox = QRectF(face.x, face.y, face.width, face.height);
    }
  }
  if (pupil_ || gazeReplay_) {
    const auto& raw = trial_->agent().snapshot().raw;
    const size_t attention = trial_->agent().layout().require("attention");
    batch.attention = attention < raw.size() && raw[attention] == 1.0;
  }
  if (pupil_) {
    devices::CameraFrame scene;
    {
      std::lock_guard lock(sceneMutex_);
      scene = sceneLatest_;
      if (sceneCount_ != sceneShown_) {
        sceneShown_ = sceneCount_;
        batch.sceneCamera = toImage(scene.image);
      }
    }
    if (!scene.image.empty()) {
      if (!scene.faces.empty()) {
        const cv::Rect& face = scene.faces.front();
        batch.robotFaceBox = QRectF(face.x, face.y, face.width, face.height);
      }
      if (realGaze_norm_ && pupil_->state() == devices::DeviceState::Live)
        batch.gazePoint =
            QPointF(realGaze_norm_->x() * scene.image.cols, (1.0 - realGaze_norm_->y()) * scene.image.rows);
    }
  }
}

void LiveTrialWorker::finishTrial() {
  if (!trial_) return;
  if (timer_) timer_->stop();
  publish(true);
  const TrialEnd end = trial_->end().value_or(TrialEnd{"aborted", "{}", trial_->now_ms()});
  const qint64 trialId = recording_ && recording_->trialId() ? *recording_->trialId() : -1;
  QString failure;
  if (recording_) {
    recording_->flush();
    if (const auto problem = recording_->failure()) failure = QString::fromStdString(*problem);
  }
  recorder_.reset();  // writes everything queued and waits for the recorder thread
  recording_ = nullptr;
  trial_.reset();
  feed_.reset();
  stopDevices();
  if (!failure.isEmpty()) emit failed(tr("recording stopped early: %1").arg(failure));
  emit finished(QString::fromStdString(end.status), QString::fromStdString(end.outcomeJson), trialId);
}

}  // namespace eiha::app
