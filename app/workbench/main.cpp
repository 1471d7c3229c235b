// eiha-workbench: the Qt desktop workbench of EIHA Workbench.

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QSettings>
#include <QSlider>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>

#include "app/version.h"
#include "app/workbench/explore_page.h"
#include "app/workbench/live_trial_controller.h"
#include "app/workbench/main_window.h"
#include "app/workbench/run_page.h"
#include "app/workbench/session_browser.h"
#include "app/workbench/trial_controls.h"
#include "app/workbench/trial_setup_panel.h"

namespace {

/// --screenshot: runs a simulated trial for `seconds` of trial time as fast as
/// possible, shows the chosen mode and saves a picture of the window.
int takeScreenshot(QApplication& application, const QString& file, const QString& mode, double seconds,
                   const QString& databasePath) {
  using eiha::app::MainWindow;
  MainWindow window;
  window.resize(1600, 1000);
  window.runPage()->setup()->setDatabasePath(databasePath);
  window.runPage()->controls()->setSpeed(0.0);
  window.runPage()->controls()->setTimeLimitMinutes(std::max(1, static_cast<int>(std::ceil(seconds / 60.0)) + 1));
  window.setMode(MainWindow::Mode::Run);
  window.show();
  const auto steps = static_cast<qint64>(seconds * 10.0);
  int result = 1;
  auto save = [&] {
    QApplication::processEvents();
    const bool ok = window.grab().save(file);
    std::fprintf(ok ? stdout : stderr, ok ? "saved %s\n" : "cannot write %s\n", qPrintable(file));
    result = ok ? 0 : 1;
    application.quit();
  };
  auto* controller = window.trialController();
  QObject::connect(controller, &eiha::app::LiveTrialController::trialFailed, &application, [&](const QString& m) {
    std::fprintf(stderr, "trial failed: %s\n", qPrintable(m));
    application.exit(1);
  });
  QObject::connect(controller, &eiha::app::LiveTrialController::stepsShownChanged, &application, [&](qint64 shown) {
    if (shown < steps || !controller->isRunning()) return;
    if (mode == QLatin1String("explore"))
      controller->stop();
    else
      controller->setPaused(true), QTimer::singleShot(300, &application, save);
  });
  QObject::connect(controller, &eiha::app::LiveTrialController::trialFinished, &application,
                   [&](const QString&, const QString&, qint64 id) {
                     if (mode != QLatin1String("explore")) {
                       QTimer::singleShot(300, &application, save);
                       return;
                     }
                     window.setMode(MainWindow::Mode::Explore);
                     window.explorePage()->openTrial(id);
                   });
  QObject::connect(window.explorePage(), &eiha::app::ExplorePage::trialLoaded, &application, [&] {
    auto* page = window.explorePage();
    page->slider()->setValue(
        static_cast<int>(page->data()->frames.empty() ? 0 : page->data()->frames.back().step * 2 / 3));
    QTimer::singleShot(300, &application, save);
  });
  QTimer::singleShot(0, controller, &eiha::app::LiveTrialController::start);
  application.exec();
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  // Screenshots are taken offscreen unless a platform was chosen; --help and
  // --version need no display either.
  for (int i = 1; i < argc; ++i) {
    const QByteArray arg(argv[i]);
    const bool noWindow = arg == "--screenshot" || arg == "--help" || arg == "-h" || arg == "--version" || arg == "-v";
    if (noWindow && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QApplication application(argc, argv);
  QApplication::setApplicationName(QStringLiteral("eiha-workbench"));
  QApplication::setOrganizationName(QStringLiteral("eiha-workbench"));
  QApplication::setApplicationVersion(QString::fromLatin1(eiha::app::kVersion));
  QApplication::setApplicationDisplayName(QString::fromLatin1(eiha::app::kApplicationName));

  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral("EIHA Workbench: run, supervise and analyse turn-taking trials between a (simulated) iCub\n"
                     "and a human partner with the Extended Interaction History Architecture."));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshot(
      QStringLiteral("screenshot"), QStringLiteral("Run a simulated trial offscreen and save a picture of the window."),
      QStringLiteral("FILE.png"));
  const QCommandLineOption mode(QStringLiteral("mode"), QStringLiteral("Mode shown in the screenshot: run or explore."),
                                QStringLiteral("run|explore"), QStringLiteral("run"));
  const QCommandLineOption seconds(QStringLiteral("simulate-seconds"),
                                   QStringLiteral("Trial time simulated before the screenshot (s, default 60)."),
                                   QStringLiteral("S"), QStringLiteral("60"));
  const QCommandLineOption database(
      QStringLiteral("database"),
      QStringLiteral("Study database for the screenshot's trial (default: a temporary one)."), QStringLiteral("PATH"));
  parser.addOptions({screenshot, mode, seconds, database});
  parser.process(application);

  if (parser.isSet(screenshot)) {
    const QString chosenMode = parser.value(mode);
    if (chosenMode != QLatin1String("run") && chosenMode != QLatin1String("explore")) {
      std::fprintf(stderr, "--mode must be run or explore (got \"%s\")\n", qPrintable(chosenMode));
      return 2;
    }
    bool ok = false;
    const double s = parser.value(seconds).toDouble(&ok);
    if (!ok || s <= 0 || s > 3600) {
      std::fprintf(stderr, "--simulate-seconds must be a number of seconds in (0, 3600] (got \"%s\")\n",
                   qPrintable(parser.value(seconds)));
      return 2;
    }
    // Never touch the user's settings or database.
    QTemporaryDir scratch;
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, scratch.path());
    QApplication::setOrganizationName(QStringLiteral("eiha-workbench-screenshot"));
    const QString db =
        parser.isSet(database) ? parser.value(database) : scratch.filePath(QStringLiteral("screenshot.sqlite"));
    return takeScreenshot(application, parser.value(screenshot), chosenMode, s, db);
  }

  eiha::app::MainWindow window;
  window.show();
  return application.exec();
}
