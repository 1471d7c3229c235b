#include "widgets/coding_timeline.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace eiha::widgets {

namespace {
constexpr int kLabelWidth = 118;     // px
constexpr int kAxisHeight = 18;      // px
constexpr int kRowHeight = 24;       // px, a track of blocks or points
constexpr int kCurveRowHeight = 44;  // px, a track with curves
constexpr int kLaneHeight = 17;      // px, one lane of a track with overlapping items
constexpr double kEdgeGrab_px = 5.0;
constexpr int64_t kMinimumSpan_ms = 200;
const QColor kPlayheadColour(0xe0, 0x30, 0x30);
}  // namespace

QString formatTime_ms(int64_t t_ms) {
  const bool negative = t_ms < 0;
  const int64_t a = std::llabs(t_ms);
  return QStringLiteral("%1%2:%3.%4")
      .arg(negative ? QStringLiteral("-") : QString())
      .arg(a / 60'000, 2, 10, QLatin1Char('0'))
      .arg((a / 1000) % 60, 2, 10, QLatin1Char('0'))
      .arg(a % 1000, 3, 10, QLatin1Char('0'));
}

CodingTimeline::CodingTimeline(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("codingTimeline"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  setMouseTracking(true);
  setFocusPolicy(Qt::NoFocus);  // the page handles the keys
}

void CodingTimeline::assignLanes(Track& track) {
  // Greedy interval colouring in start order: each item takes the first lane free at its start.
  std::vector<size_t> order(track.items.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return track.items[a].start_ms < track.items[b].start_ms; });
  std::vector<int64_t> laneEnd;
  track.lanes.assign(track.items.size(), 0);
  for (size_t i : order) {
    const Item& item = track.items[i];
    size_t lane = 0;
    while (lane < laneEnd.size() && laneEnd[lane] > item.start_ms) ++lane;
    if (lane == laneEnd.size()) laneEnd.push_back(item.end_ms);
    laneEnd[lane] = std::max(item.end_ms, item.start_ms + (item.point() ? 0 : 1));
    track.lanes[i] = static_cast<int>(lane);
  }
  track.laneCount = std::max<int>(1, static_cast<int>(laneEnd.size()));
}

QRectF CodingTimeline::laneRect(const Track& track, size_t item, const QRectF& lane) const {
  if (track.laneCount <= 1 || item >= track.lanes.size()) return lane;
  const double h = lane.height() / track.laneCount;
  return QRectF(lane.left(), lane.top() + h * track.lanes[item], lane.width(), h);
}

void CodingTimeline::setTracks(std::vector<Track> tracks) {
  tracks_ = std::move(tracks);
  for (Track& t : tracks_)
    if (t.curves.empty()) assignLanes(t);
  if (!track(selectedTrack_)) {
    selectedTrack_.clear();
    for (const Track& t : tracks_)
      if (t.editable) {
        selectedTrack_ = t.key;
        break;
      }
  }
  updateGeometry();
  update();
}

void CodingTimeline::setTrack(Track track) {
  if (track.curves.empty()) assignLanes(track);
  for (Track& t : tracks_)
    if (t.key == track.key) {
      t = std::move(track);
      update();
      return;
    }
  tracks_.push_back(std::move(track));
  updateGeometry();
  update();
}

const CodingTimeline::Track* CodingTimeline::track(const QString& key) const {
  for (const Track& t : tracks_)
    if (t.key == key) return &t;
  return nullptr;
}

void CodingTimeline::setSnapTimes(std::vector<int64_t> times_ms) { snapTimes_ms_ = std::move(times_ms); }

void CodingTimeline::setDuration(int64_t duration_ms) {
  duration_ms_ = std::max<int64_t>(duration_ms, kMinimumSpan_ms);
  clampView();
  update();
}

void CodingTimeline::setPlayhead(int64_t t_ms) {
  playhead_ms_ = t_ms;
  if (!drag_ && (t_ms < viewStart_ms_ || t_ms > viewEnd_ms_)) {
    // Page so that the playhead sits a tenth into the window.
    const int64_t span = viewEnd_ms_ - viewStart_ms_;
    viewStart_ms_ = t_ms - span / 10;
    viewEnd_ms_ = viewStart_ms_ + span;
    clampView();
  }
  update();
}

void CodingTimeline::setOpenEvent(const QString& trackKey, std::optional<int64_t> start_ms, const QString& label,
                                  const QColor& colour) {
  openTrack_ = trackKey;
  openStart_ms_ = start_ms;
  openLabel_ = label;
  openColour_ = colour;
  update();
}

void CodingTimeline::setVisibleRange(int64_t start_ms, int64_t end_ms) {
  viewStart_ms_ = start_ms;
  viewEnd_ms_ = std::max(end_ms, start_ms + kMinimumSpan_ms);
  clampView();
  update();
}

void CodingTimeline::zoom(double factor, int64_t around_ms) {
  const double span = static_cast<double>(viewEnd_ms_ - viewStart_ms_);
  const double newSpan = std::clamp(span / factor, static_cast<double>(kMinimumSpan_ms),
                                    static_cast<double>(std::max<int64_t>(duration_ms_, kMinimumSpan_ms)));
  const double fraction = (around_ms - viewStart_ms_) / std::max(1.0, span);
  viewStart_ms_ = around_ms - static_cast<int64_t>(std::llround(fraction * newSpan));
  viewEnd_ms_ = viewStart_ms_ + static_cast<int64_t>(std::llround(newSpan));
  clampView();
  update();
}

void CodingTimeline::clampView() {
  const int64_t span = std::min(std::max<int64_t>(viewEnd_ms_ - viewStart_ms_, kMinimumSpan_ms), duration_ms_);
  viewStart_ms_ = std::clamp<int64_t>(viewStart_ms_, 0, std::max<int64_t>(0, duration_ms_ - span));
  viewEnd_ms_ = viewStart_ms_ + span;
}

void CodingTimeline::setSelectedTrack(const QString& key) {
  if (key == selectedTrack_ || !track(key)) return;
  selectedTrack_ = key;
  selectedItem_.reset();
  update();
  emit selectedTrackChanged(key);
}

void CodingTimeline::setSelectedItem(std::optional<int64_t> id) {
  selectedItem_ = id;
  update();
}

QRectF CodingTimeline::plotArea() const {
  return QRectF(kLabelWidth, kAxisHeight, std::max(1, width() - kLabelWidth - 4), height() - kAxisHeight);
}

double CodingTimeline::xOf(int64_t t_ms) const {
  const QRectF plot = plotArea();
  return plot.left() + static_cast<double>(t_ms - viewStart_ms_) / (viewEnd_ms_ - viewStart_ms_) * plot.width();
}

int64_t CodingTimeline::timeAt(double x) const {
  const QRectF plot = plotArea();
  return viewStart_ms_ + static_cast<int64_t>(std::llround((x - plot.left()) / plot.width() *
                                                           static_cast<double>(viewEnd_ms_ - viewStart_ms_)));
}

int64_t CodingTimeline::snap(int64_t t_ms) const {
  if (snapTimes_ms_.empty()) return t_ms;
  auto it = std::lower_bound(snapTimes_ms_.begin(), snapTimes_ms_.end(), t_ms);
  if (it == snapTimes_ms_.end()) return snapTimes_ms_.back();
  if (it == snapTimes_ms_.begin()) return *it;
  const int64_t after = *it, before = *(it - 1);
  return (t_ms - before <= after - t_ms) ? before : after;
}

int CodingTimeline::rowHeight(const Track& track) const {
  if (!track.curves.empty()) return kCurveRowHeight;
  return track.laneCount <= 1 ? kRowHeight : 6 + track.laneCount * kLaneHeight;
}

int CodingTimeline::rowTop(int index) const {
  int y = kAxisHeight;
  for (int i = 0; i < index; ++i) y += rowHeight(tracks_[static_cast<size_t>(i)]);
  return y;
}

int CodingTimeline::trackAt(double y) const {
  int top = kAxisHeight;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    const int h = rowHeight(tracks_[i]);
    if (y >= top && y < top + h) return static_cast<int>(i);
    top += h;
  }
  return -1;
}

