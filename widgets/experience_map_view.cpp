#include "widgets/experience_map_view.h"

#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <cmath>

#include "widgets/action_palette.h"

namespace eiha::widgets {

namespace {
constexpr int kGridCell = 16;          // px, hover hash cell
constexpr int kValueColourSteps = 32;  // colour groups in value mode
constexpr int kSizeSteps = 3;          // dot size groups
constexpr double kMargin = 0.08;       // fraction of the data range kept free around the points
}  // namespace

ExperienceMapView::ExperienceMapView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("experienceMapView"));
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  for (int i = 0; i < 11; ++i) actionNames_ << QStringLiteral("action %1").arg(i);
}

void ExperienceMapView::setPoints(std::vector<MapPoint> points) {
  // The same dots in the same places, colours and sizes (a new value within its
  // colour step, explore scrubbing between two steps): the cached layer stays.
  const bool sameIds = points.size() == points_.size() &&
                       std::equal(points.begin(), points.end(), points_.begin(),
                                  [](const MapPoint& a, const MapPoint& b) { return a.id == b.id; });
  const bool drawnAlike = sameIds && std::equal(points.begin(), points.end(), points_.begin(),
                                                [this](const MapPoint& a, const MapPoint& b) {
                                                  return a.x == b.x && a.y == b.y && colourStep(a) == colourStep(b) &&
                                                         sizeStep(a) == sizeStep(b);
                                                });
  points_ = std::move(points);
  if (!sameIds) {
    indexById_.clear();
    indexById_.reserve(points_.size());
    for (size_t i = 0; i < points_.size(); ++i) indexById_[points_[i].id] = i;
    if (hovered_ && !indexById_.count(*hovered_)) hovered_.reset();
  }
  const QRectF before = bounds_;
  updateBounds();
  if (drawnAlike && bounds_ == before) return;  // nothing on screen changes
  cacheValid_ = false;
  update();
}

QRect ExperienceMapView::highlightRect() const {
  QRectF box;
  const auto add = [&](std::optional<int64_t> id) {
    if (const MapPoint* p = id ? find(*id) : nullptr)
      box |= QRectF(widgetPosition(*p) - QPointF(12, 12), QSizeF(24, 24));  // the widest mark: the 9 px ring, 4 px pen
  };
  add(current_);
  for (int64_t id : neighbours_) add(id);
  add(selected_);
  add(hovered_);
  return box.toAlignedRect();
}

void ExperienceMapView::setCurrent(std::optional<int64_t> id) {
  const QRect before = highlightRect();
  current_ = id;
  update(before | highlightRect());
}

void ExperienceMapView::setNeighbours(std::vector<int64_t> ids) {
  const QRect before = highlightRect();
  neighbours_ = std::move(ids);
  update(before | highlightRect());
}

void ExperienceMapView::setSelected(std::optional<int64_t> id) {
  const QRect before = highlightRect();
  selected_ = id;
  update(before | highlightRect());
}

void ExperienceMapView::setActionNames(const QStringList& names) {
  actionNames_ = names;
  cacheValid_ = false;
  update();
}

void ExperienceMapView::setValueRange(double lo, double hi) {
  if (!(hi > lo)) return;
  valueLo_ = lo;
  valueHi_ = hi;
  cacheValid_ = false;
  update();
}

void ExperienceMapView::setColourMode(ColourMode mode) {
  if (mode == mode_) return;
  mode_ = mode;
  cacheValid_ = false;
  update();
  emit colourModeChanged(mode);
}

const MapPoint* ExperienceMapView::find(int64_t id) const {
  auto it = indexById_.find(id);
  return it == indexById_.end() ? nullptr : &points_[it->second];
}

