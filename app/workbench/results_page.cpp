#include "app/workbench/results_page.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/runtime/results_plots.h"
#include "app/runtime/results_tables.h"
#include "app/workbench/open_study_dialog.h"
#include "sessions/database.h"
#include "sessions/trial_dao.h"

namespace eiha::app {

using core::Behaviour;

namespace {

constexpr Behaviour kBehaviours[] = {Behaviour::Peekaboo, Behaviour::Drumming};

QString gameTitle(Behaviour b) { return b == Behaviour::Peekaboo ? QObject::tr("peek-a-boo") : QObject::tr("drumming"); }

QString number(const std::optional<double>& v, int decimals = 1) {
  return v ? QString::number(*v, 'f', decimals) : QStringLiteral("--");
}

QTableWidget* makeTable(QWidget* parent, const QStringList& headers) {
  auto* table = new QTableWidget(0, static_cast<int>(headers.size()), parent);
  table->setHorizontalHeaderLabels(headers);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->verticalHeader()->setVisible(false);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->setAlternatingRowColors(true);
  return table;
}

void setRow(QTableWidget* table, int row, const QStringList& cells) {
  for (int c = 0; c < cells.size(); ++c) {
    auto* item = new QTableWidgetItem(cells[c]);
    if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table->setItem(row, c, item);
  }
}

QCustomPlot* makePlot(QWidget* parent, const QString& name) {
  auto* plot = new QCustomPlot(parent);
  plot->setObjectName(name);
  plot->setMinimumHeight(220);
  return plot;
}

sessions::StoreOptions readOnlyOptions() {
  sessions::StoreOptions options;
  options.recoverInterrupted = false;  // the recorder of a running trial may be alive in this process
  return options;
}

/// `text` broken at spaces into lines of at most `width` characters (a word longer stays whole),
/// so that a table's column headers stay narrow.
QString wrapped(const QString& text, int width = 16) {
  QStringList lines;
  QString line;
  for (const QString& word : text.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
    if (!line.isEmpty() && line.size() + 1 + word.size() > width) {
      lines << line;
      line = word;
    } else {
      line = line.isEmpty() ? word : line + QLatin1Char(' ') + word;
    }
  }
  lines << line;
  return lines.join(QLatin1Char('\n'));
}

QString kappaHeader(int grid_ms) { return QObject::tr("Kappa\n(%1 ms grid)").arg(grid_ms); }

QString withSuffix(const QString& path, const QString& suffix) {
  return QString::fromStdString(trialsCsvPathFor(path.toStdString())).replace(QStringLiteral("-trials"), suffix);
}

}  // namespace

ResultsPage::ResultsPage(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("resultsPage"));
  auto* layout = new QVBoxLayout(this);

