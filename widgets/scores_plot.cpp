#include "widgets/scores_plot.h"

#include <qcustomplot.h>
#include <QVBoxLayout>

#include <algorithm>

#include "widgets/action_palette.h"

namespace eiha::widgets {

namespace {
QCPGraph* makeGraph(QCustomPlot* plot, const QString& name, const QColor& colour, double width,
                    QCPGraph::LineStyle style = QCPGraph::lsLine) {
  QCPGraph* graph = plot->addGraph();
  graph->setName(name);
  graph->setPen(QPen(colour, width));
  graph->setLineStyle(style);
  graph->setAdaptiveSampling(true);
  return graph;
}
}  // namespace

ScoresPlot::ScoresPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  setObjectName(QStringLiteral("scoresPlot"));
  plot_->setObjectName(QStringLiteral("scoresCustomPlot"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);

  attention_ = makeGraph(plot_, tr("attention (0/1)"), QColor(0x7f, 0x7f, 0x7f), 1.2, QCPGraph::lsStepLeft);
  attention_->setBrush(QColor(0x7f, 0x7f, 0x7f, 40));
  hide_ = makeGraph(plot_, tr("hide score (0..1)"), ActionPalette::behaviourColour(0), 2.0);
  drum_ = makeGraph(plot_, tr("drum score (-0.5..1)"), ActionPalette::behaviourColour(1), 2.0);
  reward_ = makeGraph(plot_, tr("reward (weighted sum)"), QColor(0x20, 0x20, 0x20), 1.6);

  plot_->xAxis->setLabel(tr("trial time (s)"));
  plot_->yAxis->setLabel(tr("score (dimensionless)"));
  plot_->xAxis->setRange(0, 30);
  plot_->yAxis->setRange(-0.6, 1.15);
  plot_->legend->setVisible(true);
  plot_->legend->setBrush(QColor(255, 255, 255, 210));
  plot_->legend->setRowSpacing(-3);
  QFont legendFont = font();
  legendFont.setPointSizeF(legendFont.pointSizeF() * 0.85);
  plot_->legend->setFont(legendFont);
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
  plot_->setNoAntialiasingOnDrag(true);

  // The cursor on a layer of its own with its own paint buffer: moving it redraws
  // one line and composes the buffers, never the four graphs (explore scrubbing).
  plot_->addLayer(QStringLiteral("cursor"), plot_->layer(QStringLiteral("legend")), QCustomPlot::limAbove);
  cursorLayer_ = plot_->layer(QStringLiteral("cursor"));
  cursorLayer_->setMode(QCPLayer::lmBuffered);
  cursor_ = new QCPItemStraightLine(plot_);
  cursor_->setLayer(cursorLayer_);
  cursor_->setPen(QPen(QColor(0xe0, 0x30, 0x30), 1.5));
  cursor_->setVisible(false);
  cursor_->setClipToAxisRect(true);
}

void ScoresPlot::addSample(double t_s, double attention, double hide, double drum, double reward) {
  attention_->addData(t_s, attention);
  hide_->addData(t_s, hide);
  drum_->addData(t_s, drum);
  reward_->addData(t_s, reward);
  if (reward > maxReward_) {
    maxReward_ = reward;
    plot_->yAxis->setRange(-0.6, maxReward_ + 0.15);
  }
  requestReplot();
}

void ScoresPlot::setTimeWindow(double start_s, double end_s) {
  if (!(end_s > start_s)) end_s = start_s + 1.0;
  plot_->xAxis->setRange(start_s, end_s);
  requestReplot();
}

void ScoresPlot::setCursor(std::optional<double> t_s) {
  if (t_s == cursor_s_) return;
  cursor_s_ = t_s;
  cursor_->setVisible(t_s.has_value());
  if (t_s) {
    cursor_->point1->setCoords(*t_s, 0);
    cursor_->point2->setCoords(*t_s, 1);
  }
  // Only the cursor's buffer (a full replot when the others are invalid, e.g. not plotted yet).
  cursorLayer_->replot();
}

void ScoresPlot::clear() {
  for (QCPGraph* graph : {attention_, hide_, drum_, reward_}) graph->data()->clear();
  maxReward_ = 1.0;
  plot_->yAxis->setRange(-0.6, 1.15);
  requestReplot();
}

int ScoresPlot::sampleCount() const {
  return std::min({attention_->dataCount(), hide_->dataCount(), drum_->dataCount(), reward_->dataCount()});
}

void ScoresPlot::requestReplot() { plot_->replot(QCustomPlot::rpQueuedReplot); }

}  // namespace eiha::widgets
