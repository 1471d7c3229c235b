#include "app/runtime/results_plots.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QDir>
#include <algorithm>
#include <stdexcept>

namespace eiha::app {

using core::Behaviour;

namespace {

// The palette's game colours (widgets/action_palette.cpp): hide-face red, drum-hit orange.
const QColor kPeekabooColour(0xd6, 0x27, 0x28);
const QColor kDrummingColour(0xff, 0x7f, 0x0e);

QColor colourOf(Behaviour b) { return b == Behaviour::Peekaboo ? kPeekabooColour : kDrummingColour; }
QString gameTitle(Behaviour b) { return b == Behaviour::Peekaboo ? QStringLiteral("peek-a-boo") : QStringLiteral("drumming"); }

/// Clears the plot's data and items and sets its title; the first time, lays
/// it out as title, legend (one row, outside the axes, so it hides no bar) and axes.
void resetPlot(QCustomPlot& plot, const QString& title) {
  plot.clearPlottables();
  plot.clearItems();
  plot.xAxis->setTicker(QSharedPointer<QCPAxisTicker>::create());
  plot.legend->setVisible(true);
  if (auto* heading = qobject_cast<QCPTextElement*>(plot.plotLayout()->element(0, 0))) {
    heading->setText(title);
    return;
  }
  plot.plotLayout()->insertRow(0);
  plot.plotLayout()->addElement(0, 0, new QCPTextElement(&plot, title, QFont(QStringLiteral("DejaVu Sans"), 11, QFont::Bold)));
  plot.plotLayout()->insertRow(1);
  plot.plotLayout()->addElement(1, 0, plot.legend);
  plot.legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  plot.legend->setBorderPen(Qt::NoPen);
  plot.legend->setMargins(QMargins(4, 0, 4, 0));
  plot.plotLayout()->setRowStretchFactor(0, 0.001);
  plot.plotLayout()->setRowStretchFactor(1, 0.001);
}

QCPBars* addBars(QCustomPlot& plot, const QString& name, const QColor& colour) {
  auto* bars = new QCPBars(plot.xAxis, plot.yAxis);
  bars->setName(name);
  bars->setPen(QPen(colour.darker(130)));
  bars->setBrush(colour);
  return bars;
}

void label(QCustomPlot& plot, double x, double y, const QString& text) {
  auto* item = new QCPItemText(&plot);
  item->position->setCoords(x, y);
  item->setPositionAlignment(Qt::AlignHCenter | Qt::AlignBottom);
  item->setText(text);
  item->setFont(QFont(QStringLiteral("DejaVu Sans"), 8));
}

}  // namespace

std::unique_ptr<QApplication> plotApplication() {
  if (QCoreApplication::instance()) return nullptr;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
      qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "eiha";
  static char* argv[] = {name, nullptr};
  return std::make_unique<QApplication>(argc, argv);
}

void plotSuccess(QCustomPlot& plot, const core::StudyResults& results) {
  resetPlot(plot, QStringLiteral("Trials with 3 consecutive robot-human turns"));
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  for (size_t i = 0; i < results.conditions.size(); ++i)
    ticker->addTick(static_cast<double>(i + 1), QString::fromStdString(results.conditions[i]));
  plot.xAxis->setTicker(ticker);
  auto* group = new QCPBarsGroup(&plot);
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    QCPBars* bars = addBars(plot, gameTitle(b), colourOf(b));
    bars->setWidth(0.35);
    bars->setBarsGroup(group);
    const auto& summaries = results.summaries[static_cast<size_t>(b)];
    for (size_t i = 0; i < summaries.size(); ++i) {
      const double x = static_cast<double>(i + 1);
      bars->addData(x, summaries[i].percent);
      const double offset = (b == Behaviour::Peekaboo ? -0.19 : 0.19);
      label(plot, x + offset, summaries[i].percent + 1.0,
            QStringLiteral("%1/%2").arg(summaries[i].successes).arg(summaries[i].trials));
    }
  }
  plot.xAxis->setRange(0.4, static_cast<double>(results.conditions.size()) + 0.6);
  plot.xAxis->setLabel(QStringLiteral("condition"));
  plot.yAxis->setRange(0, 110);
  plot.yAxis->setLabel(QStringLiteral("trials learned (%)"));
  plot.replot();
}