void ExperienceMapView::updateBounds() {
  if (points_.empty()) return;
  double x0 = points_.front().x, x1 = x0, y0 = points_.front().y, y1 = y0;
  for (const MapPoint& p : points_) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  // Square data box (one unit = same pixels on both axes) around the points.
  const double side = std::max({x1 - x0, y1 - y0, 1e-3}) * (1.0 + 2 * kMargin);
  const QRectF needed(QPointF((x0 + x1 - side) / 2, (y0 + y1 - side) / 2), QSizeF(side, side));
  if (bounds_.isNull() || !bounds_.contains(needed) || needed.width() < 0.4 * bounds_.width()) {
    // Grow with slack (25 %) so a slowly spreading cloud does not rescale at every update.
    const double grown =
        bounds_.isNull() || needed.width() < 0.4 * bounds_.width() ? side : std::max(side, bounds_.width()) * 1.25;
    const QPointF centre = bounds_.isNull() || !bounds_.contains(needed) ? needed.center() : bounds_.center();
    QRectF candidate(centre - QPointF(grown / 2, grown / 2), QSizeF(grown, grown));
    if (!candidate.contains(needed)) candidate.moveCenter(needed.center());
    bounds_ = candidate;
  }
}

QRectF ExperienceMapView::plotRect() const {
  const double side = std::max(10, std::min(width() - 16, height() - 16));
  return QRectF((width() - side) / 2.0, (height() - side) / 2.0, side, side);
}

QPointF ExperienceMapView::widgetPosition(const MapPoint& point) const {
  const QRectF plot = plotRect();
  if (bounds_.isNull()) return plot.center();
  return QPointF(plot.left() + (point.x - bounds_.left()) / bounds_.width() * plot.width(),
                 plot.bottom() - (point.y - bounds_.top()) / bounds_.height() * plot.height());
}

QColor ExperienceMapView::colourOf(const MapPoint& point) const {
  if (mode_ == ColourMode::DominantAction) return ActionPalette::actionColour(point.dominantAction);
  return ActionPalette::valueColour(point.value, valueLo_, valueHi_);
}

double ExperienceMapView::dotSize(const MapPoint& point) const {
  // Mass 0-1, 2-9, 10+: 4, 6, 8 px.
  return point.mass < 2 ? 4.0 : point.mass < 10 ? 6.0 : 8.0;
}

int ExperienceMapView::colourStep(const MapPoint& p) const {
  if (mode_ == ColourMode::DominantAction) return std::clamp(p.dominantAction + 1, 0, 11);
  const double t = std::clamp((p.value - valueLo_) / (valueHi_ - valueLo_), 0.0, 1.0);
  return std::min(kValueColourSteps - 1, static_cast<int>(t * kValueColourSteps));
}

int ExperienceMapView::sizeStep(const MapPoint& p) { return p.mass < 2 ? 0 : p.mass < 10 ? 1 : 2; }

void ExperienceMapView::rebuildCache() {
  const qreal ratio = devicePixelRatioF();
  cache_ = QImage(size() * ratio, QImage::Format_ARGB32_Premultiplied);
  cache_.setDevicePixelRatio(ratio);
  cache_.fill(palette().color(QPalette::Base));
  QPainter painter(&cache_);
  const QRectF plot = plotRect();
  painter.setPen(QPen(palette().color(QPalette::Midlight), 1.0));
  painter.drawRect(plot);

  // Group the points by (colour step, size step) for the sprites below.
  const int colourSteps = mode_ == ColourMode::Value ? kValueColourSteps : 12;
  std::vector<std::vector<QPointF>> groups(static_cast<size_t>(colourSteps * kSizeSteps));
  gridColumns_ = std::max(1, width() / kGridCell + 1);
  gridRows_ = std::max(1, height() / kGridCell + 1);
  grid_.assign(static_cast<size_t>(gridColumns_ * gridRows_), {});
  const size_t stride = sampleStride();
  for (size_t i = 0; i < points_.size(); i += stride) {
    const MapPoint& p = points_[i];
    const QPointF at = widgetPosition(p);
    groups[static_cast<size_t>(colourStep(p) * kSizeSteps + sizeStep(p))].push_back(at);
    const int column = std::clamp(static_cast<int>(at.x()) / kGridCell, 0, gridColumns_ - 1);
    const int row = std::clamp(static_cast<int>(at.y()) / kGridCell, 0, gridRows_ - 1);
    grid_[static_cast<size_t>(row * gridColumns_ + column)].push_back(static_cast<uint32_t>(i));
  }
  // One antialiased dot sprite per group, blitted at every point of the group
  // (much cheaper than rasterising a wide round pen per point).
  for (int c = 0; c < colourSteps; ++c) {
    QColor colour;
    if (mode_ == ColourMode::Value)
      colour = ActionPalette::valueColour(valueLo_ + (c + 0.5) / kValueColourSteps * (valueHi_ - valueLo_), valueLo_,
                                          valueHi_);
    else
      colour = ActionPalette::actionColour(c - 1);
    for (int s = 0; s < kSizeSteps; ++s) {
      const auto& group = groups[static_cast<size_t>(c * kSizeSteps + s)];
      if (group.empty()) continue;
      const double diameter = 4.0 + 2.0 * s;
      const int side = static_cast<int>(std::ceil(diameter * ratio)) + 2;
      QImage sprite(side, side, QImage::Format_ARGB32_Premultiplied);
      sprite.fill(Qt::transparent);
      {
        QPainter dot(&sprite);
        dot.setRenderHint(QPainter::Antialiasing);
        dot.setPen(Qt::NoPen);
        dot.setBrush(colour);
        dot.drawEllipse(QPointF(side / 2.0, side / 2.0), diameter * ratio / 2.0, diameter * ratio / 2.0);
      }
      sprite.setDevicePixelRatio(ratio);
      const QPointF offset(side / (2.0 * ratio), side / (2.0 * ratio));
      for (const QPointF& at : group) painter.drawImage(at - offset, sprite);
    }
  }
  cacheValid_ = true;
}

