#pragma once

#include <memory>
#include <optional>

#include <QTimer>
#include <QWidget>

#include "app/workbench/explore_data.h"
#include "widgets/experience_table_model.h"

class QLabel;
class QProgressBar;
class QSlider;
class QSortFilterProxyModel;
class QSplitter;
class QTableView;

namespace eiha::widgets {
class ActionTimeline;
class DrumStrip;
class ExperienceMapView;
class ExperienceTableModel;
class RobotCameraView;
class ScoresPlot;
}  // namespace eiha::widgets

namespace eiha::app {

class SessionBrowser;
class VideoFrameReader;

/// The Explore mode: the session browser, and for the opened trial a time
/// slider that scrubs the whole trial: the robot-camera frame, scores,
/// actions and the experience space as they were at that time, with a
/// sortable table of the experiences alive then, linked to the map. A trial
/// is read on a loader thread with a progress bar, and video frames are
/// decoded on a reader thread (VideoFrameReader); the window stays
/// responsive while the slider moves. GUI thread only.
class ExplorePage : public QWidget {
  Q_OBJECT
 public:
  explicit ExplorePage(QWidget* parent = nullptr);
  ~ExplorePage() override;

  SessionBrowser* browser() const { return browser_; }
  /// Opens a trial of the browser's database in the background; emits trialLoaded() or loadFailed().
  void openTrial(qint64 trialId);
  /// The loaded trial, or nullptr.
  const ExploreData* data() const { return data_.get(); }
  /// Shows the trial as it was at t_s (seconds since its start).
  void setTime(double t_s);
  double time_s() const { return time_s_; }
  /// Index of the video frame for the time shown, or nullopt (no video).
  std::optional<size_t> shownVideoFrame() const { return shownVideoFrame_; }
  /// Index of the frame whose image the camera view displays. Frames are decoded on a
  /// reader thread: this catches up with shownVideoFrame() shortly after the time changes.
  std::optional<size_t> displayedVideoFrame() const { return displayedVideoFrame_; }
  /// Step of the recorded frame shown.
  int64_t shownStep() const;
  /// How many times a time was shown (setTime) since construction: while the slider
  /// moves, at most one per kScrubInterval_ms however often it moves.
  int64_t positionsShown() const { return positionsShown_; }

  widgets::RobotCameraView* camera() const { return camera_; }
  widgets::ScoresPlot* scores() const { return scores_; }
  widgets::ActionTimeline* timeline() const { return timeline_; }
  widgets::ExperienceMapView* map() const { return map_; }
  widgets::ExperienceTableModel* table() const { return tableModel_; }
  QSlider* slider() const { return slider_; }
  QSplitter* splitter() const { return splitter_; }

 signals:
  void trialLoaded(qint64 trialId);
  void loadFailed(const QString& message);

 private:
  void show(std::shared_ptr<ExploreData> data);
  void showVideoFrame(size_t index);
  /// The slider moved: shown at once, unless the last position was shown less
  /// than kScrubInterval_ms ago; then the latest position is shown when it ends.
  void scrubTo(int step);

  SessionBrowser* browser_;
  QSplitter* splitter_;
  QLabel* title_;
  QProgressBar* progress_;
  QSlider* slider_;
  QLabel* timeLabel_;
  widgets::RobotCameraView* camera_;
  widgets::ScoresPlot* scores_;
  widgets::ActionTimeline* timeline_;
  widgets::DrumStrip* drum_;
  widgets::ExperienceMapView* map_;
  widgets::ExperienceTableModel* tableModel_;
  QSortFilterProxyModel* tableProxy_;
  QTableView* table_;
  std::shared_ptr<ExploreData> data_;
  std::unique_ptr<VideoFrameReader> video_;
  std::optional<size_t> shownVideoFrame_;
  std::optional<size_t> displayedVideoFrame_;
  std::optional<size_t> requestedVideoFrame_;
  double time_s_ = 0.0;
  int64_t positionsShown_ = 0;
  int loadGeneration_ = 0;
  QTimer scrubTimer_;               // single shot: the interval after a position was shown
  std::optional<int> pendingStep_;  // the slider's latest step not shown yet
  /// While scrubbing, the table (a model reset and a re-sort of every row) waits
  /// until the slider has rested for kTableSettle_ms; the map follows at once.
  QTimer tableTimer_;
  bool deferTable_ = false;
  std::vector<widgets::ExperienceTableModel::Row> pendingRows_;
};

}  // namespace eiha::app
