// The Results mode in the window, offscreen: opened on the study database of
// the results tests, a coder picked as the source, the tables checked cell by
// cell against the values worked out in tests/app/support_results_study.h, the
// agreement of two coders shown, and the exports: CSV tables read back, plots
// as PNG (decoded) and PDF (rendered with pdftoppm).

#include <gtest/gtest.h>

#include <qcustomplot.h>

#include <QComboBox>
#include <QDir>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>

#include "app/workbench/main_window.h"
#include "app/workbench/open_study_dialog.h"
#include "app/workbench/results_page.h"
#include "app/workbench/run_page.h"
#include "app/workbench/trial_setup_panel.h"
#include "sessions/csv_table.h"
#include "sessions/database.h"
#include "sessions/event_dao.h"
#include "tests/app/support_results_study.h"
#include "tests/app/support_workbench_fixture.h"

namespace {

using eiha::app::MainWindow;
using eiha::app::ResultsPage;

class ResultsMode : public eiha::app::testing::WorkbenchTest {};

QString cell(QTableWidget* table, int row, int column) {
  const QTableWidgetItem* item = table->item(row, column);
  return item ? item->text() : QStringLiteral("<empty>");
}

/// True when the image has at least `minimum` pixels that are not white (a plot was drawn).
bool drawn(const QImage& image, int minimum = 500) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.pixelColor(x, y).lightness() < 200) ++count;
  return count >= minimum;
}

