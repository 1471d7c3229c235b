#include "widgets/action_timeline.h"

#include <QHelpEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <cmath>

#include "widgets/action_palette.h"

namespace eiha::widgets {

namespace {
constexpr int kLabelWidth = 56;  // px
constexpr int kAxisHeight = 16;  // px
}  // namespace

ActionTimeline::ActionTimeline(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("actionTimeline"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  setMouseTracking(true);
}

void ActionTimeline::startAction(double t_s, int action, const QString& name) {
  endAction(t_s);
  blocks_.push_back({t_s, std::nullopt, action, name});
  now_s_ = std::max(now_s_, t_s);
  invalidate();
}

void ActionTimeline::endAction(double t_s) {
  if (!blocks_.empty() && !blocks_.back().end_s) blocks_.back().end_s = std::max(t_s, blocks_.back().start_s);
  invalidate();
}

void ActionTimeline::addTurn(const Turn& turn) {
  turns_.push_back(turn);
  invalidate();
}

void ActionTimeline::addLearnedMarker(const LearnedMarker& marker) {
  markers_.push_back(marker);
  invalidate();
}

void ActionTimeline::setTurns(std::vector<Turn> turns) {
  turns_ = std::move(turns);
  invalidate();
}

void ActionTimeline::setLearnedMarkers(std::vector<LearnedMarker> markers) {
  markers_ = std::move(markers);
  invalidate();
}

void ActionTimeline::setBlocks(std::vector<ActionBlock> blocks) {
  blocks_ = std::move(blocks);
  invalidate();
}

void ActionTimeline::setNow(double t_s) {
  now_s_ = t_s;
  invalidate();
}

void ActionTimeline::setTimeWindow(double start_s, double end_s) {
  if (!(end_s > start_s)) end_s = start_s + 1.0;
  start_s_ = start_s;
  end_s_ = end_s;
  invalidate();
}

void ActionTimeline::setCursor(std::optional<double> t_s) {
  if (t_s == cursor_s_) return;
  // Only the strips under the old and the new cursor are repainted (from the cached image).
  const QRectF plot = plotRect();
  for (const std::optional<double>& at : {cursor_s_, t_s})
    if (at) update(QRectF(xOf(*at) - 3, plot.top() - 1, 6, plot.height() + 2).toAlignedRect());
  cursor_s_ = t_s;
}

void ActionTimeline::clear() {
  blocks_.clear();
  turns_.clear();
  markers_.clear();
  now_s_ = 0.0;
  invalidate();
}

void ActionTimeline::invalidate() {
  cacheValid_ = false;
  update();
}

const ActionTimeline::ActionBlock* ActionTimeline::blockAt(double t_s) const {
  auto it = std::upper_bound(blocks_.begin(), blocks_.end(), t_s,
                             [](double t, const ActionBlock& b) { return t < b.start_s; });
  if (it == blocks_.begin()) return nullptr;
  --it;
  const double end = it->end_s.value_or(now_s_);
  return t_s <= end ? &*it : nullptr;
}

QRectF ActionTimeline::plotRect() const {
  return QRectF(kLabelWidth, 2, width() - kLabelWidth - 6, height() - kAxisHeight - 4);
}

double ActionTimeline::xOf(double t_s) const {
  const QRectF plot = plotRect();
  return plot.left() + (t_s - start_s_) / (end_s_ - start_s_) * plot.width();
}

double ActionTimeline::timeAt(double x) const {
  const QRectF plot = plotRect();
  return start_s_ + (x - plot.left()) / std::max(1.0, plot.width()) * (end_s_ - start_s_);
}

bool ActionTimeline::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    if (const ActionBlock* block = blockAt(timeAt(help->pos().x()))) {
      const double end = block->end_s.value_or(now_s_);
      QToolTip::showText(help->globalPos(),
                         tr("%1\n%2 s - %3 s (%4 s)")
                             .arg(block->name)
                             .arg(block->start_s, 0, 'f', 1)
                             .arg(end, 0, 'f', 1)
                             .arg(end - block->start_s, 0, 'f', 1),
                         this);
    } else {
      QToolTip::hideText();
    }
    return true;
  }
  if (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange ||
      event->type() == QEvent::StyleChange || event->type() == QEvent::Resize)
    cacheValid_ = false;
  return QWidget::event(event);
}

void ActionTimeline::paintEvent(QPaintEvent* event) {
  const qreal ratio = devicePixelRatioF();
  if (!cacheValid_ || cache_.size() != size() * ratio) {
    cache_ = QImage(size() * ratio, QImage::Format_ARGB32_Premultiplied);
    cache_.setDevicePixelRatio(ratio);
    QPainter cachePainter(&cache_);
    cachePainter.setFont(font());
    paintContent(cachePainter);
    cacheValid_ = true;
  }
  QPainter painter(this);
  const QRect exposed = event->rect();
  painter.drawImage(exposed, cache_, QRectF(QPointF(exposed.topLeft()) * ratio, QSizeF(exposed.size()) * ratio));
  if (cursor_s_) {
    const QRectF plot = plotRect();
    painter.setClipRect(plot);
    painter.setPen(QPen(QColor(0xe0, 0x30, 0x30), 1.5));
    const double x = xOf(*cursor_s_);
    painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
  }
}