double CodingTimeline::trackCentreY(const QString& key) const {
  for (size_t i = 0; i < tracks_.size(); ++i)
    if (tracks_[i].key == key) return rowTop(static_cast<int>(i)) + rowHeight(tracks_[i]) / 2.0;
  return -1;
}

QSize CodingTimeline::sizeHint() const {
  int h = kAxisHeight + 4;
  for (const Track& t : tracks_) h += rowHeight(t);
  return {800, std::max(h, 120)};
}

CodingTimeline::Hit CodingTimeline::hitTest(QPointF pos) const {
  Hit hit;
  hit.track = trackAt(pos.y());
  if (hit.track < 0 || pos.x() < kLabelWidth) return hit;
  const Track& track = tracks_[static_cast<size_t>(hit.track)];
  const int top = rowTop(hit.track);
  const QRectF row(kLabelWidth, top, width() - kLabelWidth, rowHeight(track));
  double best = kEdgeGrab_px + 1;
  for (size_t i = 0; i < track.items.size(); ++i) {
    const Item& item = track.items[i];
    const QRectF band = laneRect(track, i, row.adjusted(0, 3, 0, -3));
    if (track.laneCount > 1 && (pos.y() < band.top() || pos.y() > band.bottom())) continue;
    const double x0 = xOf(item.start_ms), x1 = xOf(item.end_ms);
    if (item.point()) {
      const double d = std::abs(pos.x() - x0);
      if (d <= kEdgeGrab_px && d < best) {
        best = d;
        hit.item = static_cast<int>(i);
        hit.edge = Edge::Point;
      }
      continue;
    }
    const double d0 = std::abs(pos.x() - x0), d1 = std::abs(pos.x() - x1);
    if (d0 <= kEdgeGrab_px && d0 < best) {
      best = d0;
      hit.item = static_cast<int>(i);
      hit.edge = Edge::Start;
    }
    if (d1 <= kEdgeGrab_px && d1 < best) {
      best = d1;
      hit.item = static_cast<int>(i);
      hit.edge = Edge::End;
    }
    if (hit.item < 0 && pos.x() > x0 && pos.x() < x1) hit.item = static_cast<int>(i);
  }
  return hit;
}