void ExperienceMapView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  cacheValid_ = false;
}

void ExperienceMapView::paintEvent(QPaintEvent*) {
  if (!cacheValid_ || cache_.size() != size() * devicePixelRatioF()) rebuildCache();
  QPainter painter(this);
  painter.drawImage(0, 0, cache_);
  painter.setRenderHint(QPainter::Antialiasing);

  if (points_.empty()) {
    painter.setPen(palette().color(QPalette::PlaceholderText));
    painter.drawText(rect(), Qt::AlignCenter, tr("no experiences yet"));
  }
  // Neighbours: linked to the current experience.
  const MapPoint* current = current_ ? find(*current_) : nullptr;
  for (int64_t id : neighbours_) {
    const MapPoint* n = find(id);
    if (!n) continue;
    const QPointF at = widgetPosition(*n);
    if (current) {
      painter.setPen(QPen(QColor(0xff, 0x40, 0x80, 160), 1.2));
      painter.drawLine(widgetPosition(*current), at);
    }
    painter.setPen(QPen(QColor(0xff, 0x40, 0x80), 2.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(at, 6.5, 6.5);
  }
  if (current) {
    const QPointF at = widgetPosition(*current);
    painter.setPen(QPen(Qt::black, 4.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(at, 9, 9);
    painter.setPen(QPen(QColor(0xff, 0xff, 0xff), 2.0));
    painter.drawEllipse(at, 9, 9);
  }
  if (selected_) {
    if (const MapPoint* p = find(*selected_)) {
      painter.setPen(QPen(QColor(0x00, 0x90, 0xff), 2.5));
      painter.setBrush(Qt::NoBrush);
      const QPointF at = widgetPosition(*p);
      painter.drawRect(QRectF(at - QPointF(8, 8), QSizeF(16, 16)));
    }
  }
  if (hovered_) {
    if (const MapPoint* p = find(*hovered_)) {
      painter.setPen(QPen(palette().color(QPalette::Text), 1.5));
      painter.drawEllipse(widgetPosition(*p), 7, 7);
    }
  }
  paintLegend(painter);
}

void ExperienceMapView::paintLegend(QPainter& painter) const {
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  painter.setFont(small);
  const QFontMetrics metrics(small);
  const int line = metrics.height();
  if (mode_ == ColourMode::Value) {
    const QRectF bar(width() - 26, 24, 12, std::min(140.0, height() - 60.0));
    if (bar.height() < 20) return;
    for (int i = 0; i < static_cast<int>(bar.height()); ++i) {
      const double t = 1.0 - i / bar.height();
      painter.fillRect(QRectF(bar.left(), bar.top() + i, bar.width(), 1.0),
                       ActionPalette::valueColour(valueLo_ + t * (valueHi_ - valueLo_), valueLo_, valueHi_));
    }
    painter.setPen(palette().color(QPalette::Text));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(bar);
    painter.drawText(QRectF(bar.left() - 60, bar.top() - line - 2, 74, line), Qt::AlignRight,
                     tr("value %1").arg(valueHi_, 0, 'g', 3));
    painter.drawText(QRectF(bar.left() - 60, bar.bottom() + 2, 74, line), Qt::AlignRight,
                     QString::number(valueLo_, 'g', 3));
  } else {
    // Only the actions present on the map.
    std::array<bool, 12> present{};
    for (const MapPoint& p : points_) present[static_cast<size_t>(std::clamp(p.dominantAction + 1, 0, 11))] = true;
    int y = 8;
    for (int a = -1; a < 11; ++a) {
      if (!present[static_cast<size_t>(a + 1)]) continue;
      const QString name = a < 0 ? tr("(none)") : actionNames_.value(a);
      const int textWidth = metrics.horizontalAdvance(name);
      const QRectF row(width() - textWidth - 26, y, textWidth + 20, line);
      painter.fillRect(row, QColor(255, 255, 255, 200));
      painter.setPen(Qt::NoPen);
      painter.setBrush(ActionPalette::actionColour(a));
      painter.drawEllipse(QPointF(row.left() + 7, row.center().y()), 4, 4);
      painter.setPen(Qt::black);
      painter.drawText(row.adjusted(15, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, name);
      y += line;
    }
  }
  painter.setPen(palette().color(QPalette::PlaceholderText));
  const QString count = sampleStride() == 1
                            ? tr("%n experience(s)", "", static_cast<int>(points_.size()))
                            : tr("showing %1 of %2 experiences (one in %3)")
                                  .arg(QLocale().toString(static_cast<qulonglong>(drawnPointCount())))
                                  .arg(QLocale().toString(static_cast<qulonglong>(points_.size())))
                                  .arg(sampleStride());
  painter.drawText(QRectF(8, height() - line - 4, width() - 16, line), Qt::AlignLeft, count);
}

std::optional<int64_t> ExperienceMapView::pointAt(QPointF position, double radius_px) const {
  if (points_.empty()) return std::nullopt;
  // Hash lookup is valid only against the cached layout; without one, scan.
  std::optional<int64_t> best;
  double bestDistance = radius_px * radius_px;
  auto consider = [&](size_t index) {
    const QPointF at = widgetPosition(points_[index]);
    const double dx = at.x() - position.x(), dy = at.y() - position.y();
    const double d = dx * dx + dy * dy;
    if (d <= bestDistance) {
      bestDistance = d;
      best = points_[index].id;
    }
  };
  if (!cacheValid_ || grid_.empty()) {
    for (size_t i = 0; i < points_.size(); i += sampleStride()) consider(i);
    return best;
  }
  const int reach = static_cast<int>(std::ceil(radius_px / kGridCell));
  const int column = static_cast<int>(position.x()) / kGridCell;
  const int row = static_cast<int>(position.y()) / kGridCell;
  for (int r = std::max(0, row - reach); r <= std::min(gridRows_ - 1, row + reach); ++r)
    for (int c = std::max(0, column - reach); c <= std::min(gridColumns_ - 1, column + reach); ++c)
      for (uint32_t index : grid_[static_cast<size_t>(r * gridColumns_ + c)]) consider(index);
  return best;
}

QString ExperienceMapView::tooltipText(int64_t id) const {
  const MapPoint* p = find(id);
  if (!p) return {};
  QString text = tr("experience %1\nvalue %2\nmass %3").arg(p->id).arg(p->value, 0, 'f', 3).arg(p->mass);
  for (size_t a = 0; a < p->actionCounts.size(); ++a)
    if (p->actionCounts[a] > 0)
      text += QStringLiteral("\n  %1: %2").arg(actionNames_.value(static_cast<int>(a))).arg(p->actionCounts[a]);
  return text;
}

void ExperienceMapView::mouseMoveEvent(QMouseEvent* event) {
  const std::optional<int64_t> hit = pointAt(event->position());
  if (hit != hovered_) {
    hovered_ = hit;
    update();
  }
  if (hit)
    QToolTip::showText(event->globalPosition().toPoint(), tooltipText(*hit), this);
  else
    QToolTip::hideText();
}

void ExperienceMapView::mousePressEvent(QMouseEvent* event) {
  if (const auto hit = pointAt(event->position())) emit experienceClicked(*hit);
}

void ExperienceMapView::leaveEvent(QEvent* event) {
  QWidget::leaveEvent(event);
  hovered_.reset();
  update();
}

}  // namespace eiha::widgets
