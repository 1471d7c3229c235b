#include "app/workbench/code_page.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSplitter>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>

#include "app/runtime/video_link.h"
#include "app/workbench/code_commands.h"
#include "app/workbench/code_scheme_dialog.h"
#include "app/workbench/code_session.h"
#include "app/workbench/code_video_source.h"
#include "app/workbench/session_browser.h"
#include "app/workbench/trial_event_view.h"
#include "app/workbench/workbench_settings.h"
#include "core/analysis/coded_turns.h"
#include "widgets/action_palette.h"
#include "widgets/coding_timeline.h"
#include "widgets/video_player_view.h"

namespace eiha::app {

namespace {
constexpr int kPlayTick_ms = 15;
constexpr int64_t kStepWithoutVideo_ms = 100;  // the log's 10 Hz steps
const QString kProposedTrack = QStringLiteral("proposed");
const QString kCriterionTrack = QStringLiteral("criterion");
const double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0};

QString q(const std::string& s) { return QString::fromStdString(s); }

/// A widget holding `top` (then `bar`, if any) above `stretched`, without margins.
QWidget* column(std::initializer_list<QWidget*> top, QWidget* stretched, QLayout* bar = nullptr) {
  auto* widget = new QWidget;
  auto* layout = new QVBoxLayout(widget);
  layout->setContentsMargins(0, 0, 0, 0);
  for (QWidget* w : top) layout->addWidget(w);
  if (bar) layout->addLayout(bar);
  layout->addWidget(stretched, 1);
  return widget;
}

/// A rejection of a proposed turn (not stored: proposals are recomputed from the log).
class RejectProposalCommand : public QUndoCommand {
 public:
  RejectProposalCommand(std::vector<bool>& rejected, size_t index, std::function<void()> refresh)
      : QUndoCommand(QObject::tr("Reject proposed turn")),
        rejected_(rejected),
        index_(index),
        refresh_(std::move(refresh)) {}
  void redo() override {
    rejected_[index_] = true;
    refresh_();
  }
  void undo() override {
    rejected_[index_] = false;
    refresh_();
  }

 private:
  std::vector<bool>& rejected_;
  size_t index_;
  std::function<void()> refresh_;
};
}  // namespace

CodePage::CodePage(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("codePage"));
  setFocusPolicy(Qt::StrongFocus);
  title_ = new QLabel(tr("Double-click a trial in the list to code it."), this);
  title_->setTextFormat(Qt::RichText);
  coder_ = new QComboBox(this);
  coder_->setObjectName(QStringLiteral("coder"));
  coder_->setEditable(true);
  coder_->setMinimumWidth(140);
  coder_->lineEdit()->setPlaceholderText(tr("coder name"));
  blind_ = new QCheckBox(tr("Blind coding"), this);
  blind_->setToolTip(tr("Hide the other coders' events and the proposed turns"));
  blind_->setFocusPolicy(Qt::NoFocus);
  layout_ = new QComboBox(this);
  layout_->addItems({tr("Side by side"), tr("Robot camera"), tr("Scene camera"), tr("External video")});
  layout_->setFocusPolicy(Qt::NoFocus);
  speedBox_ = new QComboBox(this);
  for (double s : kSpeeds) speedBox_->addItem(QStringLiteral("%1x").arg(s));
  speedBox_->setCurrentIndex(2);
  speedBox_->setFocusPolicy(Qt::NoFocus);
  auto* schemeButton = new QPushButton(tr("Coding scheme..."), this);
  schemeButton->setFocusPolicy(Qt::NoFocus);
  time_ = new QLabel(this);
  time_->setObjectName(QStringLiteral("codeTime"));
  QFont mono = time_->font();
  mono.setFamily(QStringLiteral("monospace"));
  mono.setBold(true);
  time_->setFont(mono);

  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Coder:"), this));
  bar->addWidget(coder_);
  bar->addWidget(blind_);
  bar->addSpacing(12);
  bar->addWidget(new QLabel(tr("Videos:"), this));
  bar->addWidget(layout_);
  bar->addWidget(new QLabel(tr("Speed:"), this));
  bar->addWidget(speedBox_);
  bar->addWidget(schemeButton);
  bar->addStretch(1);
  bar->addWidget(time_);

  robotView_ = new widgets::VideoPlayerView(this);
  robotView_->setObjectName(QStringLiteral("robotVideo"));
  sceneView_ = new widgets::VideoPlayerView(this);
  sceneView_->setObjectName(QStringLiteral("sceneVideo"));
  externalView_ = new widgets::VideoPlayerView(this);
  externalView_->setObjectName(QStringLiteral("externalVideo"));
  videos_ = new QSplitter(Qt::Horizontal, this);
  for (auto* view : {robotView_, sceneView_, externalView_}) videos_->addWidget(view);

  criterion_ = new QLabel(this);
  criterion_->setObjectName(QStringLiteral("criterion"));
  legend_ = new QLabel(this);
  legend_->setTextFormat(Qt::RichText);
  legend_->setWordWrap(true);
  timeline_ = new widgets::CodingTimeline(this);

  auto* vertical = new QSplitter(Qt::Vertical, this);
  vertical->addWidget(videos_);
  vertical->addWidget(column({criterion_, legend_}, timeline_));
  vertical->setStretchFactor(0, 1);
  vertical->setStretchFactor(1, 1);
  vertical->setSizes({420, 480});

  auto* coding = column({title_}, vertical, bar);
  browser_ = new SessionBrowser(this);
  browser_->setObjectName(QStringLiteral("codeTrials"));
  connect(browser_, &SessionBrowser::trialActivated, this,
          [this](qint64 id) { openTrial(browser_->databasePath(), id); });
  auto* horizontal = new QSplitter(Qt::Horizontal, this);
  horizontal->addWidget(browser_);
  horizontal->addWidget(coding);
  horizontal->setStretchFactor(0, 0);
  horizontal->setStretchFactor(1, 1);
  horizontal->setSizes({300, 1300});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(horizontal, 1);

  undo_ = new QUndoStack(this);
  playTimer_ = new QTimer(this);
  playTimer_->setInterval(kPlayTick_ms);
  connect(playTimer_, &QTimer::timeout, this, &CodePage::tick);

  connect(coder_, &QComboBox::currentTextChanged, this, [this](const QString& name) {
    WorkbenchSettings::setValue(WorkbenchSettings::Coder, name.trimmed());
    cancelOpenEvent();
    // The undo history is the coder's: another coder may not undo it (the store refuses
    // changes to someone else's events).
    undo_->clear();
    if (session_) session_->setCoder(name.trimmed().toStdString());
    refreshTracks();
    timeline_->setSelectedTrack(coderTrackKey());
  });
  connect(blind_, &QCheckBox::toggled, this, [this](bool on) {
    WorkbenchSettings::setValue(WorkbenchSettings::BlindCoding, on);
    refreshTracks();
  });
  connect(layout_, &QComboBox::currentIndexChanged, this, [this](int index) {
    WorkbenchSettings::setValue(WorkbenchSettings::CodeLayout, index);
    updateVideoVisibility();
  });
  connect(speedBox_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index >= 0) setSpeed(kSpeeds[index]);
  });
  connect(schemeButton, &QPushButton::clicked, this, &CodePage::editScheme);
  connect(timeline_, &widgets::CodingTimeline::playheadRequested, this, [this](int64_t t) {
    setPlaying(false);
    setPlayhead(snapToFrame(t));
  });
  connect(timeline_, &widgets::CodingTimeline::itemRetimed, this,
          [this](const QString& track, int64_t id, int64_t start, int64_t end) {
            if (track != coderTrackKey() || !session_) return;
            const auto before = session_->event(id);
            if (!before) return;
            sessions::CodedEvent after = *before;
            after.start_ms = start;
            after.end_ms = end;
            pushChange(tr("Move edge of %1").arg(q(before->label)), id, before, after);
          });
  connect(undo_, &QUndoStack::indexChanged, this, [this] { refreshTracks(); });

  buildActions();
  blind_->setChecked(WorkbenchSettings::value(WorkbenchSettings::BlindCoding).toBool());
  layout_->setCurrentIndex(std::clamp(WorkbenchSettings::value(WorkbenchSettings::CodeLayout).toInt(), 0, 3));
  const QString savedCoder = WorkbenchSettings::value(WorkbenchSettings::Coder).toString();
  if (!savedCoder.isEmpty()) coder_->setEditText(savedCoder);
  updateVideoVisibility();
  refreshTime();
}

