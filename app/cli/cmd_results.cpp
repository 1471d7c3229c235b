// eiha results: the paper's tables (learning success with Fisher's exact test,
// learning times with the permutation test) for a study database, from the
// logs, the proposed turns, one coder or the consensus of two.

#include <QApplication>
#include <QString>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/runtime/results_plots.h"
#include "app/runtime/results_tables.h"
#include "app/runtime/trial_recording.h"
#include "sessions/database.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha results --db FILE [--source logs|proposed|coder:NAME|consensus:A,B] [--reference stm]\n"
    "                    [--study NAME] [--samples 1000] [--seed S] [--tolerance-ms 500] [--csv OUT] [--plots DIR]";

int resultsCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("db", std::string(kDatabaseHelp) + " (default ~/.local/share/eiha-workbench/sessions.sqlite)")
      .value("source", "where the turns come from: logs, proposed, coder:NAME or consensus:A,B", "logs")
      .value("reference", "condition the others are tested against", "stm")
      .value("study", "only trials of this study")
      .value("samples", "relabellings of the randomised permutation test", "1000")
      .value("seed", "seed of the permutation test", "1")
      .value("tolerance-ms", "consensus: events of both coders at most this far apart (start and end) are one", "500")
      .value("csv", "write the per-condition table to OUT and the per-trial table beside it (OUT-trials.csv)")
      .value("plots", "write the success and learning-time plots as PNG and PDF into DIR");
  if (!options.parse(args, kUsage)) return 0;
  app::ResultsRequest request;
  try {
    request.source = app::ResultsSource::parse(options.get("source"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--source: ") + e.what());
  }
  request.study.reference = options.get("reference");
  request.study.permutationSamples = options.getInt("samples");
  if (request.study.permutationSamples < 1) throw UsageError("--samples must be >= 1");
  request.study.seed = parseSeed(options.get("seed"));
  request.consensusTolerance_ms = options.getInt("tolerance-ms");
  if (request.consensusTolerance_ms < 0) throw UsageError("--tolerance-ms must be >= 0");
  request.studyName = options.optional("study");

  sessions::Database db;
  db.openOrThrow(databaseOption(options, app::defaultDatabasePath()));
  const app::StudyReport report = app::buildStudyReport(db, request);
  std::cout << app::formatStudyReport(report);
  if (const auto csv = options.optional("csv")) {
    app::studySummaryCsv(report.results).write(*csv);
    const std::string trials = app::trialsCsvPathFor(*csv);
    app::studyTrialsCsv(report.results).write(trials);
    std::cout << "\nwrote " << *csv << " and " << trials << "\n";
  }
  if (const auto dir = options.optional("plots")) {
    const std::unique_ptr<QApplication> application = app::plotApplication();
    for (const QString& file : app::saveStudyPlots(report.results, QString::fromStdString(*dir)))
      std::cout << "wrote " << file.toStdString() << "\n";
  }
  return 0;
}

const CommandRegistration kRegistration{
    {"results", "the paper's tables for a study: success with Fisher's test, learning times with the permutation test",
     resultsCommand}};

}  // namespace
}  // namespace eiha::cli