TEST_F(ResultsMode, PickSourceCheckTablesAndExport) {
  eiha::app::testing::buildResultsStudy(databasePath_.toStdString());
  {
    // Trial 1 gets a log: hide-face 0..1000, home 1000..2000, the partner hides
    // 2100..3000: the proposals are a robot peek-a-boo turn [0,2000) and a human
    // peek-a-boo turn [2100,3000). The other trials have no log: nothing proposed.
    eiha::sessions::Database db;
    db.openOrThrow(databasePath_.toStdString());
    eiha::sessions::EventDao events(db.connection());
    events.insert(1, 0, "action_start", 0, R"({"action":"hide-face"})");
    events.insert(1, 1000, "action_end", 0, R"({"action":"hide-face"})");
    events.insert(1, 1000, "action_start", 0, R"({"action":"home"})");
    events.insert(1, 2000, "action_end", 0, R"({"action":"home"})");
    events.insert(1, 2100, "partner_hide_start", 0, "{}");
    events.insert(1, 3000, "partner_hide_end", 0, "{}");
  }
  MainWindow window;
  window.runPage()->setup()->setDatabasePath(databasePath_);
  window.resize(1800, 1050);
  window.show();
  window.setMode(MainWindow::Mode::Results);
  ResultsPage* page = window.resultsPage();
  ASSERT_NE(page, nullptr);
  EXPECT_EQ(page->databasePath(), databasePath_);
  // Sources: logs, proposed, the two coders and their consensus.
  QComboBox* source = page->sourceCombo();
  ASSERT_EQ(source->count(), 5);
  EXPECT_EQ(source->itemData(2).toString(), QStringLiteral("coder:anna"));
  EXPECT_EQ(source->itemData(4).toString(), QStringLiteral("consensus:anna,ben"));
  EXPECT_EQ(page->referenceCombo()->currentText(), QStringLiteral("stm"));

  QSignalSpy changed(page, &ResultsPage::resultsChanged);
  source->setCurrentIndex(source->findData(QStringLiteral("coder:anna")));
  ASSERT_EQ(changed.count(), 1);
  ASSERT_TRUE(page->report());

  // Summary rows: peek-a-boo stm, truncated, none, then drumming stm, truncated, none.
  QTableWidget* summary = page->summaryTable();
  ASSERT_EQ(summary->rowCount(), 6);
  EXPECT_EQ(cell(summary, 0, 2), QStringLiteral("5/5"));
  EXPECT_EQ(cell(summary, 0, 4), QStringLiteral("40.0"));    // mean of 20..60
  EXPECT_EQ(cell(summary, 0, 5), QStringLiteral("15.8"));    // sqrt(250)
  EXPECT_EQ(cell(summary, 0, 6), QStringLiteral("(reference)"));
  EXPECT_EQ(cell(summary, 1, 2), QStringLiteral("4/5"));
  EXPECT_EQ(cell(summary, 1, 6), QStringLiteral("0.500"));   // [5,0; 4,1]
  EXPECT_EQ(cell(summary, 1, 9), QStringLiteral("1.000"));   // equal means
  EXPECT_EQ(cell(summary, 4, 1), QStringLiteral("truncated"));
  EXPECT_EQ(cell(summary, 4, 3), QStringLiteral("60"));
  EXPECT_EQ(cell(summary, 4, 6), QStringLiteral("0.500"));   // [4,1; 3,2]: not the 0.417 of P(observed)
  EXPECT_EQ(cell(summary, 4, 7), QStringLiteral("1.000"));
  EXPECT_EQ(cell(summary, 4, 8), QStringLiteral("190.0"));   // 320 - 130
  EXPECT_EQ(cell(summary, 5, 6), QStringLiteral("0.024"));   // 5/210
  EXPECT_EQ(cell(summary, 5, 7), QStringLiteral("0.048"));   // 10/210
  EXPECT_EQ(cell(summary, 5, 8), QStringLiteral("--"));      // no drumming learned without STM
  for (int r = 0; r < summary->rowCount(); ++r)
    for (int c = 0; c < summary->columnCount(); ++c) EXPECT_NE(cell(summary, r, c), QStringLiteral("0.417"));
  EXPECT_TRUE(page->statusLabel()->text().contains(QStringLiteral("1000 samples")));
  EXPECT_TRUE(page->statusLabel()->text().contains(QStringLiteral("16 (status aborted)")));

  QTableWidget* trials = page->trialsTable();
  ASSERT_EQ(trials->rowCount(), 15);
  EXPECT_EQ(cell(trials, 8, 0), QStringLiteral("9"));
  EXPECT_EQ(cell(trials, 8, 3), QStringLiteral("X"));          // trial 9 did not learn peek-a-boo
  EXPECT_EQ(cell(trials, 8, 4), QStringLiteral("2 / 3"));
  EXPECT_EQ(cell(trials, 5, 5), QStringLiteral("300.0"));
  EXPECT_EQ(cell(trials, 0, 2), QStringLiteral("6"));          // human turns of trial 1

  // Truncated as the reference: per behaviour the rows truncated, stm, none.
  // Drumming none against truncated: [3,2; 0,5], P(x) = {10, 50, 50, 10}/120 for
  // x = 0..3: one-sided P(x >= 3) = 10/120, two-sided (P <= 10/120) 20/120.
  // Drumming stm: [3,2; 4,1], P(x) = {10, 50, 50, 10}/120 for x = 2..5: one-sided
  // P(x >= 3) = 110/120, two-sided 1; difference of means 130 - 320.
  QComboBox* reference = page->referenceCombo();
  reference->setCurrentIndex(reference->findText(QStringLiteral("truncated")));
  ASSERT_TRUE(page->report());
  EXPECT_EQ(cell(summary, 0, 1), QStringLiteral("truncated"));
  EXPECT_EQ(cell(summary, 0, 6), QStringLiteral("(reference)"));
  EXPECT_EQ(cell(summary, 4, 1), QStringLiteral("stm"));
  EXPECT_EQ(cell(summary, 4, 6), QStringLiteral("0.917"));
  EXPECT_EQ(cell(summary, 4, 7), QStringLiteral("1.000"));
  EXPECT_EQ(cell(summary, 4, 8), QStringLiteral("-190.0"));
  EXPECT_EQ(cell(summary, 5, 1), QStringLiteral("none"));
  EXPECT_EQ(cell(summary, 5, 6), QStringLiteral("0.083"));
  EXPECT_EQ(cell(summary, 5, 7), QStringLiteral("0.167"));
  EXPECT_TRUE(page->statusLabel()->text().contains(QStringLiteral("against truncated")));
  reference->setCurrentIndex(reference->findText(QStringLiteral("stm")));
  EXPECT_EQ(cell(summary, 5, 6), QStringLiteral("0.024"));

  // The proposed turns as the source: no trial learns (trial 1 has one answered turn).
  source->setCurrentIndex(source->findData(QStringLiteral("proposed")));
  ASSERT_TRUE(page->report());
  EXPECT_EQ(page->report()->results.trials.size(), 15u);
  EXPECT_EQ(cell(summary, 0, 2), QStringLiteral("0/5"));
  EXPECT_EQ(cell(summary, 1, 6), QStringLiteral("1.000"));  // [0,5; 0,5]
  EXPECT_EQ(cell(summary, 1, 8), QStringLiteral("--"));
  EXPECT_EQ(cell(page->trialsTable(), 0, 4), QStringLiteral("1 / 1"));
  EXPECT_TRUE(page->statusLabel()->text().contains(QStringLiteral("turns proposed from the logs")));

  // Another source: ben coded the stm trials only.
  source->setCurrentIndex(source->findData(QStringLiteral("coder:ben")));
  EXPECT_EQ(page->summaryTable()->rowCount(), 2);
  EXPECT_TRUE(page->statusLabel()->text().contains(QStringLiteral("not coded by ben")));
  source->setCurrentIndex(source->findData(QStringLiteral("coder:anna")));

  // Agreement of anna and the proposals on trial 1 (the first trial listed): anna has
  // 14 events, the proposals 2; only the robot turn [0,2000) matches (anna's human
  // turns start at 10 s and later): robot P 1/1, R 1/4, F1 2/5; all P 1/2, R 1/14, F1 2/16.
  EXPECT_EQ(page->agreementTrialCombo()->currentData().toLongLong(), 1);
  page->coderACombo()->setCurrentIndex(page->coderACombo()->findText(QStringLiteral("anna")));
  page->coderBCombo()->setCurrentIndex(page->coderBCombo()->findText(QStringLiteral("proposed")));
  ASSERT_TRUE(page->agreement());
  QTableWidget* agreement = page->agreementTable();
  ASSERT_EQ(agreement->rowCount(), 5);  // the four labels anna coded, then (all)
  EXPECT_EQ(cell(agreement, 3, 0), QStringLiteral("robot peek-a-boo turn"));
  EXPECT_EQ(cell(agreement, 3, 2), QStringLiteral("4"));
  EXPECT_EQ(cell(agreement, 3, 3), QStringLiteral("1"));
  EXPECT_EQ(cell(agreement, 3, 7), QStringLiteral("0.400"));
  EXPECT_EQ(cell(agreement, 4, 2), QStringLiteral("14"));
  EXPECT_EQ(cell(agreement, 4, 3), QStringLiteral("2"));
  EXPECT_EQ(cell(agreement, 4, 4), QStringLiteral("1"));
  EXPECT_EQ(cell(agreement, 4, 5), QStringLiteral("0.500"));
  EXPECT_EQ(cell(agreement, 4, 6), QStringLiteral("0.071"));
  EXPECT_EQ(cell(agreement, 4, 7), QStringLiteral("0.125"));
  // The same coding twice is refused.
  QLabel* kappa = page->findChild<QLabel*>(QStringLiteral("agreementKappa"));
  page->coderBCombo()->setCurrentIndex(page->coderBCombo()->findText(QStringLiteral("anna")));
  EXPECT_FALSE(page->agreement());
  EXPECT_EQ(kappa->text(), QStringLiteral("Choose two different codings."));

  // Agreement of anna and ben on trial 1: ben's events are all 200 ms later, so
  // every event matches at 500 ms (F1 1.000 in the "(all)" row).
  page->coderBCombo()->setCurrentIndex(page->coderBCombo()->findText(QStringLiteral("ben")));
  ASSERT_TRUE(page->agreement());
  ASSERT_GT(agreement->rowCount(), 1);
  EXPECT_EQ(cell(agreement, agreement->rowCount() - 1, 0), QStringLiteral("(all)"));
  EXPECT_EQ(cell(agreement, agreement->rowCount() - 1, 7), QStringLiteral("1.000"));
  // Overall kappa 0.898, observed 44 cells of 6000 apart (0.99267), chance 0.92842
  // (worked out in test_results_study.cpp, ResultsAndAgreementCommands).
  EXPECT_TRUE(kappa->text().contains(
      QStringLiteral("Cohen's kappa 0.898 (100 ms grid, 6000 cells; observed 0.9927, chance 0.9284)")))
      << kappa->text().toStdString();
  // The kappa column says its grid, and follows the grid box.
  EXPECT_EQ(agreement->horizontalHeaderItem(1)->text(), QStringLiteral("Kappa\n(100 ms grid)"));
  page->gridBox()->setValue(200);
  EXPECT_EQ(agreement->horizontalHeaderItem(1)->text(), QStringLiteral("Kappa\n(200 ms grid)"));
  EXPECT_TRUE(kappa->text().contains(QStringLiteral("(200 ms grid, 3000 cells;"))) << kappa->text().toStdString();
  page->gridBox()->setValue(100);
  EXPECT_EQ(agreement->horizontalHeaderItem(1)->text(), QStringLiteral("Kappa\n(100 ms grid)"));
  // The confusion matrix fits its pane: the five categories without a horizontal scroll bar.
  QTableWidget* confusion = page->confusionTable();
  EXPECT_EQ(confusion->columnCount(), 5);
  EXPECT_EQ(confusion->horizontalHeaderItem(0)->text(), QStringLiteral("B: human\ndrumming turn"));
  page->views()->setCurrentIndex(1);
  QCoreApplication::processEvents();
  EXPECT_EQ(confusion->horizontalScrollBar()->maximum(), 0);
  page->views()->setCurrentIndex(0);

  // Exports.
  const QString out = directory_.filePath(QStringLiteral("export"));
  const QStringList tables = page->exportTables(QDir(directory_.path()).filePath(QStringLiteral("results.csv")));
  ASSERT_EQ(tables.size(), 3);  // summary, trials, agreement
  EXPECT_EQ(eiha::sessions::CsvTable::read(tables[0].toStdString()).rows.size(), 6u);
  EXPECT_EQ(eiha::sessions::CsvTable::read(tables[1].toStdString()).rows.size(), 15u);
  const QStringList plots = page->exportPlots(out);
  ASSERT_EQ(plots.size(), 8);  // success, two learning-time plots, agreement; PNG and PDF each
  const QString pdftoppm = QStandardPaths::findExecutable(QStringLiteral("pdftoppm"));
  ASSERT_FALSE(pdftoppm.isEmpty()) << "pdftoppm (poppler-utils) is needed to check the PDF exports";
  for (const QString& file : plots) {
    if (file.endsWith(QLatin1String(".png"))) {
      const QImage image(file);
      ASSERT_FALSE(image.isNull()) << file.toStdString();
      EXPECT_EQ(image.width(), 900);
      EXPECT_TRUE(drawn(image)) << file.toStdString();
      continue;
    }
    QProcess render;
    const QString prefix = file.chopped(4) + QStringLiteral("-rendered");
    render.start(pdftoppm, {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("72"), QStringLiteral("-singlefile"),
                            file, prefix});
    ASSERT_TRUE(render.waitForFinished(30000));
    EXPECT_EQ(render.exitCode(), 0) << file.toStdString() << ": " << render.readAllStandardError().toStdString();
    const QImage rendered(prefix + QStringLiteral(".png"));
    ASSERT_FALSE(rendered.isNull()) << file.toStdString();
    EXPECT_TRUE(drawn(rendered)) << file.toStdString();
  }

  // The screenshot for the documentation, when asked for.
  const QString screenshot = qEnvironmentVariable("EIHA_RESULTS_SCREENSHOT");
  if (!screenshot.isEmpty()) {
    page->views()->setCurrentIndex(0);
    QCoreApplication::processEvents();
    EXPECT_TRUE(window.grab().save(screenshot));
    page->views()->setCurrentIndex(1);
    QCoreApplication::processEvents();
    EXPECT_TRUE(window.grab().save(QString(screenshot).replace(QStringLiteral(".png"), QStringLiteral("-agreement.png"))));
  }
}

