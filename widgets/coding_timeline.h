#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <QColor>
#include <QString>
#include <QWidget>

namespace eiha::widgets {

/// "mm:ss.mmm" of a time in ms (negative times get a leading minus).
QString formatTime_ms(int64_t t_ms);

/// The tracks of a coded trial under its video: blocks (robot actions, turns,
/// coded state events), points (beats, face lost, coded point events) and
/// curves (scores), all on the trial's session clock in ms. Zoom with the
/// wheel (around the mouse), scroll with Shift+wheel or by dragging the
/// background; a click moves the playhead; the edges of editable items are
/// dragged with the mouse and snap to video frame times. GUI thread only.
class CodingTimeline : public QWidget {
  Q_OBJECT
 public:
  /// One block or (start == end) point on a track.
  struct Item {
    int64_t id = 0;  ///< caller's id (annotation id, proposal index, ...)
    int64_t start_ms = 0;
    int64_t end_ms = 0;
    QString label;
    QColor colour;
    bool point() const { return end_ms == start_ms; }
  };
  /// One sampled curve of a track, values 0..1.
  struct Curve {
    QString name;
    QColor colour;
    std::vector<std::pair<int64_t, double>> samples;  ///< (t_ms, value), time order
  };
  /// One row of the timeline.
  struct Track {
    QString key;              ///< stable identity ("actions", "coder:alice", ...)
    QString name;             ///< shown at the left
    std::vector<Item> items;  ///< by start time
    std::vector<Curve> curves;
    bool editable = false;  ///< edges draggable, items selectable for editing
    /// Lane of each item (overlapping items are stacked; filled in by the timeline).
    std::vector<int> lanes;
    int laneCount = 1;
  };

  explicit CodingTimeline(QWidget* parent = nullptr);

  void setTracks(std::vector<Track> tracks);
  /// Replaces one track by key (adds it at the end when new).
  void setTrack(Track track);
  const std::vector<Track>& tracks() const { return tracks_; }
  const Track* track(const QString& key) const;
  /// Frame capture times the edges snap to (ms, ascending); empty = snap to whole ms.
  void setSnapTimes(std::vector<int64_t> times_ms);
  /// The whole trial's span (scroll limits), ms.
  void setDuration(int64_t duration_ms);
  int64_t duration_ms() const { return duration_ms_; }
  /// Moves the playhead; when it leaves the visible window the view pages to keep it in sight.
  void setPlayhead(int64_t t_ms);
  int64_t playhead() const { return playhead_ms_; }
  /// An open state event drawn from start to the playhead on a track (nullopt = none).
  void setOpenEvent(const QString& trackKey, std::optional<int64_t> start_ms, const QString& label = {},
                    const QColor& colour = {});
  /// The visible window [start, end) in ms.
  void setVisibleRange(int64_t start_ms, int64_t end_ms);
  int64_t visibleStart() const { return viewStart_ms_; }
  int64_t visibleEnd() const { return viewEnd_ms_; }
  /// Zooms by `factor` (> 1 zooms in) around trial time t_ms.
  void zoom(double factor, int64_t around_ms);

  /// The selected track (key; the first editable one by default).
  QString selectedTrack() const { return selectedTrack_; }
  void setSelectedTrack(const QString& key);
  /// The selected item's id on the selected track.
  std::optional<int64_t> selectedItem() const { return selectedItem_; }
  void setSelectedItem(std::optional<int64_t> id);

  /// Widget x of a trial time and back (for tests and overlays).
  double xOf(int64_t t_ms) const;
  int64_t timeAt(double x) const;
  /// Vertical centre of a track's row (widget y), or -1.
  double trackCentreY(const QString& key) const;
  /// The snap time nearest to t_ms.
  int64_t snap(int64_t t_ms) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override { return {240, 80}; }

 signals:
  /// The user clicked the timeline at a trial time (the playhead should go there).
  void playheadRequested(int64_t t_ms);
  /// An item of an editable track was clicked (selected).
  void itemSelected(const QString& trackKey, int64_t id);
  /// An edge drag ended: the item's new times (already snapped).
  void itemRetimed(const QString& trackKey, int64_t id, int64_t start_ms, int64_t end_ms);
  void selectedTrackChanged(const QString& key);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  enum class Edge { None, Start, End, Point };
  struct Hit {
    int track = -1;
    int item = -1;
    Edge edge = Edge::None;
  };
  struct Drag {
    Hit hit;
    int64_t start_ms = 0, end_ms = 0;  ///< the item's times while dragged
    bool background = false;           ///< panning the view
    double pressX = 0;
    int64_t pressViewStart_ms = 0;
    bool moved = false;
  };
  int rowHeight(const Track& track) const;
  static void assignLanes(Track& track);
  /// The vertical band of an item's lane inside its track's row.
  QRectF laneRect(const Track& track, size_t item, const QRectF& lane) const;
  int rowTop(int index) const;
  int trackAt(double y) const;
  Hit hitTest(QPointF pos) const;
  QRectF plotArea() const;
  void clampView();
  void paintTrack(QPainter& painter, int index, const QRectF& row);

  std::vector<Track> tracks_;
  std::vector<int64_t> snapTimes_ms_;
  int64_t duration_ms_ = 60'000;
  int64_t playhead_ms_ = 0;
  int64_t viewStart_ms_ = 0;
  int64_t viewEnd_ms_ = 60'000;
  QString selectedTrack_;
  std::optional<int64_t> selectedItem_;
  QString openTrack_;
  std::optional<int64_t> openStart_ms_;
  QString openLabel_;
  QColor openColour_;
  std::optional<Drag> drag_;
};

}  // namespace eiha::widgets