  auto* bar = new QHBoxLayout;
  database_ = new QLabel(this);
  database_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* open = new QPushButton(tr("Open study…"), this);
  source_ = new QComboBox(this);
  source_->setObjectName(QStringLiteral("resultsSource"));
  source_->setToolTip(tr("Where the turns come from: the logs, the turns proposed from the logs, a coder, or two coders' consensus"));
  reference_ = new QComboBox(this);
  reference_->setObjectName(QStringLiteral("resultsReference"));
  samples_ = new QSpinBox(this);
  samples_->setRange(10, 1000000);
  samples_->setValue(1000);
  samples_->setSuffix(tr(" samples"));
  samples_->setToolTip(tr("Random relabellings of the permutation test (the paper: 1000)"));
  seed_ = new QSpinBox(this);
  seed_->setRange(0, 2147483647);
  seed_->setValue(1);
  seed_->setPrefix(tr("seed "));
  auto* exportTables = new QPushButton(tr("Export tables (CSV)…"), this);
  auto* exportPlots = new QPushButton(tr("Export plots (PNG, PDF)…"), this);
  bar->addWidget(new QLabel(tr("Study:"), this));
  bar->addWidget(database_, 1);
  bar->addWidget(open);
  bar->addSpacing(12);
  bar->addWidget(new QLabel(tr("Turns from"), this));
  bar->addWidget(source_);
  bar->addWidget(new QLabel(tr("Reference"), this));
  bar->addWidget(reference_);
  bar->addWidget(samples_);
  bar->addWidget(seed_);
  bar->addSpacing(12);
  bar->addWidget(exportTables);
  bar->addWidget(exportPlots);
  layout->addLayout(bar);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("resultsStatus"));
  status_->setWordWrap(true);
  layout->addWidget(status_);

  views_ = new QTabWidget(this);
  layout->addWidget(views_, 1);

  // Study: tables left, the paper's figures right.
  auto* study = new QSplitter(Qt::Horizontal, views_);
  auto* tables = new QSplitter(Qt::Vertical, study);
  summary_ = makeTable(tables, {tr("Behaviour"), tr("Condition"), tr("Learned"), tr("%"), tr("Mean (s)"), tr("SD (s)"),
                                tr("Fisher p\none-sided"), tr("Fisher p\ntwo-sided"), tr("Δ mean (s)"),
                                tr("Permutation p\ntwo-sided")});
  summary_->setObjectName(QStringLiteral("resultsSummary"));
  trials_ = makeTable(tables, {tr("Trial"), tr("Condition"), tr("Human turns"), tr("Peek-a-boo (s)"),
                               tr("Peek-a-boo\nanswered / turns"), tr("Drumming (s)"), tr("Drumming\nanswered / turns")});
  trials_->setObjectName(QStringLiteral("resultsTrials"));
  tables->setSizes({330, 670});
  auto* plots = new QSplitter(Qt::Vertical, study);
  successPlot_ = makePlot(plots, QStringLiteral("successPlot"));
  timePlots_[0] = makePlot(plots, QStringLiteral("peekabooTimePlot"));
  timePlots_[1] = makePlot(plots, QStringLiteral("drummingTimePlot"));
  study->setSizes({820, 980});
  views_->addTab(study, tr("Study"));

  // Agreement of two codings of one trial.
  auto* agreement = new QWidget(views_);
  auto* agreementLayout = new QVBoxLayout(agreement);
  auto* choose = new QHBoxLayout;
  agreementTrial_ = new QComboBox(agreement);
  agreementTrial_->setObjectName(QStringLiteral("agreementTrial"));
  coderA_ = new QComboBox(agreement);
  coderA_->setObjectName(QStringLiteral("agreementCoderA"));
  coderB_ = new QComboBox(agreement);
  coderB_->setObjectName(QStringLiteral("agreementCoderB"));
  grid_ = new QSpinBox(agreement);
  grid_->setRange(10, 10000);
  grid_->setValue(100);
  grid_->setSuffix(tr(" ms grid"));
  tolerance_ = new QSpinBox(agreement);
  tolerance_->setRange(0, 10000);
  tolerance_->setValue(500);
  tolerance_->setSuffix(tr(" ms tolerance"));
  choose->addWidget(new QLabel(tr("Trial"), agreement));
  choose->addWidget(agreementTrial_);
  choose->addWidget(new QLabel(tr("Coder A"), agreement));
  choose->addWidget(coderA_);
  choose->addWidget(new QLabel(tr("Coder B"), agreement));
  choose->addWidget(coderB_);
  choose->addWidget(grid_);
  choose->addWidget(tolerance_);
  choose->addStretch(1);
  agreementLayout->addLayout(choose);
  kappa_ = new QLabel(agreement);
  kappa_->setObjectName(QStringLiteral("agreementKappa"));
  agreementLayout->addWidget(kappa_);
  auto* agreementSplit = new QSplitter(Qt::Horizontal, agreement);
  auto* agreementTables = new QSplitter(Qt::Vertical, agreementSplit);
  agreementTable_ = makeTable(agreementTables, {tr("Label"), kappaHeader(grid_->value()), tr("Events A"),
                                                tr("Events B"), tr("Matched"), tr("Precision"), tr("Recall"), tr("F1")});
  agreementTable_->setObjectName(QStringLiteral("agreementTable"));
  confusion_ = makeTable(agreementTables, {});
  confusion_->setObjectName(QStringLiteral("agreementConfusion"));
  confusion_->verticalHeader()->setVisible(true);
  agreementPlot_ = makePlot(agreementSplit, QStringLiteral("agreementPlot"));
  agreementSplit->setSizes({1000, 800});
  agreementLayout->addWidget(agreementSplit, 1);
  views_->addTab(agreement, tr("Agreement"));

  connect(open, &QPushButton::clicked, this, &ResultsPage::chooseDatabase);
  connect(exportTables, &QPushButton::clicked, this, &ResultsPage::exportTablesInteractively);
  connect(exportPlots, &QPushButton::clicked, this, &ResultsPage::exportPlotsInteractively);
  for (QComboBox* box : {source_, reference_})
    connect(box, &QComboBox::currentIndexChanged, this, [this] {
      if (!updating_) recompute();
    });
  for (QSpinBox* box : {samples_, seed_})
    connect(box, &QSpinBox::editingFinished, this, [this] { recompute(); });
  for (QComboBox* box : {agreementTrial_, coderA_, coderB_})
    connect(box, &QComboBox::currentIndexChanged, this, [this] {
      if (!updating_) recomputeAgreement();
    });
  for (QSpinBox* box : {grid_, tolerance_})
    connect(box, &QSpinBox::valueChanged, this, [this] {
      if (!updating_) recomputeAgreement();
    });
}