void plotLearningTimes(QCustomPlot& plot, const core::StudyResults& results, Behaviour behaviour) {
  resetPlot(plot, QStringLiteral("Learning time of %1 per trial (X = not learned)").arg(gameTitle(behaviour)));
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  QCPBars* bars = addBars(plot, QStringLiteral("%1 learning time").arg(gameTitle(behaviour)), colourOf(behaviour));
  bars->setWidth(0.7);
  QCPGraph* failures = plot.addGraph();
  failures->setName(QStringLiteral("not learned"));
  failures->setLineStyle(QCPGraph::lsNone);
  failures->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, QPen(Qt::black, 2.0), QBrush(), 12));
  double x = 0.0, maxTime = 0.0;
  std::vector<double> failureX;
  for (const auto& s : results.summaries[static_cast<size_t>(behaviour)]) {
    x += 1.0;  // a gap between conditions
    for (size_t k = 0; k < s.times_s.size(); ++k) {
      x += 1.0;
      const bool middle = k == (s.times_s.size() - 1) / 2;  // the condition's name under its middle trial
      ticker->addTick(x, QStringLiteral("%1\n%2").arg(k + 1).arg(middle ? QString::fromStdString(s.condition) : QString()));
      if (s.times_s[k]) {
        bars->addData(x, *s.times_s[k]);
        maxTime = std::max(maxTime, *s.times_s[k]);
      } else {
        failureX.push_back(x);
      }
    }
  }
  const double top = maxTime > 0 ? maxTime * 1.15 : 60.0;
  for (double fx : failureX) failures->addData(fx, top * 0.04);
  plot.xAxis->setTicker(ticker);
  plot.xAxis->setRange(0.5, x + 0.8);
  plot.xAxis->setLabel(QStringLiteral("trial, by condition"));
  plot.yAxis->setRange(0, top);
  plot.yAxis->setLabel(QStringLiteral("learning time (s)"));
  plot.replot();
}

void plotAgreement(QCustomPlot& plot, const TrialAgreement& a) {
  resetPlot(plot, QStringLiteral("Agreement of %1 and %2, trial %3")
                      .arg(QString::fromStdString(a.coderA), QString::fromStdString(a.coderB))
                      .arg(a.trialId));
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  auto* group = new QCPBarsGroup(&plot);
  QCPBars* kappa = addBars(plot, QStringLiteral("Cohen's kappa (%1 ms grid)").arg(a.grid.grid_ms), QColor(0x1f, 0x77, 0xb4));
  QCPBars* f1 = addBars(plot, QStringLiteral("event F1 (%1 ms tolerance)").arg(a.events.tolerance_ms),
                        QColor(0x2c, 0xa0, 0x2c));
  double lowest = 0.0;
  for (QCPBars* bars : {kappa, f1}) {
    bars->setWidth(0.38);
    bars->setBarsGroup(group);
  }
  for (size_t i = 0; i < a.events.labels.size(); ++i) {
    const auto& e = a.events.labels[i];
    const double x = static_cast<double>(i + 1);
    QString name = QString::fromStdString(e.label);
    name.replace(QStringLiteral(" turn"), QStringLiteral("\nturn"));
    ticker->addTick(x, name);
    if (const auto k = a.grid.kappaOf(e.label).kappa) {
      kappa->addData(x, *k);
      lowest = std::min(lowest, *k);
    }
    if (e.f1) f1->addData(x, *e.f1);
  }
  plot.xAxis->setTicker(ticker);
  plot.xAxis->setRange(0.4, static_cast<double>(a.events.labels.size()) + 0.6);
  plot.yAxis->setRange(std::min(0.0, lowest - 0.05), 1.05);
  plot.yAxis->setLabel(QStringLiteral("kappa / F1"));
  plot.replot();
}

void savePlot(QCustomPlot& plot, const QString& path, int width_px, int height_px) {
  bool ok = false;
  if (path.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive))
    ok = plot.savePdf(path, width_px, height_px, QCP::epNoCosmetic);
  else if (path.endsWith(QLatin1String(".png"), Qt::CaseInsensitive))
    ok = plot.savePng(path, width_px, height_px);
  else
    throw std::runtime_error("cannot save plot " + path.toStdString() + ": the name must end in .png or .pdf");
  if (!ok) throw std::runtime_error("cannot write plot " + path.toStdString());
}

QStringList savePlotAsPngAndPdf(QCustomPlot& plot, const QString& directory, const QString& name) {
  QStringList written;
  for (const char* suffix : {".png", ".pdf"}) {
    const QString path = QDir(directory).filePath(name + QLatin1String(suffix));
    savePlot(plot, path);
    written << path;
  }
  return written;
}

QStringList saveStudyPlots(const core::StudyResults& results, const QString& directory) {
  if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
    throw std::runtime_error("plotting into " + directory.toStdString() + " needs a QApplication");
  if (!QDir().mkpath(directory)) throw std::runtime_error("cannot create folder " + directory.toStdString());
  QCustomPlot success;
  plotSuccess(success, results);
  QStringList written = savePlotAsPngAndPdf(success, directory, QStringLiteral("success"));
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    QCustomPlot times;
    plotLearningTimes(times, results, b);
    written << savePlotAsPngAndPdf(times, directory,
                                   QStringLiteral("learning-time-") +
                                       QString::fromStdString(std::string(core::ActionRepertoire::behaviourName(b))));
  }
  return written;
}

}  // namespace eiha::app