CodePage::~CodePage() {
  undo_->clear();  // the commands refer to the session
}

void CodePage::buildActions() {
  auto bind = [this](const QString& text, const QList<QKeySequence>& keys, auto slot) {
    auto* action = new QAction(text, this);
    action->setShortcuts(keys);
    action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(action, &QAction::triggered, this, slot);
    addAction(action);
    QStringList names;
    for (const QKeySequence& k : keys) names << k.toString(QKeySequence::NativeText);
    fixedBindings_.push_back({names.join(QStringLiteral(", ")), text});
    return action;
  };
  bind(tr("Play / pause"), {QKeySequence(Qt::Key_Space)}, [this] { setPlaying(!playing_); });
  bind(tr("One frame back"), {QKeySequence(Qt::Key_Left)}, [this] { stepFrames(-1); });
  bind(tr("One frame forward"), {QKeySequence(Qt::Key_Right)}, [this] { stepFrames(1); });
  bind(tr("One second back"), {QKeySequence(Qt::SHIFT | Qt::Key_Left)}, [this] { stepSeconds(-1); });
  bind(tr("One second forward"), {QKeySequence(Qt::SHIFT | Qt::Key_Right)}, [this] { stepSeconds(1); });
  bind(tr("Previous event of the selected track"), {QKeySequence(Qt::CTRL | Qt::Key_Left)},
       [this] { jumpToEvent(-1); });
  bind(tr("Next event of the selected track"), {QKeySequence(Qt::CTRL | Qt::Key_Right)}, [this] { jumpToEvent(1); });
  bind(tr("Select the track above"), {QKeySequence(Qt::Key_Up)}, [this] {
    const auto& tracks = timeline_->tracks();
    for (size_t i = 1; i < tracks.size(); ++i)
      if (tracks[i].key == timeline_->selectedTrack()) return timeline_->setSelectedTrack(tracks[i - 1].key);
  });
  bind(tr("Select the track below"), {QKeySequence(Qt::Key_Down)}, [this] {
    const auto& tracks = timeline_->tracks();
    for (size_t i = 0; i + 1 < tracks.size(); ++i)
      if (tracks[i].key == timeline_->selectedTrack()) return timeline_->setSelectedTrack(tracks[i + 1].key);
  });
  bind(tr("Slower (0.25x .. 4x)"), {QKeySequence(Qt::Key_BracketLeft)},
       [this] { speedBox_->setCurrentIndex(std::max(0, speedBox_->currentIndex() - 1)); });
  bind(tr("Faster (0.25x .. 4x)"), {QKeySequence(Qt::Key_BracketRight)},
       [this] { speedBox_->setCurrentIndex(std::min(speedBox_->count() - 1, speedBox_->currentIndex() + 1)); });
  bind(tr("Zoom the timeline in"), {QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal)},
       [this] { timeline_->zoom(2.0, playhead_ms_); });
  bind(tr("Zoom the timeline out"), {QKeySequence(Qt::Key_Minus)}, [this] { timeline_->zoom(0.5, playhead_ms_); });
  bind(tr("Cancel the open state event"), {QKeySequence(Qt::Key_Escape)}, [this] { cancelOpenEvent(); });
  bind(tr("Delete the selected event"), {QKeySequence(Qt::Key_Delete)}, [this] { deleteSelected(); });
  bind(tr("Relabel the selected event"), {QKeySequence(Qt::Key_F2)}, [this] {
    const auto handle = selectedEvent();
    if (!handle) return;
    QStringList names;
    for (const auto& c : scheme_) names << q(c.name);
    bool ok = false;
    const QString label = QInputDialog::getItem(this, tr("Relabel"), tr("Code:"), names, 0, false, &ok);
    if (ok) relabelSelected(label);
  });
  bind(tr("Comment on the selected event"), {QKeySequence(Qt::Key_F3)}, [this] {
    const auto handle = selectedEvent();
    if (!handle || !session_) return;
    const auto e = session_->event(*handle);
    bool ok = false;
    const QString text =
        QInputDialog::getMultiLineText(this, tr("Comment"), tr("Comment:"), e ? q(e->comment) : QString(), &ok);
    if (ok) commentSelected(text);
  });
  bind(tr("Accept the proposed turn under the playhead"), {QKeySequence(Qt::Key_Return), QKeySequence(Qt::Key_Enter)},
       [this] { acceptProposal(); });
  bind(tr("Reject the proposed turn under the playhead"), {QKeySequence(Qt::Key_Backspace)},
       [this] { rejectProposal(); });
  bind(tr("Shift the external video one frame earlier (aligning it)"), {QKeySequence(Qt::ALT | Qt::Key_Left)},
       [this] { nudgeExternal(-1); });
  bind(tr("Shift the external video one frame later (aligning it)"), {QKeySequence(Qt::ALT | Qt::Key_Right)},
       [this] { nudgeExternal(1); });
  QAction* undo = undo_->createUndoAction(this, tr("Undo"));
  undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
  QAction* redo = undo_->createRedoAction(this, tr("Redo"));
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  for (QAction* a : {undo, redo}) {
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(a);
  }
  fixedBindings_.push_back({QKeySequence(Qt::CTRL | Qt::Key_Z).toString(QKeySequence::NativeText), tr("Undo")});
  fixedBindings_.push_back({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z).toString(QKeySequence::NativeText) +
                                QStringLiteral(", ") +
                                QKeySequence(Qt::CTRL | Qt::Key_Y).toString(QKeySequence::NativeText),
                            tr("Redo")});
  fixedBindings_.push_back({tr("Click on the timeline"), tr("Move the playhead")});
  fixedBindings_.push_back({tr("Drag an edge"), tr("Move the start or end of a coded event (snaps to frames)")});
  fixedBindings_.push_back({tr("Wheel / Shift+wheel"), tr("Zoom / scroll the timeline")});
}