void ResultsPage::setDatabasePath(const QString& path) {
  databasePath_ = path;
  refresh();
}

void ResultsPage::refresh() {
  database_->setText(databasePath_);
  const QString previousSource = source_->currentData().toString(), previousReference = reference_->currentText();
  const QString previousA = coderA_->currentText(), previousB = coderB_->currentText();
  const qlonglong previousTrial = agreementTrial_->currentData().toLongLong();
  updating_ = true;
  for (QComboBox* box : {source_, reference_, agreementTrial_, coderA_, coderB_}) box->clear();
  source_->addItem(tr("logs"), QStringLiteral("logs"));
  source_->addItem(tr("proposed turns"), QStringLiteral("proposed"));
  std::vector<std::string> coders;
  if (!databasePath_.isEmpty() && QFileInfo::exists(databasePath_)) {
    try {
      sessions::Database db;
      db.openOrThrow(databasePath_.toStdString(), readOnlyOptions());
      coders = codersOf(db);
      QStringList conditions;
      for (const auto& t : sessions::TrialDao(db.connection()).all()) {
        const QString condition = QString::fromStdString(t.condition);
        if (!conditions.contains(condition)) conditions << condition;
        agreementTrial_->addItem(tr("%1 (%2)").arg(t.id).arg(condition), QVariant::fromValue<qlonglong>(t.id));
      }
      reference_->addItems(conditions);
    } catch (const std::exception& e) {
      status_->setText(tr("Cannot read %1: %2").arg(databasePath_, QString::fromUtf8(e.what())));
    }
  }
  for (const auto& c : coders)
    source_->addItem(tr("coder %1").arg(QString::fromStdString(c)), QString::fromStdString("coder:" + c));
  for (size_t i = 0; i < coders.size(); ++i)
    for (size_t j = i + 1; j < coders.size(); ++j)
      source_->addItem(tr("consensus %1 + %2").arg(QString::fromStdString(coders[i]), QString::fromStdString(coders[j])),
                       QString::fromStdString("consensus:" + coders[i] + "," + coders[j]));
  for (QComboBox* box : {coderA_, coderB_}) {
    for (const auto& c : coders) box->addItem(QString::fromStdString(c));
    box->addItem(QString::fromLatin1(kProposedCoder));
  }
  auto restore = [](QComboBox* box, int index) {
    if (index >= 0) box->setCurrentIndex(index);
  };
  restore(source_, source_->findData(previousSource));
  const int stm = reference_->findText(QStringLiteral("stm"));
  restore(reference_, reference_->findText(previousReference) >= 0 ? reference_->findText(previousReference) : stm);
  restore(coderA_, coderA_->findText(previousA));
  restore(coderB_, coderB_->findText(previousB) >= 0 ? coderB_->findText(previousB) : coderB_->count() - 1);
  restore(agreementTrial_, agreementTrial_->findData(previousTrial));
  updating_ = false;
  recompute();
  recomputeAgreement();
}

void ResultsPage::recompute() {
  report_.reset();
  if (databasePath_.isEmpty() || !QFileInfo::exists(databasePath_)) {
    status_->setText(tr("No study database at %1.").arg(databasePath_));
    showReport();
    return;
  }
  try {
    ResultsRequest request;
    request.source = ResultsSource::parse(source_->currentData().toString().toStdString());
    request.study.reference = reference_->currentText().toStdString();
    request.study.permutationSamples = samples_->value();
    request.study.seed = static_cast<uint64_t>(seed_->value());
    sessions::Database db;
    db.openOrThrow(databasePath_.toStdString(), readOnlyOptions());
    report_ = buildStudyReport(db, request);
    QString text = tr("%1 trials from %2. Fisher's exact test against %3: one-sided p for \"%3 learns more often\" "
                      "and two-sided p. Permutation test of the difference of mean learning times against %3: "
                      "two-sided, %4 samples, seed %5.")
                       .arg(report_->results.trials.size())
                       .arg(QString::fromStdString(request.source.description(request.consensusTolerance_ms)),
                            reference_->currentText())
                       .arg(request.study.permutationSamples)
                       .arg(request.study.seed);
    if (!report_->excluded.empty()) {
      QStringList left;
      for (const auto& e : report_->excluded)
        left << tr("%1 (%2)").arg(e.trialId).arg(QString::fromStdString(e.reason));
      text += tr(" Excluded: %1.").arg(left.join(QStringLiteral(", ")));
    }
    status_->setText(text);
  } catch (const std::exception& e) {
    status_->setText(tr("Cannot compute the results of %1: %2").arg(databasePath_, QString::fromUtf8(e.what())));
  }
  showReport();
}

