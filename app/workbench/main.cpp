// eiha-workbench: the Qt desktop workbench of EIHA Workbench.

#include <QApplication>
#include <QCommandLineParser>

#include "app/version.h"
#include "app/workbench/main_window.h"

int main(int argc, char** argv) {
  QApplication application(argc, argv);
  QApplication::setApplicationName(QStringLiteral("eiha-workbench"));
  QApplication::setOrganizationName(QStringLiteral("eiha-workbench"));
  QApplication::setApplicationVersion(QString::fromLatin1(eiha::app::kVersion));
  QApplication::setApplicationDisplayName(QString::fromLatin1(eiha::app::kApplicationName));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "EIHA Workbench: run, supervise and analyse turn-taking trials between a (simulated) iCub\n"
      "and a human partner with the Extended Interaction History Architecture."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.process(application);

  eiha::app::MainWindow window;
  window.show();
  return application.exec();
}
