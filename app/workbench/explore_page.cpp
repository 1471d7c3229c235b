#include "app/workbench/explore_page.h"

#include <QApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPointer>
#include <QProgressBar>
#include <QSignalBlocker>
#include <QSlider>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QThread>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "app/workbench/live_batch.h"
#include "app/workbench/session_browser.h"
#include "app/workbench/video_frame_reader.h"
#include "core/action_repertoire.h"
#include "core/analysis/interaction_log.h"
#include "core/analysis/turn_analysis.h"
#include "core/sensor_layout.h"
#include "widgets/action_timeline.h"
#include "widgets/drum_strip.h"
#include "widgets/experience_map_view.h"
#include "widgets/experience_table_model.h"
#include "widgets/robot_camera_view.h"
#include "widgets/scores_plot.h"

namespace eiha::app {

namespace {
constexpr double kFrameRate_hz = 10.0;
constexpr double kDrumWindow_s = 30.0;
/// While the slider moves, a new position is shown at most every 40 ms (25 per
/// second): each one repaints the map, the table and the whole-trial plots.
constexpr int kScrubInterval_ms = 40;
/// The experience table is rebuilt once the slider rests this long.
constexpr int kTableSettle_ms = 150;
}  // namespace

ExplorePage::ExplorePage(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("explorePage"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  splitter_ = new QSplitter(Qt::Horizontal, this);
  splitter_->setObjectName(QStringLiteral("exploreSplitter"));
  layout->addWidget(splitter_);

  // Left: trials and the experience table.
  auto* left = new QSplitter(Qt::Vertical, splitter_);
  browser_ = new SessionBrowser(left);
  tableModel_ = new widgets::ExperienceTableModel(this);
  tableProxy_ = new QSortFilterProxyModel(this);
  tableProxy_->setSourceModel(tableModel_);
  tableProxy_->setSortRole(widgets::ExperienceTableModel::kSortRole);
  table_ = new QTableView(left);
  table_->setObjectName(QStringLiteral("experienceTable"));
  table_->setModel(tableProxy_);
  table_->setSortingEnabled(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->sortByColumn(widgets::ExperienceTableModel::ValueColumn, Qt::DescendingOrder);

  // Right: title, slider, views.
  auto* right = new QWidget(splitter_);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  title_ = new QLabel(tr("Open a trial from the list (double click)."), right);
  progress_ = new QProgressBar(right);
  progress_->setRange(0, 100);
  progress_->hide();
  auto* sliderRow = new QHBoxLayout();
  slider_ = new QSlider(Qt::Horizontal, right);
  slider_->setObjectName(QStringLiteral("timeSlider"));
  slider_->setEnabled(false);
  timeLabel_ = new QLabel(QStringLiteral("0.0 s"), right);
  // A fixed size: a new text on every slider position must not re-lay the window out.
  timeLabel_->setFixedSize(110, timeLabel_->sizeHint().height());
  sliderRow->addWidget(new QLabel(tr("Time"), right));
  sliderRow->addWidget(slider_, 1);
  sliderRow->addWidget(timeLabel_);
  rightLayout->addWidget(title_);
  rightLayout->addWidget(progress_);
  rightLayout->addLayout(sliderRow);

  auto* views = new QSplitter(Qt::Vertical, right);
  auto* top = new QSplitter(Qt::Horizontal, views);
  camera_ = new widgets::RobotCameraView(top);
  camera_->setPlaceholderText(tr("no robot-camera video recorded"));
  map_ = new widgets::ExperienceMapView(top);
  map_->setActionNames(actionNameList());
  scores_ = new widgets::ScoresPlot(views);
  timeline_ = new widgets::ActionTimeline(views);
  drum_ = new widgets::DrumStrip(views);
  views->setStretchFactor(0, 3);
  views->setStretchFactor(1, 2);
  rightLayout->addWidget(views, 1);
  splitter_->setStretchFactor(1, 3);
  splitter_->setSizes({400, 1200});

  connect(browser_, &SessionBrowser::trialActivated, this, &ExplorePage::openTrial);
  scrubTimer_.setSingleShot(true);
  scrubTimer_.setInterval(kScrubInterval_ms);
  connect(&scrubTimer_, &QTimer::timeout, this, [this] {
    if (!pendingStep_) return;
    const int step = *pendingStep_;
    pendingStep_.reset();
    deferTable_ = true;  // the slider is moving: the table follows when it rests
    setTime(step / kFrameRate_hz);
    deferTable_ = false;
    scrubTimer_.start();
  });
  tableTimer_.setSingleShot(true);
  tableTimer_.setInterval(kTableSettle_ms);
  connect(&tableTimer_, &QTimer::timeout, this, [this] { tableModel_->setRows(std::move(pendingRows_)); });
  connect(slider_, &QSlider::valueChanged, this, &ExplorePage::scrubTo);
  connect(map_, &widgets::ExperienceMapView::experienceClicked, this, [this](int64_t id) {
    map_->setSelected(id);
    if (const auto row = tableModel_->rowOf(id)) {
      const QModelIndex index = tableProxy_->mapFromSource(tableModel_->index(*row, 0));
      table_->selectRow(index.row());
      table_->scrollTo(index);
    }
  });
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& index) {
    if (index.isValid())
      map_->setSelected(tableProxy_->data(index, widgets::ExperienceTableModel::kIdRole).toLongLong());
  });
}

ExplorePage::~ExplorePage() = default;

void ExplorePage::openTrial(qint64 trialId) {
  const std::string path = browser_->databasePath().toStdString();
  const int generation = ++loadGeneration_;
  progress_->setValue(0);
  progress_->show();
  title_->setText(tr("Opening trial %1...").arg(trialId));
  QPointer<ExplorePage> self(this);
  QThread* loader = QThread::create([self, path, trialId, generation] {
    std::shared_ptr<ExploreData> data;
    QString error;
    try {
      data = loadExploreData(path, trialId, [self, generation](int percent) {
        QMetaObject::invokeMethod(
            qApp,
            [self, percent, generation] {
              if (self && self->loadGeneration_ == generation) self->progress_->setValue(percent);
            },
            Qt::QueuedConnection);
      });
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
    }
    QMetaObject::invokeMethod(
        qApp,
        [self, data, error, trialId, generation] {
          if (!self || self->loadGeneration_ != generation) return;
          self->progress_->hide();
          if (!data) {
            self->title_->setText(tr("Cannot open trial %1: %2").arg(trialId).arg(error));
            emit self->loadFailed(error);
            return;
          }
          self->show(data);
          emit self->trialLoaded(trialId);
        },
        Qt::QueuedConnection);
  });
  loader->setObjectName(QStringLiteral("trial-loader"));
  connect(loader, &QThread::finished, loader, &QObject::deleteLater);
  loader->start();
}

void ExplorePage::show(std::shared_ptr<ExploreData> data) {
  data_ = std::move(data);
  const sessions::TrialRow& trial = data_->trial;
  title_->setText(tr("<b>Trial %1</b>: %2 / %3, condition %4, %5 (%6 s, %7 frames, %8 experiences)")
                      .arg(trial.id)
                      .arg(QString::fromStdString(trial.study), QString::fromStdString(trial.participant),
                           QString::fromStdString(trial.condition), QString::fromStdString(trial.status))
                      .arg(data_->duration_s(), 0, 'f', 1)
                      .arg(data_->frames.size())
                      .arg(data_->experiences.size()));
  video_.reset();
  displayedVideoFrame_.reset();
  requestedVideoFrame_.reset();
  if (!data_->robotVideoPath.isEmpty()) {
    video_ = std::make_unique<VideoFrameReader>(data_->robotVideoPath);
    connect(video_.get(), &VideoFrameReader::frameDecoded, this, [this](qulonglong index, const QImage& image) {
      // Only the frame of the time shown now; an older one still on its way is ignored.
      if (!shownVideoFrame_ || *shownVideoFrame_ != index) return;
      displayedVideoFrame_ = static_cast<size_t>(index);
      camera_->setImage(image);
    });
  }
  // Whole-trial views with a cursor.
  scores_->clear();
  for (const auto& f : data_->frames)
    scores_->addSample(f.t_ms / 1000.0, f.attention, f.hideScore, f.drumScore, f.reward);
  const double end = std::max(1.0, data_->duration_s());
  scores_->setTimeWindow(0, end);
  drum_->clear();
  for (double t_s : data_->blocks.robotHits_s) drum_->addRobotHit(t_s);
  for (const auto& [t_s, velocity] : data_->blocks.humanBeats_s) drum_->addHumanBeat(t_s, velocity);
  timeline_->clear();
  timeline_->setBlocks(data_->blocks.actions);
  timeline_->setNow(end);
  timeline_->setTimeWindow(0, end);
  // Turns and learned markers from the recorded events (the paper's criterion).
  timeline_->setTurns(data_->turns);
  timeline_->setLearnedMarkers(data_->learned);
  slider_->setEnabled(!data_->frames.empty());
  slider_->setRange(0, data_->frames.empty() ? 0 : static_cast<int>(data_->frames.back().step));
  const double start_s = data_->duration_s();
  {
    const QSignalBlocker quiet(slider_);  // shown right here, not through the scrubbing
    slider_->setValue(static_cast<int>(std::lround(start_s * kFrameRate_hz)));
  }
  pendingStep_.reset();
  scrubTimer_.stop();
  setTime(start_s);
}

void ExplorePage::scrubTo(int step) {
  if (scrubTimer_.isActive()) {
    pendingStep_ = step;  // shown when the interval ends
    return;
  }
  setTime(step / kFrameRate_hz);
  scrubTimer_.start();
}

int64_t ExplorePage::shownStep() const {
  if (!data_ || data_->frames.empty()) return 0;
  return data_->frames[data_->frameIndexAt(static_cast<int64_t>(std::llround(time_s_ * 1000)))].step;
}

void ExplorePage::setTime(double t_s) {
  time_s_ = t_s;
  ++positionsShown_;
  timeLabel_->setText(QStringLiteral("%1 s").arg(t_s, 0, 'f', 1));
  if (!data_ || data_->frames.empty()) return;
  const auto t_ms = static_cast<int64_t>(std::llround(t_s * 1000));
  const sessions::FrameRow& frame = data_->frames[data_->frameIndexAt(t_ms)];
  const int64_t step = frame.step;
  scores_->setCursor(t_s);
  timeline_->setCursor(t_s);
  drum_->setTimeWindow(t_s - kDrumWindow_s / 2, t_s + kDrumWindow_s / 2);
  drum_->setCursor(t_s);
  std::vector<double> grid(frame.raw.begin(), frame.raw.begin() + std::min<size_t>(64, frame.raw.size()));
  camera_->setGridCells(grid);
  // The recorded face_detected of this frame (the box itself is not recorded).
  static const core::SensorLayout layout = core::SensorLayout::paperDefault();
  static const size_t faceIndex = layout.require("face_detected");
  std::optional<bool> faceDetected;
  if (frame.raw.size() == layout.size() && !std::isnan(frame.raw[faceIndex]))
    faceDetected = frame.raw[faceIndex] >= 0.5;
  camera_->setFaceDetected(faceDetected);
  if (const auto index = data_->videoFrameAt(t_ms)) {
    shownVideoFrame_ = index;
    showVideoFrame(*index);
  } else {
    shownVideoFrame_.reset();
  }

  // The experiences alive at `step`, with their last known value and mass then.
  std::vector<widgets::MapPoint> points;
  std::vector<widgets::ExperienceTableModel::Row> rows;
  const QStringList names = actionNameList();
  for (const sessions::ExperienceRow& e : data_->experiences) {
    if (e.createdStep > step) continue;
    if (e.mergedAtStep && *e.mergedAtStep <= step) continue;
    if (e.forgottenAtStep && *e.forgottenAtStep <= step) continue;
    auto position = data_->positions.find(e.id);
    if (position == data_->positions.end()) continue;
    double value = e.value;
    int64_t mass = e.mass;
    const bool finalKnown = e.valueStep <= step;
    if (!finalKnown) {
      value = 0.0;
      mass = 0;
      auto observed = data_->observations.find(e.id);
      if (observed != data_->observations.end()) {
        // The last observation at or before `step` (they are in step order).
        const auto& list = observed->second;
        const auto after = std::upper_bound(list.begin(), list.end(), step,
                                            [](int64_t s, const ExploreData::Observation& o) { return s < o.step; });
        if (after != list.begin()) {
          value = std::prev(after)->value;
          mass = std::prev(after)->mass;
        }
      }
    }
    widgets::MapPoint p;
    p.id = e.id;
    p.x = position->second.first;
    p.y = position->second.second;
    p.value = value;
    p.mass = static_cast<uint64_t>(std::max<int64_t>(0, mass));
    if (finalKnown) p.actionCounts = e.actionCounts;
    int dominant = -1;
    uint32_t best = 0;
    for (size_t a = 0; a < p.actionCounts.size(); ++a)
      if (p.actionCounts[a] > best) {
        best = p.actionCounts[a];
        dominant = static_cast<int>(a);
      }
    p.dominantAction = dominant;
    points.push_back(p);
    rows.push_back(
        {e.id, value, p.mass, (step - e.createdStep) / kFrameRate_hz, dominant >= 0 ? names[dominant] : QString()});
  }
  map_->setPoints(std::move(points));
  map_->setCurrent(frame.currentExperienceId);
  std::vector<int64_t> neighbours;
  if (auto it = data_->neighboursByStep.find(step); it != data_->neighboursByStep.end())
    for (const auto& n : it->second) neighbours.push_back(n.experienceId);
  map_->setNeighbours(std::move(neighbours));
  if (deferTable_) {
    pendingRows_ = std::move(rows);
    tableTimer_.start();
  } else {
    tableTimer_.stop();
    tableModel_->setRows(std::move(rows));
  }
}

void ExplorePage::showVideoFrame(size_t index) {
  if (!video_ || displayedVideoFrame_ == index || requestedVideoFrame_ == index) return;
  requestedVideoFrame_ = index;
  video_->request(index);  // decoded on the reader thread; shown when it arrives
}

}  // namespace eiha::app