void ResultsPage::showReport() {
  summary_->setRowCount(0);
  trials_->setRowCount(0);
  if (!report_) {
    for (QCustomPlot* plot : {successPlot_, timePlots_[0], timePlots_[1]}) {
      plot->clearPlottables();
      plot->clearItems();
      plot->replot();
    }
    emit resultsChanged();
    return;
  }
  const core::StudyResults& r = report_->results;
  for (Behaviour b : kBehaviours)
    for (const auto& s : r.summaries[static_cast<size_t>(b)]) {
      const int row = summary_->rowCount();
      summary_->insertRow(row);
      const bool reference = !s.fisher;
      setRow(summary_, row,
             {gameTitle(b), QString::fromStdString(s.condition), tr("%1/%2").arg(s.successes).arg(s.trials),
              QString::number(s.percent, 'f', 0), number(s.meanTime_s), number(s.sdTime_s),
              reference ? tr("(reference)") : QString::fromStdString(formatP(s.fisher->greater)),
              reference ? QString() : QString::fromStdString(formatP(s.fisher->twoSided)),
              s.permutation ? QString::number(s.permutation->meanDifference, 'f', 1) : (reference ? QString() : QStringLiteral("--")),
              s.permutation ? QString::fromStdString(formatP(s.permutation->pTwoSided)) : (reference ? QString() : QStringLiteral("--"))});
    }
  for (const auto& t : r.trials) {
    const int row = trials_->rowCount();
    trials_->insertRow(row);
    QStringList cells = {QString::number(t.trialId), QString::fromStdString(t.condition), QString::number(t.humanTurns)};
    for (Behaviour b : kBehaviours) {
      const auto& o = t.behaviours[static_cast<size_t>(b)];
      cells << (o.learned ? number(o.learningTime_s) : QStringLiteral("X"))
            << tr("%1 / %2").arg(o.answeredTurns).arg(o.robotTurns);
    }
    setRow(trials_, row, cells);
  }
  plotSuccess(*successPlot_, r);
  for (Behaviour b : kBehaviours) plotLearningTimes(*timePlots_[static_cast<size_t>(b)], r, b);
  emit resultsChanged();
}

