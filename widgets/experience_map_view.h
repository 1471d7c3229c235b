#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include <QImage>
#include <QRectF>
#include <QStringList>
#include <QWidget>

namespace eiha::widgets {

/// One experience placed on the map (plain data, built by the application
/// from the engine or the store).
struct MapPoint {
  int64_t id = 0;
  double x = 0.0;  ///< projected coordinates (landmark MDS), in bits
  double y = 0.0;
  double value = 0.0;
  uint64_t mass = 0;                        ///< total action count
  int dominantAction = -1;                  ///< core::ActionId index, -1 when no action was credited
  std::array<uint32_t, 11> actionCounts{};  ///< per core::ActionId index
};

/// The experience space as a 2-D scatter map: one dot per experience, coloured
/// by value (viridis quantised to 32 steps, with a colour bar) or by dominant action (with a legend),
/// sized by mass; the robot's current experience and its neighbours
/// highlighted; hover shows id, value, mass and action counts.
///
/// Built for 10k+ points: the dots are rendered once into a cached image
/// (one pre-rendered dot sprite per colour and size, blitted per point) whenever the
/// data, colours or size change (new points drawn exactly as the old ones, e.g.
/// a value change within a colour step, keep it and repaint nothing); paintEvent
/// blits it and draws only the highlights, and a new current experience,
/// neighbours or selection repaints only the box around the old and new marks. The data-to-screen mapping only grows (and shrinks when the
/// data occupy a small part of it), so points do not jump when the set
/// changes. Hover uses a screen-space grid hash. GUI thread only.
///
/// Point budget: with more than kPointBudget experiences the map draws an even
/// sample of them (every s-th point in the order given, s = ceil(n / kPointBudget)),
/// says so in the corner ("showing 20,000 of 100,000 experiences (one in 5)"), and
/// hover and click find only the drawn points; the current experience, its
/// neighbours and the selection keep their marks whether sampled or not.
class ExperienceMapView : public QWidget {
  Q_OBJECT
 public:
  enum class ColourMode { Value, DominantAction };

  explicit ExperienceMapView(QWidget* parent = nullptr);

  /// Replaces every point (ids unique).
  void setPoints(std::vector<MapPoint> points);
  const std::vector<MapPoint>& points() const { return points_; }
  size_t pointCount() const { return points_.size(); }
  /// At most this many dots are drawn; beyond it an even sample (see the class comment).
  static constexpr size_t kPointBudget = 20000;
  /// Every how many points one is drawn (1 within the budget).
  size_t sampleStride() const { return points_.size() <= kPointBudget ? 1 : (points_.size() + kPointBudget - 1) / kPointBudget; }
  /// How many dots are drawn.
  size_t drawnPointCount() const { return (points_.size() + sampleStride() - 1) / sampleStride(); }
  /// The robot's current experience (ringed), or nullopt.
  void setCurrent(std::optional<int64_t> id);
  std::optional<int64_t> current() const { return current_; }
  /// The current experience's neighbours (linked to it by lines).
  void setNeighbours(std::vector<int64_t> ids);
  const std::vector<int64_t>& neighbours() const { return neighbours_; }
  /// An experience selected elsewhere (e.g. in the table), drawn with a square marker.
  void setSelected(std::optional<int64_t> id);
  std::optional<int64_t> selected() const { return selected_; }
  /// Names of the 11 actions for the legend and the tooltips (index = ActionId).
  void setActionNames(const QStringList& names);
  ColourMode colourMode() const { return mode_; }
  /// Range of the value colour scale; default [0, 2].
  void setValueRange(double lo, double hi);

  /// The point with this id, or nullptr.
  const MapPoint* find(int64_t id) const;
  /// The id of the point drawn nearest to `widgetPosition` within `radius_px`, or nullopt.
  std::optional<int64_t> pointAt(QPointF widgetPosition, double radius_px = 8.0) const;
  /// Where the point is drawn (widget coordinates).
  QPointF widgetPosition(const MapPoint& point) const;
  /// The tooltip text for a point: id, value, mass and its non-zero action counts.
  QString tooltipText(int64_t id) const;
  /// Forces the cached point layer to be rebuilt now (benchmarks measure this).
  void rebuildCache();
  QSize sizeHint() const override { return {420, 360}; }
  QSize minimumSizeHint() const override { return {200, 160}; }

 public slots:
  void setColourMode(ColourMode mode);

 signals:
  /// A point was clicked.
  void experienceClicked(int64_t id);
  void colourModeChanged(ColourMode mode);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void updateBounds();
  /// Where the current experience, its neighbours (with their links), the selection and
  /// the hovered point are marked: what a change of them repaints (widget coordinates).
  QRect highlightRect() const;
  QRectF plotRect() const;
  QColor colourOf(const MapPoint& point) const;
  /// The dot's colour group (value quantised, or dominant action + 1) and size group (by mass).
  int colourStep(const MapPoint& point) const;
  static int sizeStep(const MapPoint& point);
  double dotSize(const MapPoint& point) const;
  void paintLegend(QPainter& painter) const;

  std::vector<MapPoint> points_;
  std::unordered_map<int64_t, size_t> indexById_;
  std::optional<int64_t> current_;
  std::vector<int64_t> neighbours_;
  std::optional<int64_t> selected_;
  std::optional<int64_t> hovered_;
  QStringList actionNames_;
  ColourMode mode_ = ColourMode::Value;
  double valueLo_ = 0.0;
  double valueHi_ = 2.0;
  QRectF bounds_;  // data coordinates shown
  QImage cache_;
  bool cacheValid_ = false;
  // Screen-space grid hash of point indices for hover lookup.
  int gridColumns_ = 0;
  int gridRows_ = 0;
  std::vector<std::vector<uint32_t>> grid_;
};

}  // namespace eiha::widgets
