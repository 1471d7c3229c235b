#pragma once

#include <optional>

#include <QWidget>

#include "app/runtime/results_source.h"

class QComboBox;
class QCustomPlot;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTabWidget;

namespace eiha::app {

/// The Results mode: the paper's tables and figures for the study database,
/// from a source the user picks (the logs, the turns proposed from the logs,
/// one coder, or the consensus of two coders): learning success per condition
/// with Fisher's exact test, learning times per trial with the permutation
/// test against a reference condition, and the agreement of two codings of a
/// trial. Tables export as CSV, plots as PNG and PDF. Reads the database on
/// the GUI thread when asked (a study is a few dozen trials). GUI thread only.
class ResultsPage : public QWidget {
  Q_OBJECT
 public:
  explicit ResultsPage(QWidget* parent = nullptr);

  /// Shows the study in `path`: lists its sources, conditions and trials and recomputes.
  void setDatabasePath(const QString& path);
  QString databasePath() const { return databasePath_; }
  /// Re-reads the database and recomputes the tables and plots.
  void refresh();

  /// Writes the per-condition table to `path` and the per-trial table beside it
  /// (-trials.csv), and the agreement table (-agreement.csv) when one is shown.
  /// Returns the files written; throws std::runtime_error naming a file it cannot write.
  QStringList exportTables(const QString& path) const;
  /// Writes every plot as PNG and PDF into `directory`; returns the files written.
  QStringList exportPlots(const QString& directory) const;

  /// The results shown, if any.
  const std::optional<StudyReport>& report() const { return report_; }
  const std::optional<TrialAgreement>& agreement() const { return agreement_; }

  QComboBox* sourceCombo() const { return source_; }
  QComboBox* referenceCombo() const { return reference_; }
  QSpinBox* samplesBox() const { return samples_; }
  QTableWidget* summaryTable() const { return summary_; }
  QTableWidget* trialsTable() const { return trials_; }
  QCustomPlot* successPlot() const { return successPlot_; }
  QCustomPlot* learningTimePlot(core::Behaviour b) const { return timePlots_[static_cast<size_t>(b)]; }
  QComboBox* agreementTrialCombo() const { return agreementTrial_; }
  QComboBox* coderACombo() const { return coderA_; }
  QComboBox* coderBCombo() const { return coderB_; }
  QSpinBox* gridBox() const { return grid_; }  ///< grid width of kappa (ms)
  QTableWidget* agreementTable() const { return agreementTable_; }
  QTableWidget* confusionTable() const { return confusion_; }
  QCustomPlot* agreementPlot() const { return agreementPlot_; }
  QLabel* statusLabel() const { return status_; }
  QTabWidget* views() const { return views_; }

 signals:
  /// The tables and plots were recomputed (also after a failure, with report() empty).
  void resultsChanged();

 private:
  void recompute();
  void recomputeAgreement();
  void showReport();
  void chooseDatabase();
  void exportTablesInteractively();
  void exportPlotsInteractively();

  QString databasePath_;
  QLabel* database_;
  QComboBox* source_;
  QComboBox* reference_;
  QSpinBox* samples_;
  QSpinBox* seed_;
  QLabel* status_;
  QTabWidget* views_;
  QTableWidget* summary_;
  QTableWidget* trials_;
  QCustomPlot* successPlot_;
  std::array<QCustomPlot*, core::kBehaviourCount> timePlots_{};
  QComboBox* agreementTrial_;
  QComboBox* coderA_;
  QComboBox* coderB_;
  QSpinBox* grid_;
  QSpinBox* tolerance_;
  QLabel* kappa_;
  QTableWidget* agreementTable_;
  QTableWidget* confusion_;
  QCustomPlot* agreementPlot_;
  std::optional<StudyReport> report_;
  std::optional<TrialAgreement> agreement_;
  bool updating_ = false;  // while the combos are refilled
};

}  // namespace eiha::app