void ResultsPage::recomputeAgreement() {
  agreement_.reset();
  agreementTable_->setRowCount(0);
  confusion_->setRowCount(0);
  confusion_->setColumnCount(0);
  agreementPlot_->clearPlottables();
  agreementPlot_->clearItems();
  agreementPlot_->replot();
  agreementTable_->horizontalHeaderItem(1)->setText(kappaHeader(grid_->value()));
  if (agreementTrial_->count() == 0 || coderA_->currentText() == coderB_->currentText()) {
    kappa_->setText(agreementTrial_->count() == 0 ? tr("No trials.") : tr("Choose two different codings."));
    return;
  }
  try {
    sessions::Database db;
    db.openOrThrow(databasePath_.toStdString(), readOnlyOptions());
    agreement_ = trialAgreement(db, agreementTrial_->currentData().toLongLong(), coderA_->currentText().toStdString(),
                                coderB_->currentText().toStdString(), grid_->value(), tolerance_->value());
  } catch (const std::exception& e) {
    kappa_->setText(QString::fromUtf8(e.what()));
    return;
  }
  const TrialAgreement& a = *agreement_;
  auto kappaText = [](const core::KappaResult& k) {
    return k.kappa ? QString::number(*k.kappa, 'f', 3) : tr("undefined");
  };
  kappa_->setText(tr("Cohen's kappa %1 (%2 ms grid, %3 cells; observed %4, chance %5). Events match when start and "
                     "end are both within %6 ms; precision = matched / B's events, recall = matched / A's events.")
                      .arg(kappaText(a.grid.overall))
                      .arg(a.grid.grid_ms)
                      .arg(a.grid.overall.cells)
                      .arg(QString::fromStdString(formatShare(a.grid.overall.observedAgreement)))
                      .arg(QString::fromStdString(formatShare(a.grid.overall.chanceAgreement)))
                      .arg(a.events.tolerance_ms));
  auto addRow = [&](const core::LabelEventAgreement& e, const core::KappaResult& k) {
    const int row = agreementTable_->rowCount();
    agreementTable_->insertRow(row);
    setRow(agreementTable_, row,
           {QString::fromStdString(e.label), kappaText(k), QString::number(e.eventsA), QString::number(e.eventsB),
            QString::number(e.matched), number(e.precision, 3), number(e.recall, 3), number(e.f1, 3)});
  };
  for (const auto& e : a.events.labels) addRow(e, a.grid.kappaOf(e.label));
  addRow(a.events.overall, a.grid.overall);
  const int n = static_cast<int>(a.grid.categories.size());
  confusion_->setRowCount(n);
  confusion_->setColumnCount(n);
  QStringList names;
  for (const auto& c : a.grid.categories) names << QString::fromStdString(c);
  QStringList columns;
  for (const QString& c : names) columns << wrapped(tr("B: %1").arg(c));
  confusion_->setVerticalHeaderLabels([&] {
    QStringList rows;
    for (const QString& c : names) rows << tr("A: %1").arg(c);
    return rows;
  }());
  confusion_->setHorizontalHeaderLabels(columns);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      auto* item = new QTableWidgetItem(QString::number(a.grid.confusion[static_cast<size_t>(i)][static_cast<size_t>(j)]));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (i == j) item->setBackground(QColor(0xdf, 0xf0, 0xd8));
      confusion_->setItem(i, j, item);
    }
  plotAgreement(*agreementPlot_, a);
}

QStringList ResultsPage::exportTables(const QString& path) const {
  if (!report_) throw std::runtime_error("no results to export to " + path.toStdString());
  QStringList written;
  studySummaryCsv(report_->results).write(path.toStdString());
  written << path;
  const QString trials = QString::fromStdString(trialsCsvPathFor(path.toStdString()));
  studyTrialsCsv(report_->results).write(trials.toStdString());
  written << trials;
  if (agreement_) {
    const QString agreementPath = withSuffix(path, QStringLiteral("-agreement"));
    agreementCsv(*agreement_).write(agreementPath.toStdString());
    written << agreementPath;
  }
  return written;
}

QStringList ResultsPage::exportPlots(const QString& directory) const {
  if (!QDir().mkpath(directory)) throw std::runtime_error("cannot create folder " + directory.toStdString());
  QStringList written;
  if (report_) {
    written << savePlotAsPngAndPdf(*successPlot_, directory, QStringLiteral("success"));
    written << savePlotAsPngAndPdf(*timePlots_[0], directory, QStringLiteral("learning-time-peekaboo"));
    written << savePlotAsPngAndPdf(*timePlots_[1], directory, QStringLiteral("learning-time-drumming"));
  }
  if (agreement_)
    written << savePlotAsPngAndPdf(*agreementPlot_, directory, QStringLiteral("agreement-trial-%1").arg(agreement_->trialId));
  return written;
}

void ResultsPage::chooseDatabase() {
  OpenStudyDialog dialog(databasePath_, this);
  if (dialog.exec() == QDialog::Accepted) setDatabasePath(dialog.location());
}

void ResultsPage::exportTablesInteractively() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export the tables"),
                                                    QFileInfo(databasePath_).path() + QStringLiteral("/results.csv"),
                                                    tr("CSV files (*.csv)"));
  if (path.isEmpty()) return;
  try {
    status_->setText(tr("Wrote %1").arg(exportTables(path).join(QStringLiteral(", "))));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Export failed"), QString::fromUtf8(e.what()));
  }
}

void ResultsPage::exportPlotsInteractively() {
  const QString directory =
      QFileDialog::getExistingDirectory(this, tr("Export the plots into"), QFileInfo(databasePath_).path());
  if (directory.isEmpty()) return;
  try {
    status_->setText(tr("Wrote %1").arg(exportPlots(directory).join(QStringLiteral(", "))));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Export failed"), QString::fromUtf8(e.what()));
  }
}

}  // namespace eiha::app
