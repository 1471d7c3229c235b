#include "app/workbench/main_window.h"

#include <QLabel>
#include <QStatusBar>
#include <QTabWidget>

#include "app/version.h"

namespace eiha::app {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(QString::fromLatin1(kApplicationName));
  auto* modes = new QTabWidget(this);
  modes->setObjectName(QStringLiteral("modes"));
  modes->addTab(new QLabel(tr("Run a trial"), modes), tr("Run"));
  modes->addTab(new QLabel(tr("Explore a recorded trial"), modes), tr("Explore"));
  setCentralWidget(modes);
  statusBar()->showMessage(tr("Ready"));
  resize(1280, 800);
}

}  // namespace eiha::app