std::vector<KeyBinding> CodePage::keyBindings() const {
  std::vector<KeyBinding> bindings = fixedBindings_;
  for (const sessions::Code& c : scheme_)
    if (!c.key.empty())
      bindings.push_back({q(c.key), c.kind == sessions::CodeKind::State
                                        ? tr("Start / stop \"%1\" at the playhead").arg(q(c.name))
                                    : c.name == core::coding_labels::kNote
                                        ? tr("Code \"%1\" at the playhead (asks for its text)").arg(q(c.name))
                                        : tr("Code \"%1\" at the playhead").arg(q(c.name))});
  return bindings;
}

void CodePage::rebuildCodeActions() {
  for (QAction* a : codeActions_) delete a;
  codeActions_.clear();
  QStringList legend;
  for (const sessions::Code& c : scheme_) {
    legend << QStringLiteral("<span style='background:%1'>&nbsp;&nbsp;&nbsp;</span> <b>%2</b> %3%4")
                  .arg(q(c.colour), c.key.empty() ? QStringLiteral("-") : q(c.key).toHtmlEscaped(),
                       q(c.name).toHtmlEscaped(),
                       c.kind == sessions::CodeKind::State    ? QString()
                       : c.name == core::coding_labels::kNote ? tr(" (point, with its text)")
                                                              : tr(" (point)"));
    if (c.key.empty()) continue;
    auto* action = new QAction(q(c.name), this);
    action->setShortcut(QKeySequence(q(c.key)));
    action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    const QString name = q(c.name);
    connect(action, &QAction::triggered, this, [this, name] { pressCode(name); });
    addAction(action);
    codeActions_.push_back(action);
  }
  legend_->setText(legend.join(QStringLiteral(" &nbsp; ")));
}

