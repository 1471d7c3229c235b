#include "widgets/drum_strip.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

#include "widgets/action_palette.h"

namespace eiha::widgets {

namespace {
constexpr int kLabelWidth = 56;  // px, lane names
constexpr int kAxisHeight = 16;  // px, time labels
}  // namespace

DrumStrip::DrumStrip(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("drumStrip"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void DrumStrip::addHumanBeat(double t_s, double velocity) {
  human_.push_back({t_s, std::clamp(velocity, 0.0, 1.0)});
  update();
}

void DrumStrip::addRobotHit(double t_s) {
  robot_.push_back(t_s);
  update();
}

void DrumStrip::setTimeWindow(double start_s, double end_s) {
  if (!(end_s > start_s)) end_s = start_s + 1.0;
  start_s_ = start_s;
  end_s_ = end_s;
  update();
}

void DrumStrip::setCursor(std::optional<double> t_s) {
  cursor_s_ = t_s;
  update();
}

void DrumStrip::clear() {
  human_.clear();
  robot_.clear();
  update();
}

void DrumStrip::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  const QRectF plot(kLabelWidth, 2, width() - kLabelWidth - 6, height() - kAxisHeight - 4);
  if (plot.width() <= 0 || plot.height() <= 0) return;
  const double span = end_s_ - start_s_;
  auto xOf = [&](double t) { return plot.left() + (t - start_s_) / span * plot.width(); };
  const double laneHeight = plot.height() / 2.0;
  const QRectF humanLane(plot.left(), plot.top(), plot.width(), laneHeight);
  const QRectF robotLane(plot.left(), plot.top() + laneHeight, plot.width(), laneHeight);

  painter.fillRect(humanLane, palette().alternateBase());
  painter.setPen(palette().color(QPalette::Text));
  painter.drawText(QRectF(0, humanLane.top(), kLabelWidth - 4, laneHeight), Qt::AlignRight | Qt::AlignVCenter,
                   tr("human"));
  painter.drawText(QRectF(0, robotLane.top(), kLabelWidth - 4, laneHeight), Qt::AlignRight | Qt::AlignVCenter,
                   tr("robot"));

  // Time grid: a line every 1, 2, 5, 10... s so that about 6 fit.
  const double rawStep = span / 6.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(std::max(rawStep, 1e-3))));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= rawStep) {
      step = m * magnitude;
      break;
    }
  painter.setPen(palette().color(QPalette::Mid));
  for (double t = std::ceil(start_s_ / step) * step; t <= end_s_ + 1e-9; t += step) {
    const double x = xOf(t);
    painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    painter.drawText(QRectF(x - 30, plot.bottom() + 1, 60, kAxisHeight), Qt::AlignCenter,
                     QStringLiteral("%1 s").arg(t, 0, 'f', step < 1 ? 1 : 0));
  }

  painter.setRenderHint(QPainter::Antialiasing);
  const QColor humanColour(0x1f, 0x77, 0xb4);
  painter.setPen(QPen(humanColour, 2.5));
  auto firstVisible = [&](auto& container, auto timeOf) {
    return std::lower_bound(container.begin(), container.end(), start_s_,
                            [&](const auto& item, double t) { return timeOf(item) < t; });
  };
  for (auto it = firstVisible(human_, [](const Beat& b) { return b.t_s; }); it != human_.end() && it->t_s <= end_s_;
       ++it) {
    const double x = xOf(it->t_s);
    const double h = (0.35 + 0.6 * it->velocity) * (laneHeight - 4);
    painter.drawLine(QPointF(x, humanLane.bottom() - 2), QPointF(x, humanLane.bottom() - 2 - h));
  }
  painter.setPen(QPen(ActionPalette::actionColour(9), 2.5));
  for (auto it = firstVisible(robot_, [](double t) { return t; }); it != robot_.end() && *it <= end_s_; ++it) {
    const double x = xOf(*it);
    painter.drawLine(QPointF(x, robotLane.top() + 2), QPointF(x, robotLane.bottom() - 2));
  }
  if (cursor_s_) {
    painter.setPen(QPen(QColor(0xe0, 0x30, 0x30), 1.5));
    const double x = xOf(*cursor_s_);
    painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
  }
  painter.setPen(palette().color(QPalette::Mid));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(plot);
}

}  // namespace eiha::widgets