void CodingTimeline::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (event->modifiers() & Qt::ShiftModifier) {
    const int64_t span = viewEnd_ms_ - viewStart_ms_;
    viewStart_ms_ -= static_cast<int64_t>(steps * span / 8.0);
    viewEnd_ms_ = viewStart_ms_ + span;
    clampView();
    update();
  } else if (steps != 0) {
    zoom(std::pow(1.25, steps), timeAt(event->position().x()));
  }
  event->accept();
}

void CodingTimeline::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  const Hit hit = hitTest(event->position());
  Drag drag;
  drag.hit = hit;
  drag.pressX = event->position().x();
  drag.pressViewStart_ms = viewStart_ms_;
  if (hit.track >= 0) {
    const Track& track = tracks_[static_cast<size_t>(hit.track)];
    if (track.editable || !track.items.empty()) setSelectedTrack(track.key);
    if (hit.item >= 0) {
      const Item& item = track.items[static_cast<size_t>(hit.item)];
      drag.start_ms = item.start_ms;
      drag.end_ms = item.end_ms;
      selectedItem_ = item.id;
      emit itemSelected(track.key, item.id);
      if (!track.editable) drag.hit.edge = Edge::None;
    }
  }
  drag.background = drag.hit.edge == Edge::None;
  drag_ = drag;
  update();
}

void CodingTimeline::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  if (!drag_) {
    const Hit hit = hitTest(pos);
    const bool onEdge = hit.edge != Edge::None && hit.track >= 0 && tracks_[static_cast<size_t>(hit.track)].editable;
    setCursor(onEdge ? Qt::SizeHorCursor : Qt::ArrowCursor);
    return;
  }
  if (std::abs(pos.x() - drag_->pressX) > 2) drag_->moved = true;
  if (!drag_->moved) return;
  if (drag_->background) {
    const double ms_per_px = static_cast<double>(viewEnd_ms_ - viewStart_ms_) / plotArea().width();
    const int64_t span = viewEnd_ms_ - viewStart_ms_;
    viewStart_ms_ =
        drag_->pressViewStart_ms - static_cast<int64_t>(std::llround((pos.x() - drag_->pressX) * ms_per_px));
    viewEnd_ms_ = viewStart_ms_ + span;
    clampView();
    update();
    return;
  }
  const int64_t t = snap(std::clamp<int64_t>(timeAt(pos.x()), 0, duration_ms_));
  switch (drag_->hit.edge) {
    case Edge::Start:
      drag_->start_ms = std::min(t, drag_->end_ms);
      break;
    case Edge::End:
      drag_->end_ms = std::max(t, drag_->start_ms);
      break;
    case Edge::Point:
      drag_->start_ms = drag_->end_ms = t;
      break;
    case Edge::None:
      break;
  }
  update();
}