bool CodePage::openTrial(const QString& databasePath, qint64 trialId) {
  setPlaying(false);
  undo_->clear();
  openCode_.reset();
  timeline_->setOpenEvent({}, std::nullopt);
  try {
    auto data = std::make_unique<CodeTrial>(loadCodeTrial(databasePath.toStdString(), trialId));
    auto session = std::make_unique<CodeSession>(databasePath.toStdString(), trialId);
    scheme_ = session->store().ensureScheme(data->trial.study);
    trial_ = std::move(data);
    session_ = std::move(session);
  } catch (const std::exception& error) {
    lastError_ = tr("Cannot open trial %1 of %2: %3").arg(trialId).arg(databasePath, QString::fromUtf8(error.what()));
    title_->setText(lastError_.toHtmlEscaped());
    return false;
  }
  lastError_.clear();
  session_->setCoder(coder().toStdString());
  connect(session_.get(), &CodeSession::changed, this, &CodePage::codingChanged);
  connect(session_.get(), &CodeSession::changedElsewhere, this, [this] {
    refreshTracks();
    emit codingChanged();
  });
  rejected_.assign(trial_->proposals.size(), false);
  const sessions::TrialRow& t = trial_->trial;
  title_->setText(tr("<b>Trial %1</b>: %2 / %3, condition %4, %5, %6")
                      .arg(t.id)
                      .arg(q(t.study).toHtmlEscaped(), q(t.participant).toHtmlEscaped(), q(t.condition).toHtmlEscaped(),
                           q(t.status), widgets::formatTime_ms(trial_->duration_ms)) +
                  (trial_->proposalError.isEmpty()
                       ? QString()
                       : tr(" &mdash; no proposed turns: %1").arg(trial_->proposalError.toHtmlEscaped())));
  // Coders known to the study, the remembered one first.
  const QString current = coder();
  coder_->blockSignals(true);
  coder_->clear();
  for (const std::string& name : session_->store().coders()) coder_->addItem(q(name));
  coder_->setEditText(current);
  coder_->blockSignals(false);

  auto showVideo = [this](widgets::VideoPlayerView* view, const CodeTrial::Video* video, const QString& name) {
    view->clearVideo();
    if (!video) return;
    try {
      view->setVideo(std::make_shared<CodeVideoSource>(video->path.toStdString()), video->frameTimes_ms, name);
    } catch (const std::exception& error) {
      view->setPlaceholderText(QString::fromUtf8(error.what()));
    }
  };
  showVideo(robotView_, trial_->video("robot_camera"), tr("robot camera"));
  showVideo(sceneView_, trial_->video("scene_camera"), tr("scene camera"));
  externalLink_.reset();
  if (!trial_->links.empty())
    externalLink_ = trial_->links.front();  // kept when its file is missing: it can be relinked
  showExternal();
  emit externalLinkChanged();
  updateVideoVisibility();
  timeline_->setDuration(std::max<int64_t>(trial_->duration_ms, 1000));
  timeline_->setVisibleRange(0, std::min<int64_t>(std::max<int64_t>(trial_->duration_ms, 1000), 60'000));
  rebuildCodeActions();
  refreshTracks();
  setPlayhead(stepTimes_ms_.empty() ? 0 : stepTimes_ms_.front());
  emit trialOpened(trialId);
  return true;
}

void CodePage::setCoder(const QString& name) { coder_->setEditText(name); }

QString CodePage::coder() const { return coder_->currentText().trimmed(); }

void CodePage::setBlindCoding(bool blind) { blind_->setChecked(blind); }

bool CodePage::blindCoding() const { return blind_->isChecked(); }

void CodePage::setVideoLayout(VideoLayout layout) { layout_->setCurrentIndex(static_cast<int>(layout)); }

widgets::VideoPlayerView* CodePage::player(VideoLayout which) const {
  switch (which) {
    case VideoLayout::RobotCamera:
      return robotView_;
    case VideoLayout::SceneCamera:
      return sceneView_;
    case VideoLayout::External:
      return externalView_;
    case VideoLayout::SideBySide:
      break;
  }
  return robotView_;
}

void CodePage::updateVideoVisibility() {
  const auto layout = static_cast<VideoLayout>(layout_->currentIndex());
  robotView_->setVisible(layout == VideoLayout::SideBySide || layout == VideoLayout::RobotCamera);
  sceneView_->setVisible((layout == VideoLayout::SideBySide && sceneView_->hasVideo()) ||
                         layout == VideoLayout::SceneCamera);
  externalView_->setVisible((layout == VideoLayout::SideBySide && externalView_->hasVideo()) ||
                            layout == VideoLayout::External);
  // Frame steps follow the first shown video that has frames.
  stepTimes_ms_.clear();
  for (auto* view : {robotView_, sceneView_, externalView_})
    if (view->isVisibleTo(this) && view->frameCount() > 0) {
      stepTimes_ms_ = view->trialFrameTimes();
      break;
    }
  if (stepTimes_ms_.empty())
    for (auto* view : {robotView_, sceneView_, externalView_})
      if (view->frameCount() > 0) {
        stepTimes_ms_ = view->trialFrameTimes();
        break;
      }
  if (stepTimes_ms_.empty() && trial_)
    for (int64_t t = 0; t <= trial_->duration_ms; t += kStepWithoutVideo_ms) stepTimes_ms_.push_back(t);
  timeline_->setSnapTimes(stepTimes_ms_);
}

int64_t CodePage::snapToFrame(int64_t t_ms) const {
  if (stepTimes_ms_.empty()) return std::max<int64_t>(0, t_ms);
  auto it = std::upper_bound(stepTimes_ms_.begin(), stepTimes_ms_.end(), t_ms);
  if (it == stepTimes_ms_.begin()) return stepTimes_ms_.front();
  return *(it - 1);
}

void CodePage::setPlayhead(int64_t t_ms) {
  const int64_t end = trial_ ? std::max(trial_->duration_ms, stepTimes_ms_.empty() ? 0 : stepTimes_ms_.back()) : 0;
  playhead_ms_ = std::clamp<int64_t>(t_ms, 0, end);
  for (auto* view : {robotView_, sceneView_, externalView_})
    if (view->hasVideo() && view->isVisibleTo(this)) view->showTime(playhead_ms_);
  timeline_->setPlayhead(playhead_ms_);
  refreshTime();
}

void CodePage::refreshTime() {
  QString text = widgets::formatTime_ms(playhead_ms_);
  for (auto* view : {robotView_, sceneView_, externalView_})
    if (view->hasVideo() && view->isVisibleTo(this)) {
      const auto frame = view->frameAt(playhead_ms_);
      text += tr("   frame %1").arg(frame ? QString::number(*frame) : QStringLiteral("-"));
      break;
    }
  if (playing_) text += tr("   playing %1x").arg(speed_);
  time_->setText(text);
}

void CodePage::stepFrames(int frames) {
  setPlaying(false);
  if (stepTimes_ms_.empty()) return;
  auto it = std::upper_bound(stepTimes_ms_.begin(), stepTimes_ms_.end(), playhead_ms_);
  int64_t index = static_cast<int64_t>(it - stepTimes_ms_.begin()) - 1;  // -1 = before the first frame
  index = std::clamp<int64_t>(index + frames, 0, static_cast<int64_t>(stepTimes_ms_.size()) - 1);
  setPlayhead(stepTimes_ms_[static_cast<size_t>(index)]);
}

void CodePage::stepSeconds(double seconds) {
  setPlaying(false);
  setPlayhead(snapToFrame(playhead_ms_ + static_cast<int64_t>(std::llround(seconds * 1000.0))));
}

void CodePage::setPlaying(bool playing) {
  if (playing == playing_) return;
  if (playing && !trial_) return;
  playing_ = playing;
  if (playing) {
    playStart_ms_ = static_cast<double>(playhead_ms_);
    playClock_.start();
    playTimer_->start();
  } else {
    playTimer_->stop();
    setPlayhead(snapToFrame(playhead_ms_));
  }
  refreshTime();
}

void CodePage::tick() {
  const double t = playStart_ms_ + playClock_.elapsed() * speed_;
  const int64_t end = trial_ ? trial_->duration_ms : 0;
  if (t >= end) {
    setPlayhead(end);
    setPlaying(false);
    return;
  }
  setPlayhead(static_cast<int64_t>(t));
}

void CodePage::setSpeed(double factor) {
  factor = std::clamp(factor, 0.25, 4.0);
  if (playing_) {
    playStart_ms_ = static_cast<double>(playhead_ms_);
    playClock_.restart();
  }
  speed_ = factor;
  for (int i = 0; i < static_cast<int>(std::size(kSpeeds)); ++i)
    if (kSpeeds[i] == factor && speedBox_->currentIndex() != i) speedBox_->setCurrentIndex(i);
  refreshTime();
}

void CodePage::jumpToEvent(int direction) {
  const widgets::CodingTimeline::Track* track = timeline_->track(timeline_->selectedTrack());
  if (!track) return;
  std::vector<int64_t> edges;
  for (const auto& item : track->items) {
    edges.push_back(item.start_ms);
    if (!item.point()) edges.push_back(item.end_ms);
  }
  std::sort(edges.begin(), edges.end());
  setPlaying(false);
  if (direction > 0) {
    const auto it = std::upper_bound(edges.begin(), edges.end(), playhead_ms_);
    if (it != edges.end()) setPlayhead(*it);
  } else {
    const auto it = std::lower_bound(edges.begin(), edges.end(), playhead_ms_);
    if (it != edges.begin()) setPlayhead(*(it - 1));
  }
}

const sessions::Code* CodePage::code(const QString& name) const {
  for (const sessions::Code& c : scheme_)
    if (q(c.name) == name) return &c;
  return nullptr;
}

QString CodePage::coderTrackKey() const { return QStringLiteral("coder:") + coder(); }

void CodePage::pushChange(const QString& text, int64_t handle, std::optional<sessions::CodedEvent> before,
                          std::optional<sessions::CodedEvent> after) {
  if (!session_) return;
  try {
    auto* command = new CodedEventCommand(*session_, text, handle, std::move(before), std::move(after));
    undo_->push(command);  // redo() runs now: the change is in the database when push returns
    if (command->handle() != 0 && session_->event(command->handle())) timeline_->setSelectedItem(command->handle());
  } catch (const std::exception& error) {
    lastError_ = QString::fromUtf8(error.what());
    QMessageBox::warning(this, tr("Coding"), lastError_);
  }
  refreshTracks();
}

void CodePage::pressCode(const QString& name) {
  const sessions::Code* c = code(name);
  if (!c || !trial_) return;
  if (coder().isEmpty()) {
    lastError_ = tr("Choose a coder name before coding.");
    criterion_->setText(lastError_);
    coder_->setFocus();
    return;
  }
  const int64_t t = snapToFrame(playhead_ms_);
  sessions::CodedEvent event;
  event.trialId = trial_->trial.id;
  event.coder = coder().toStdString();
  event.label = c->name;
  event.source = sessions::CodedEventSource::Manual;
  if (c->kind == sessions::CodeKind::Point) {
    event.start_ms = event.end_ms = t;
    if (c->name == core::coding_labels::kNote)
      promptNote(event);
    else
      pushChange(tr("Code %1").arg(name), 0, std::nullopt, event);
    return;
  }
  if (openCode_ && *openCode_ == name) {
    event.start_ms = std::min(openStart_ms_, t);
    event.end_ms = std::max(openStart_ms_, t);
    openCode_.reset();
    timeline_->setOpenEvent({}, std::nullopt);
    pushChange(tr("Code %1").arg(name), 0, std::nullopt, event);
    return;
  }
  if (openCode_) pressCode(*openCode_);  // another state code open: it ends here
  openCode_ = name;
  openStart_ms_ = t;
  timeline_->setOpenEvent(coderTrackKey(), t, name, QColor(q(c->colour)));
}

void CodePage::promptNote(sessions::CodedEvent event) {
  setPlaying(false);
  auto* prompt = new QInputDialog(this);
  prompt->setObjectName(QStringLiteral("notePrompt"));
  prompt->setAttribute(Qt::WA_DeleteOnClose);
  prompt->setWindowTitle(tr("Note"));
  prompt->setLabelText(
      tr("Note at %1 (Enter stores it, Esc codes nothing):").arg(widgets::formatTime_ms(event.start_ms)));
  prompt->setInputMode(QInputDialog::TextInput);
  prompt->resize(440, prompt->sizeHint().height());
  connect(prompt, &QInputDialog::textValueSelected, this, [this, event](const QString& text) mutable {
    // The window-modal prompt keeps the trial and the coder from changing meanwhile; checked all the same.
    if (!trial_ || trial_->trial.id != event.trialId || coder().toStdString() != event.coder) return;
    event.comment = text.trimmed().toStdString();
    pushChange(tr("Code %1").arg(q(event.label)), 0, std::nullopt, event);
  });
  prompt->open();
}

void CodePage::cancelOpenEvent() {
  openCode_.reset();
  timeline_->setOpenEvent({}, std::nullopt);
}

std::optional<int64_t> CodePage::selectedEvent() const {
  if (timeline_->selectedTrack() != coderTrackKey()) return std::nullopt;
  const auto id = timeline_->selectedItem();
  if (!id || !session_) return std::nullopt;
  for (const auto& e : events_)
    if (e.id == *id) return id;
  return std::nullopt;
}

void CodePage::selectEvent(std::optional<int64_t> handle) {
  timeline_->setSelectedTrack(coderTrackKey());
  timeline_->setSelectedItem(handle);
}

void CodePage::deleteSelected() {
  const auto handle = selectedEvent();
  if (!handle) return;
  const auto before = session_->event(*handle);
  if (before) pushChange(tr("Delete %1").arg(q(before->label)), *handle, before, std::nullopt);
}

void CodePage::relabelSelected(const QString& label) {
  const auto handle = selectedEvent();
  if (!handle || !code(label)) return;
  const auto before = session_->event(*handle);
  if (!before || q(before->label) == label) return;
  sessions::CodedEvent after = *before;
  after.label = label.toStdString();
  pushChange(tr("Relabel as %1").arg(label), *handle, before, after);
}

void CodePage::commentSelected(const QString& comment) {
  const auto handle = selectedEvent();
  if (!handle) return;
  const auto before = session_->event(*handle);
  if (!before) return;
  sessions::CodedEvent after = *before;
  after.comment = comment.toStdString();
  pushChange(tr("Comment"), *handle, before, after);
}

bool CodePage::proposalDone(size_t index) const {
  const core::ProposedTurn& p = trial_->proposals[index];
  const std::string me = coder().toStdString();
  for (const auto& e : events_)
    if (e.coder == me && e.source == sessions::CodedEventSource::ProposedAccepted && e.label == p.label &&
        e.start_ms < std::max(p.end_ms, p.start_ms + 1) && std::max(e.end_ms, e.start_ms + 1) > p.start_ms)
      return true;
  return false;
}

std::vector<size_t> CodePage::openProposals() const {
  std::vector<size_t> open;
  if (!trial_) return open;
  for (size_t i = 0; i < trial_->proposals.size(); ++i)
    if (!rejected_[i] && !proposalDone(i)) open.push_back(i);
  return open;
}

std::optional<size_t> CodePage::proposalUnderPlayhead() const {
  if (!trial_ || blindCoding()) return std::nullopt;
  std::optional<size_t> best;
  for (size_t i : openProposals()) {
    const core::ProposedTurn& p = trial_->proposals[i];
    if (p.start_ms <= playhead_ms_ && playhead_ms_ <= p.end_ms) {
      // The selected proposal wins; else the one starting last (the innermost).
      if (timeline_->selectedTrack() == kProposedTrack && timeline_->selectedItem() == static_cast<int64_t>(i))
        return i;
      if (!best || trial_->proposals[*best].start_ms <= p.start_ms) best = i;
    }
  }
  return best;
}

bool CodePage::acceptProposal() {
  const auto index = proposalUnderPlayhead();
  if (!index || coder().isEmpty()) return false;
  const core::ProposedTurn& p = trial_->proposals[*index];
  sessions::CodedEvent event;
  event.trialId = trial_->trial.id;
  event.coder = coder().toStdString();
  event.label = p.label;
  event.start_ms = p.start_ms;
  event.end_ms = p.end_ms;
  event.source = sessions::CodedEventSource::ProposedAccepted;
  pushChange(tr("Accept proposed %1").arg(q(p.label)), 0, std::nullopt, event);
  return true;
}

bool CodePage::rejectProposal() {
  const auto index = proposalUnderPlayhead();
  if (!index) return false;
  undo_->push(new RejectProposalCommand(rejected_, *index, [this] { refreshTracks(); }));
  return true;
}

std::vector<sessions::CodedEvent> CodePage::coderEvents() const {
  std::vector<sessions::CodedEvent> mine;
  const std::string me = coder().toStdString();
  for (const auto& e : events_)
    if (e.coder == me) mine.push_back(e);
  return mine;
}

QString CodePage::criterionText() const { return criterion_->text(); }

void CodePage::refreshTracks() {
  if (!trial_ || !session_) {
    timeline_->setTracks({});
    return;
  }
  try {
    events_ = session_->events();
  } catch (const std::exception& error) {
    lastError_ = QString::fromUtf8(error.what());
  }
  auto colourOf = [this](const std::string& label) {
    for (const auto& c : scheme_)
      if (c.name == label) return QColor(q(c.colour));
    return QColor(Qt::gray);
  };
  using Track = widgets::CodingTimeline::Track;
  using Item = widgets::CodingTimeline::Item;
  std::vector<Track> tracks;
  // The robot's log: actions, face lost, beats, scores.
  const TrialEventBlocks blocks = blocksOfEvents(trial_->events);
  Track actions{QStringLiteral("actions"), tr("robot actions"), {}, {}, false};
  for (const auto& b : blocks.actions) {
    const auto start = static_cast<int64_t>(std::llround(b.start_s * 1000));
    const auto end = b.end_s ? static_cast<int64_t>(std::llround(*b.end_s * 1000)) : trial_->duration_ms;
    actions.items.push_back(
        {start, start, std::max(end, start + 1), b.name, widgets::ActionPalette::actionColour(b.action)});
  }
  tracks.push_back(std::move(actions));
  Track face{QStringLiteral("face"), tr("face lost"), {}, {}, false};
  for (const auto& [lost, found] : blocks.faceLost_s) {
    const auto start = static_cast<int64_t>(std::llround(lost * 1000));
    const auto end = found ? static_cast<int64_t>(std::llround(*found * 1000)) : trial_->duration_ms;
    face.items.push_back({start, start, std::max(end, start + 1), tr("face lost"), QColor(0x9a, 0x9a, 0xa6)});
  }
  tracks.push_back(std::move(face));
  Track beats{QStringLiteral("beats"), tr("beats"), {}, {}, false};
  for (const auto& [t, velocity] : blocks.humanBeats_s) {
    const auto ms = static_cast<int64_t>(std::llround(t * 1000));
    beats.items.push_back(
        {ms, ms, ms, tr("beat %1").arg(velocity, 0, 'f', 2), widgets::ActionPalette::behaviourColour(1)});
  }
  for (double t : blocks.robotHits_s) {
    const auto ms = static_cast<int64_t>(std::llround(t * 1000));
    beats.items.push_back({ms, ms, ms, tr("robot hit"), QColor(0x55, 0x55, 0x55)});
  }
  std::sort(beats.items.begin(), beats.items.end(),
            [](const Item& a, const Item& b) { return a.start_ms < b.start_ms; });
  tracks.push_back(std::move(beats));
  Track scores{QStringLiteral("scores"), tr("gaze, scores"), {}, {}, false};
  widgets::CodingTimeline::Curve attention{tr("gaze on robot"), QColor(0x2c, 0x7f, 0xb8), {}};
  widgets::CodingTimeline::Curve hide{tr("hide score"), widgets::ActionPalette::behaviourColour(0), {}};
  widgets::CodingTimeline::Curve drum{tr("drum score"), widgets::ActionPalette::behaviourColour(1), {}};
  for (const auto& s : trial_->scores) {
    attention.samples.emplace_back(s.t_ms, s.attention);
    hide.samples.emplace_back(s.t_ms, s.hide);
    drum.samples.emplace_back(s.t_ms, s.drum);
  }
  scores.curves = {attention, hide, drum};
  tracks.push_back(std::move(scores));
  // Proposed turns (hidden in blind coding).
  if (!blindCoding()) {
    Track proposed{kProposedTrack, tr("proposed turns"), {}, {}, false};
    // Open proposals in the code's colour; those the coder accepted faded and ticked; rejected ones gone.
    for (size_t i = 0; i < trial_->proposals.size(); ++i) {
      if (rejected_[i]) continue;
      const auto& p = trial_->proposals[i];
      const bool done = proposalDone(i);
      QColor colour = colourOf(p.label);
      colour.setAlpha(done ? 60 : 170);
      proposed.items.push_back({static_cast<int64_t>(i), p.start_ms, p.end_ms,
                                done ? QStringLiteral("\u2713 ") + q(p.label) : q(p.label), colour});
    }
    tracks.push_back(std::move(proposed));
  }
  // One track per coder: the current coder's editable, the others read-only (hidden in blind coding).
  std::map<std::string, Track> coders;
  const std::string me = coder().toStdString();
  if (!me.empty()) coders[me] = Track{coderTrackKey(), tr("%1 (coding)").arg(coder()), {}, {}, true};
  std::vector<core::CodedTurn> turns;
  for (const auto& e : events_) {
    if (e.coder != me && blindCoding()) continue;
    Track& track = coders[e.coder];
    if (track.key.isEmpty()) track = Track{QStringLiteral("coder:") + q(e.coder), q(e.coder), {}, {}, false};
    QString label = q(e.label);
    if (!e.comment.empty()) label += QStringLiteral(" \u270e");
    track.items.push_back({e.id, e.start_ms, e.end_ms, label, colourOf(e.label)});
    if (e.coder == me)
      if (auto turn = core::codedTurnFromLabel(e.label, e.start_ms, e.end_ms)) turns.push_back(*turn);
  }
  if (!me.empty()) tracks.push_back(std::move(coders[me]));
  for (auto& [name, track] : coders)
    if (name != me) tracks.push_back(std::move(track));
  // The learning criterion from the coder's own events.
  Track criterion{kCriterionTrack, tr("criterion (%1)").arg(me.empty() ? tr("no coder") : coder()), {}, {}, false};
  QStringList summary;
  if (!me.empty()) {
    const core::CodedTurnAnalysis analysis = core::analyseCodedTurns(turns);
    const core::TurnCriterion rule;
    // While coding, the latest robot turn usually waits for its answer: the
    // criterion counts it as unanswered, the view shows the run before it.
    std::optional<core::CodedTurnAnalysis> beforeLatest;
    if (!analysis.robotEvents.empty() && !analysis.answers.back()) {
      const core::CodedTurn latest = analysis.robotEvents.back();
      std::vector<core::CodedTurn> earlier;
      for (const core::CodedTurn& t : turns)
        if (!(t == latest)) earlier.push_back(t);
      beforeLatest = core::analyseCodedTurns(earlier);
    }
    for (int b = 0; b < core::kBehaviourCount; ++b) {
      const auto game = static_cast<core::Behaviour>(b);
      const core::CodedBehaviourOutcome& outcome = analysis.outcome(game);
      const QColor colour = widgets::ActionPalette::behaviourColour(b);
      for (size_t index : outcome.learningRun) {
        const core::CodedTurn& t = analysis.robotEvents[index];
        QColor faded = colour;
        faded.setAlpha(90);
        criterion.items.push_back(
            {-1 - static_cast<int64_t>(index), t.start_ms, std::max(t.end_ms, t.start_ms + 1), tr("run"), faded});
      }
      if (outcome.learned && outcome.learned_ms) {
        criterion.items.push_back({-1000 - b, *outcome.learned_ms, *outcome.learned_ms,
                                   tr("%1 learned").arg(gameName(game)), colour.darker(140)});
        summary << tr("%1: learned at %2 (%3 s after its first robot turn)")
                       .arg(gameName(game), widgets::formatTime_ms(*outcome.learned_ms))
                       .arg(outcome.learningTime_s.value_or(0), 0, 'f', 1);
      } else {
        const bool awaiting = beforeLatest && analysis.robotEvents.back().game == game;
        summary << tr("%1: run %2 of %3 (%4 robot turns, %5 answered%6)")
                       .arg(gameName(game))
                       .arg(awaiting ? beforeLatest->outcome(game).currentRun : outcome.currentRun)
                       .arg(rule.consecutiveTurns)
                       .arg(outcome.robotTurns)
                       .arg(outcome.answeredTurns)
                       .arg(awaiting ? tr("; the latest awaits its answer") : QString());
      }
    }
    std::sort(criterion.items.begin(), criterion.items.end(),
              [](const Item& a, const Item& b) { return a.start_ms < b.start_ms; });
  } else {
    summary << tr("Choose a coder name to code (the learning criterion is computed from that coder's events).");
  }
  tracks.push_back(std::move(criterion));
  const QString selected = timeline_->selectedTrack();
  const auto selectedItem = timeline_->selectedItem();
  timeline_->setTracks(std::move(tracks));
  if (timeline_->track(selected)) {
    timeline_->setSelectedTrack(selected);
    timeline_->setSelectedItem(selectedItem);
  } else if (!me.empty()) {
    timeline_->setSelectedTrack(coderTrackKey());
  }
  if (openCode_)
    timeline_->setOpenEvent(coderTrackKey(), openStart_ms_, *openCode_, colourOf(openCode_->toStdString()));
  criterion_->setText(summary.join(QStringLiteral("   \u00b7   ")));
}

void CodePage::setScheme(std::vector<sessions::Code> codes) {
  if (!session_ || !trial_) return;
  try {
    std::vector<int64_t> kept;
    for (const auto& c : codes)
      if (c.id) kept.push_back(c.id);
    for (const auto& old : scheme_)
      if (std::find(kept.begin(), kept.end(), old.id) == kept.end()) session_->store().removeCode(old.id);
    for (size_t i = 0; i < codes.size(); ++i) {
      sessions::Code c = codes[i];
      c.study = trial_->trial.study;
      c.position = static_cast<int>(i);
      if (c.id)
        session_->store().updateCode(c);
      else
        session_->store().insertCode(c);
    }
    lastError_.clear();
  } catch (const std::exception& error) {
    lastError_ = QString::fromUtf8(error.what());
  }
  scheme_ = session_->store().codes(trial_->trial.study);
  rebuildCodeActions();
  refreshTracks();
}

std::vector<KeyBinding> CodePage::reservedKeys() const {
  std::vector<KeyBinding> reserved = fixedBindings_;
  reserved.insert(reserved.end(), windowKeys_.begin(), windowKeys_.end());
  return reserved;
}

void CodePage::editScheme() {
  if (!trial_) return;
  CodeSchemeDialog dialog(scheme_, reservedKeys(), this);
  if (dialog.exec() == QDialog::Accepted) {
    setScheme(dialog.codes());
    if (!lastError_.isEmpty()) QMessageBox::warning(this, tr("Coding scheme"), lastError_);
  }
}

std::vector<int64_t> CodePage::externalFrameTimes(CodeVideoSource& source) {
  // An external file has no capture times: its frames are timed by the container's frame rate.
  const double fps = source.nominalFps() > 0 ? source.nominalFps() : 25.0;
  std::vector<int64_t> times;
  const int64_t count = source.reportedFrameCount();
  times.reserve(static_cast<size_t>(std::max<int64_t>(count, 0)));
  for (int64_t i = 0; i < count; ++i) times.push_back(static_cast<int64_t>(std::llround(i * 1000.0 / fps)));
  return times;
}

void CodePage::showExternal() {
  externalView_->clearVideo();
  if (!externalLink_ || !session_) return;
  const QString path = q(session_->store().absoluteVideoPath(*externalLink_));
  try {
    auto source = std::make_shared<CodeVideoSource>(path.toStdString());
    externalView_->setVideo(source, externalFrameTimes(*source),
                            externalLink_->label.empty() ? QFileInfo(path).fileName() : q(externalLink_->label),
                            externalLink_->offset_ms);
  } catch (const std::exception& error) {
    externalView_->setPlaceholderText(QString::fromUtf8(error.what()));
  }
}

bool CodePage::linkVideo(const QString& path, int64_t offset_ms, const QString& label) {
  if (!session_ || !trial_) {
    lastError_ = tr("Open a trial in Code mode to link a video to it.");
    return false;
  }
  try {
    // The trial's first link is the one shown (externalLink_): linking again replaces it.
    externalLink_ = linkTrialVideo(session_->store(), trial_->trial.id, path.toStdString(), offset_ms,
                                   label.trimmed().toStdString());
    lastError_.clear();
  } catch (const std::exception& error) {
    // linkTrialVideo's reasons name the file.
    lastError_ = tr("Cannot link a video to trial %1: %2").arg(trial_->trial.id).arg(QString::fromUtf8(error.what()));
    return false;
  }
  showExternal();
  updateVideoVisibility();
  setPlayhead(playhead_ms_);
  emit externalLinkChanged();
  return true;
}

bool CodePage::unlinkVideo() {
  if (!externalLink_ || !session_) return false;
  try {
    session_->store().removeVideoLink(externalLink_->id);
  } catch (const std::exception& error) {
    lastError_ = QString::fromUtf8(error.what());
    return false;
  }
  externalLink_.reset();
  showExternal();
  updateVideoVisibility();
  setPlayhead(playhead_ms_);
  emit externalLinkChanged();
  return true;
}

void CodePage::nudgeExternal(int frames) {
  if (!externalLink_ || !externalView_->hasVideo() || externalView_->frameCount() < 2) return;
  const int64_t frame_ms = externalView_->frameTime(1) - externalView_->frameTime(0);
  externalLink_->offset_ms += frames * frame_ms;
  try {
    session_->store().updateVideoLink(*externalLink_);
  } catch (const std::exception& error) {
    lastError_ = QString::fromUtf8(error.what());
  }
  externalView_->setOffset(externalLink_->offset_ms);
  updateVideoVisibility();
  setPlayhead(playhead_ms_);
  emit externalLinkChanged();
}

}  // namespace eiha::app