TEST_F(ResultsMode, MissingDatabaseIsSaidAndNothingIsShown) {
  MainWindow window;
  window.runPage()->setup()->setDatabasePath(databasePath_);
  window.setMode(MainWindow::Mode::Results);
  ResultsPage* page = window.resultsPage();
  EXPECT_FALSE(page->report());
  EXPECT_TRUE(page->statusLabel()->text().contains(databasePath_));
  EXPECT_EQ(page->summaryTable()->rowCount(), 0);
  EXPECT_THROW(page->exportTables(directory_.filePath(QStringLiteral("x.csv"))), std::runtime_error);
}

}  // namespace

// "Open study…" takes a file or a postgresql:// URL; a malformed URL is named in
// the dialog and not accepted.
TEST(OpenStudyDialog, TakesAFileOrAPostgresqlUrlAndNamesABadOne) {
  eiha::app::OpenStudyDialog dialog(QStringLiteral("/data/study.sqlite"));
  EXPECT_EQ(dialog.location(), "/data/study.sqlite");
  dialog.show();
  dialog.edit()->setText(QStringLiteral("postgresql://anna:secret@db.lab.example/turn_taking"));
  dialog.okButton()->click();
  EXPECT_TRUE(dialog.isVisible());
  EXPECT_NE(dialog.result(), QDialog::Accepted);
  EXPECT_TRUE(dialog.problem()->text().contains("'postgresql://anna:secret@db.lab.example/turn_taking'"))
      << dialog.problem()->text().toStdString();
  EXPECT_TRUE(dialog.problem()->text().contains("~/.pgpass or PGPASSWORD"));
  // The wrapped message is shown whole: the label is as tall as its lines need.
  QCoreApplication::processEvents();
  EXPECT_GE(dialog.problem()->height(), dialog.problem()->heightForWidth(dialog.problem()->width()));
  dialog.edit()->setText(QStringLiteral("  postgresql://anna@db.lab.example:6543/turn_taking "));
  EXPECT_TRUE(dialog.problem()->text().isEmpty());
  dialog.okButton()->click();
  EXPECT_EQ(dialog.result(), QDialog::Accepted);
  EXPECT_EQ(dialog.location(), "postgresql://anna@db.lab.example:6543/turn_taking");
}