void CodingTimeline::mouseReleaseEvent(QMouseEvent* event) {
  if (!drag_ || event->button() != Qt::LeftButton) return QWidget::mouseReleaseEvent(event);
  const Drag drag = *drag_;
  drag_.reset();
  if (!drag.moved) {
    if (event->position().x() >= kLabelWidth)
      emit playheadRequested(std::clamp<int64_t>(timeAt(event->position().x()), 0, duration_ms_));
  } else if (!drag.background && drag.hit.item >= 0) {
    const Track& track = tracks_[static_cast<size_t>(drag.hit.track)];
    const Item& item = track.items[static_cast<size_t>(drag.hit.item)];
    if (drag.start_ms != item.start_ms || drag.end_ms != item.end_ms)
      emit itemRetimed(track.key, item.id, drag.start_ms, drag.end_ms);
  }
  update();
}

void CodingTimeline::paintTrack(QPainter& painter, int index, const QRectF& row) {
  const Track& track = tracks_[static_cast<size_t>(index)];
  const bool selected = track.key == selectedTrack_;
  const QRectF lane(kLabelWidth, row.top(), row.width() - kLabelWidth, row.height());
  painter.fillRect(lane, index % 2 ? palette().alternateBase() : palette().base());
  QFont labelFont = font();
  labelFont.setBold(selected);
  painter.setFont(labelFont);
  if (selected) painter.fillRect(QRectF(0, row.top(), kLabelWidth - 2, row.height()), palette().highlight());
  painter.setPen(selected ? palette().color(QPalette::HighlightedText) : palette().color(QPalette::Text));
  painter.drawText(QRectF(4, row.top(), kLabelWidth - 10, row.height()), Qt::AlignVCenter | Qt::AlignLeft,
                   painter.fontMetrics().elidedText(track.name, Qt::ElideRight, kLabelWidth - 10));

  painter.save();
  painter.setClipRect(lane);
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  painter.setFont(small);
  const QFontMetricsF metrics(small);
  // Curves: polylines over the lane's height.
  for (const Curve& curve : track.curves) {
    QPainterPath path;
    bool started = false;
    for (const auto& [t, v] : curve.samples) {
      if (t < viewStart_ms_ - 1000 || t > viewEnd_ms_ + 1000) continue;
      const QPointF p(xOf(t), lane.bottom() - 2 - std::clamp(v, 0.0, 1.0) * (lane.height() - 4));
      if (!started)
        path.moveTo(p), started = true;
      else
        path.lineTo(p);
    }
    painter.setPen(QPen(curve.colour, 1.3));
    painter.drawPath(path);
  }
  // Items, overlapping ones on stacked lanes; a point's label when there is room before the next item.
  for (size_t n = 0; n < track.items.size(); ++n) {
    Item item = track.items[n];
    const QRectF band = laneRect(track, n, lane.adjusted(0, 3, 0, -3));
    const bool dragged = drag_ && !drag_->background && drag_->hit.track == index && drag_->hit.item >= 0 &&
                         track.items[static_cast<size_t>(drag_->hit.item)].id == item.id;
    if (dragged) item.start_ms = drag_->start_ms, item.end_ms = drag_->end_ms;
    if (item.end_ms < viewStart_ms_ || item.start_ms > viewEnd_ms_) continue;
    const bool isSelected = selected && selectedItem_ && *selectedItem_ == item.id;
    const QColor colour = item.colour.isValid() ? item.colour : palette().color(QPalette::Mid);
    if (item.point()) {
      const double x = xOf(item.start_ms);
      painter.setPen(QPen(colour, isSelected ? 3.0 : 2.0));
      painter.drawLine(QPointF(x, band.top()), QPointF(x, band.bottom()));
      const double next = n + 1 < track.items.size() ? xOf(track.items[n + 1].start_ms) : lane.right();
      if (!item.label.isEmpty() && metrics.horizontalAdvance(item.label) + 8 < next - x) {
        painter.setPen(colour.darker(130));
        painter.drawText(QRectF(x + 3, band.top(), next - x - 4, band.height()), Qt::AlignVCenter | Qt::AlignLeft,
                         item.label);
      }
      continue;
    }
    const double x0 = xOf(item.start_ms);
    const double x1 = std::max(x0 + 1.5, xOf(item.end_ms));
    const QRectF box(x0, band.top(), x1 - x0, band.height());
    painter.fillRect(box, colour);
    if (isSelected) {
      painter.setPen(QPen(palette().color(QPalette::Text), 2.0));
      painter.drawRect(box.adjusted(1, 1, -1, -1));
    } else {
      painter.setPen(QPen(palette().color(QPalette::Base), 1.0));
      painter.drawLine(box.topLeft(), box.bottomLeft());
    }
    if (metrics.horizontalAdvance(item.label) + 6 < box.width()) {
      painter.setPen(colour.lightness() > 150 ? Qt::black : Qt::white);
      painter.drawText(box.adjusted(3, 0, -2, 0), Qt::AlignVCenter | Qt::AlignLeft, item.label);
    }
  }
  // An open state event: from its start to the playhead, hatched.
  if (openStart_ms_ && openTrack_ == track.key) {
    const double x0 = xOf(std::min(*openStart_ms_, playhead_ms_));
    const double x1 = xOf(std::max(*openStart_ms_, playhead_ms_));
    const QRectF box(x0, lane.top() + 3, std::max(1.5, x1 - x0), lane.height() - 6);
    painter.fillRect(box,
                     QBrush(openColour_.isValid() ? openColour_ : palette().color(QPalette::Mid), Qt::BDiagPattern));
    painter.setPen(QPen(openColour_, 1.5, Qt::DashLine));
    painter.drawRect(box);
    painter.setPen(palette().color(QPalette::Text));
    painter.drawText(box.adjusted(3, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, openLabel_ + QStringLiteral(" ..."));
  }
  painter.restore();
}

void CodingTimeline::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  const QRectF plot = plotArea();
  for (size_t i = 0; i < tracks_.size(); ++i) {
    const int top = rowTop(static_cast<int>(i));
    paintTrack(painter, static_cast<int>(i), QRectF(0, top, width() - 4, rowHeight(tracks_[i])));
  }
  // Time axis: ticks at 1-2-5 steps, labelled mm:ss(.mmm when finer than a second).
  const double span = static_cast<double>(viewEnd_ms_ - viewStart_ms_);
  const double rawStep = span / std::max(2.0, plot.width() / 110.0);
  const double magnitude = std::pow(10.0, std::floor(std::log10(std::max(rawStep, 1.0))));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= rawStep) {
      step = m * magnitude;
      break;
    }
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  painter.setFont(small);
  const auto tick = static_cast<int64_t>(step);
  for (int64_t t = (viewStart_ms_ / tick + 1) * tick; t <= viewEnd_ms_; t += tick) {
    const double x = xOf(t);
    painter.setPen(palette().color(QPalette::Mid));
    painter.drawLine(QPointF(x, kAxisHeight - 4), QPointF(x, height()));
    painter.setPen(palette().color(QPalette::Text));
    QString text = formatTime_ms(t);
    if (tick % 1000 == 0) text.chop(4);
    painter.drawText(QRectF(x - 45, 0, 90, kAxisHeight - 3), Qt::AlignCenter, text);
  }
  // Playhead.
  if (playhead_ms_ >= viewStart_ms_ && playhead_ms_ <= viewEnd_ms_) {
    const double x = xOf(playhead_ms_);
    painter.setPen(QPen(kPlayheadColour, 2.0));
    painter.drawLine(QPointF(x, 0), QPointF(x, height()));
  }
}

}  // namespace eiha::widgets