void ActionTimeline::paintContent(QPainter& painter) const {
  painter.fillRect(rect(), palette().base());
  const QRectF plot = plotRect();
  if (plot.width() <= 0 || plot.height() <= 0) return;
  const double actionHeight = plot.height() * 0.62;
  const QRectF actionLane(plot.left(), plot.top(), plot.width(), actionHeight);
  const QRectF turnLane(plot.left(), plot.top() + actionHeight, plot.width(), plot.height() - actionHeight);
  painter.setPen(palette().color(QPalette::Text));
  painter.drawText(QRectF(0, actionLane.top(), kLabelWidth - 4, actionLane.height()), Qt::AlignRight | Qt::AlignVCenter,
                   tr("actions"));
  painter.drawText(QRectF(0, turnLane.top(), kLabelWidth - 4, turnLane.height()), Qt::AlignRight | Qt::AlignVCenter,
                   tr("turns"));
  painter.fillRect(turnLane, palette().alternateBase());
  painter.setClipRect(plot);

  // Action blocks (only those overlapping the window).
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  painter.setFont(small);
  const QFontMetricsF metrics(small);
  auto first = std::lower_bound(blocks_.begin(), blocks_.end(), start_s_,
                                [&](const ActionBlock& b, double t) { return b.end_s.value_or(now_s_) < t; });
  for (auto it = first; it != blocks_.end() && it->start_s <= end_s_; ++it) {
    const double x0 = xOf(it->start_s);
    const double x1 = std::max(x0 + 1.0, xOf(it->end_s.value_or(now_s_)));
    const QRectF box(x0, actionLane.top() + 2, x1 - x0, actionLane.height() - 4);
    const QColor colour = ActionPalette::actionColour(it->action);
    painter.fillRect(box, colour);
    painter.setPen(QPen(palette().color(QPalette::Base), 1.0));
    painter.drawLine(box.topLeft(), box.bottomLeft());
    if (metrics.horizontalAdvance(it->name) + 6 < box.width()) {
      painter.setPen(ActionPalette::textColourOn(colour));
      painter.drawText(box.adjusted(3, 0, -2, 0), Qt::AlignVCenter | Qt::AlignLeft, it->name);
    }
  }
  // Turns: bars in the game's colour with their label.
  for (const Turn& turn : turns_) {
    if (turn.end_s < start_s_ || turn.start_s > end_s_) continue;
    const double x0 = xOf(turn.start_s);
    const double x1 = std::max(x0 + 2.0, xOf(turn.end_s));
    const QRectF bar(x0, turnLane.top() + 3, x1 - x0, turnLane.height() - 6);
    QColor colour = ActionPalette::behaviourColour(turn.behaviour);
    colour.setAlpha(170);
    painter.fillRect(bar, colour);
    if (metrics.horizontalAdvance(turn.label) + 6 < bar.width()) {
      painter.setPen(Qt::white);
      painter.drawText(bar.adjusted(3, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, turn.label);
    }
  }
  // Learned markers: a flagged vertical line across both lanes.
  QFont bold = small;
  bold.setBold(true);
  painter.setFont(bold);
  for (const LearnedMarker& marker : markers_) {
    if (marker.t_s < start_s_ || marker.t_s > end_s_) continue;
    const double x = xOf(marker.t_s);
    const QColor colour = ActionPalette::behaviourColour(marker.behaviour).darker(130);
    painter.setPen(QPen(colour, 2.5));
    painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    const double textWidth = QFontMetricsF(bold).horizontalAdvance(marker.label) + 8;
    const QRectF flag(std::min(x + 2, plot.right() - textWidth), plot.top() + 2, textWidth, 16);
    painter.fillRect(flag, colour);
    painter.setPen(Qt::white);
    painter.drawText(flag, Qt::AlignCenter, marker.label);
  }
  painter.setClipping(false);
  painter.setFont(small);
  // Time axis.
  const double span = end_s_ - start_s_;
  const double rawStep = span / 6.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(std::max(rawStep, 1e-3))));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= rawStep) {
      step = m * magnitude;
      break;
    }
  painter.setPen(palette().color(QPalette::Text));
  for (double t = std::ceil(start_s_ / step) * step; t <= end_s_ + 1e-9; t += step)
    painter.drawText(QRectF(xOf(t) - 30, plot.bottom() + 1, 60, kAxisHeight), Qt::AlignCenter,
                     QStringLiteral("%1 s").arg(t, 0, 'f', step < 1 ? 1 : 0));
  painter.setPen(palette().color(QPalette::Mid));
  painter.drawRect(plot);
}

}  // namespace eiha::widgets
