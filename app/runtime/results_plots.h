#pragma once

#include <QString>
#include <QStringList>
#include <memory>

#include "app/runtime/results_source.h"

class QApplication;
class QCustomPlot;

namespace eiha::app {

/// A QApplication for plotting from the command line (QCustomPlot is a
/// widget), or nullptr when an application exists already. Without a display
/// the offscreen platform is used, so no environment setting is needed.
std::unique_ptr<QApplication> plotApplication();

/// The paper's Figure "success": per condition, the percentage of trials that
/// learned each behaviour (grouped bars, successes / trials above each bar).
void plotSuccess(QCustomPlot& plot, const core::StudyResults& results);

/// The paper's learning-time figures: one bar per trial (grouped by
/// condition) with the learning time of `behaviour` in s, an X on the axis for
/// a trial that did not learn it.
void plotLearningTimes(QCustomPlot& plot, const core::StudyResults& results, core::Behaviour behaviour);

/// Agreement per label: Cohen's kappa on the grid and event F1 at the
/// tolerance, both stated in the legend.
void plotAgreement(QCustomPlot& plot, const TrialAgreement& agreement);

/// Saves a plot as PNG (raster) or PDF (vector, QCustomPlot::savePdf) by the
/// path's suffix. Throws std::runtime_error naming the file when it cannot be written.
void savePlot(QCustomPlot& plot, const QString& path, int width_px = 900, int height_px = 500);

/// Saves `plot` as `directory`/`name`.png and .pdf; returns both paths.
QStringList savePlotAsPngAndPdf(QCustomPlot& plot, const QString& directory, const QString& name);

/// Writes success, learning-time-peekaboo and learning-time-drumming as .png
/// and .pdf into `directory` (created if missing); returns the files written.
/// Needs a QApplication (offscreen is fine). Throws std::runtime_error naming the file.
QStringList saveStudyPlots(const core::StudyResults& results, const QString& directory);

}  // namespace eiha::app
