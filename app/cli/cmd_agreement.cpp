// eiha agreement: how far two coders (or a coder and the turns proposed from
// the logs) agree on one trial: Cohen's kappa on a time grid and event
// precision / recall / F1 with a tolerance.

#include <QApplication>
#include <qcustomplot.h>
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
    "Usage: eiha agreement --db FILE --trial N --coders A,B [--grid-ms 100] [--tolerance-ms 500] [--csv OUT]\n"
    "                      [--plot FILE.png|FILE.pdf]   (B may be 'proposed': the turns proposed from the logs)";

int agreementCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("db", std::string(kDatabaseHelp) + " (default ~/.local/share/eiha-workbench/sessions.sqlite)")
      .value("trial", "trial id")
      .value("coders", "two coder names, A,B (A is the reference of precision and recall; 'proposed' = from the logs)")
      .value("grid-ms", "width of the time grid of Cohen's kappa", "100")
      .value("tolerance-ms", "events match when start and end are both at most this far apart", "500")
      .value("csv", "write the per-label table to OUT")
      .value("plot", "write the agreement per label as PNG or PDF");
  if (!options.parse(args, kUsage)) return 0;
  const std::string coders = options.get("coders");
  const size_t comma = coders.find(',');
  if (comma == std::string::npos || comma == 0 || comma + 1 == coders.size() ||
      coders.find(',', comma + 1) != std::string::npos)
    throw UsageError("--coders '" + coders + "': expected two names, A,B");
  const std::string coderA = coders.substr(0, comma), coderB = coders.substr(comma + 1);
  if (coderA == coderB)
    throw UsageError("--coders '" + coders + "': the same coding twice; name two different codings (a coding always " +
                     "agrees with itself)");
  const int grid = options.getInt("grid-ms"), tolerance = options.getInt("tolerance-ms");
  if (grid <= 0) throw UsageError("--grid-ms must be > 0");
  if (tolerance < 0) throw UsageError("--tolerance-ms must be >= 0");
  sessions::Database db;
  db.openOrThrow(databaseOption(options, app::defaultDatabasePath()));
  const app::TrialAgreement agreement =
      app::trialAgreement(db, options.getInt("trial"), coderA, coderB, grid, tolerance);
  std::cout << app::formatAgreement(agreement);
  if (const auto csv = options.optional("csv")) {
    app::agreementCsv(agreement).write(*csv);
    std::cout << "\nwrote " << *csv << "\n";
  }
  if (const auto file = options.optional("plot")) {
    const std::unique_ptr<QApplication> application = app::plotApplication();
    QCustomPlot plot;
    app::plotAgreement(plot, agreement);
    app::savePlot(plot, QString::fromStdString(*file));
    std::cout << "wrote " << *file << "\n";
  }
  return 0;
}

const CommandRegistration kRegistration{
    {"agreement", "agreement of two coders on a trial: Cohen's kappa on a time grid, event F1 with a tolerance",
     agreementCommand}};

}  // namespace
}  // namespace eiha::cli
