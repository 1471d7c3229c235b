#include "app/workbench/main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>

#include "app/version.h"
#include "app/workbench/code_interchange.h"
#include "app/workbench/code_page.h"
#include "app/workbench/code_shortcuts_dialog.h"
#include "app/workbench/explore_page.h"
#include "app/workbench/link_video_dialog.h"
#include "app/workbench/live_trial_controller.h"
#include "app/workbench/results_page.h"
#include "app/workbench/run_page.h"
#include "app/workbench/session_browser.h"
#include "app/workbench/trial_controls.h"
#include "app/workbench/trial_setup_panel.h"
#include "app/workbench/workbench_settings.h"
#include "widgets/device_status_strip.h"

namespace eiha::app {

namespace {
/// The trial's Pause / resume key outside Code mode.
const QKeySequence kPauseKey(Qt::Key_Space);

const char* modeKey(MainWindow::Mode mode) {
  switch (mode) {
    case MainWindow::Mode::Run:
      return "run";
    case MainWindow::Mode::Explore:
      return "explore";
    case MainWindow::Mode::Code:
      return "code";
    case MainWindow::Mode::Results:
      return "results";
  }
  return "run";
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("mainWindow"));
  setWindowTitle(QString::fromLatin1(kApplicationName));
  {
    QSettings settings;
    WorkbenchSettings::migrate(settings);
  }
  modes_ = new QTabWidget(this);
  modes_->setObjectName(QStringLiteral("modes"));
  modes_->setDocumentMode(true);
  run_ = new RunPage(modes_);
  explore_ = new ExplorePage(modes_);
  modes_->addTab(run_, tr("Run"));
  modes_->addTab(explore_, tr("Explore"));
  code_ = new CodePage(modes_);
  modes_->addTab(code_, tr("Code"));
  // Explore and Code list the same study: it is read (and crash-recovered) once for both.
  code_->browser()->mirror(explore_->browser());
  results_ = new ResultsPage(modes_);
  modes_->addTab(results_, tr("Results"));
  // The Results mode shows the study the trials are recorded to, re-read each time it is opened.
  connect(modes_, &QTabWidget::currentChanged, this, [this](int index) {
    if (modes_->widget(index) == results_) results_->setDatabasePath(run_->setup()->databasePath());
    updateModeKeys();
  });
  setCentralWidget(modes_);

  statusStrip_ = new widgets::DeviceStatusStrip(this);
  statusBar()->addPermanentWidget(statusStrip_);
  statusStrip_->setDeviceState(QStringLiteral("simulation"), QStringLiteral("stopped"));
  controller_ = new LiveTrialController(run_, statusStrip_, this);

  // Window-wide shortcuts: the controls' actions live on the window.
  QMenu* trialMenu = menuBar()->addMenu(tr("&Trial"));
  TrialControls* controls = run_->controls();
  for (QAction* action : {controls->startAction(), controls->pauseAction(), controls->stopAction()}) {
    action->setShortcutContext(Qt::WindowShortcut);
    addAction(action);
    trialMenu->addAction(action);
  }
  QMenu* speedMenu = trialMenu->addMenu(tr("&Speed"));
  for (QAction* action : controls->speedActions()) {
    addAction(action);
    speedMenu->addAction(action);
  }
  addVideoLinkMenus(trialMenu);
  addInterchangeMenus(trialMenu);
  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  auto* runMode =
      viewMenu->addAction(tr("&Run mode"), QKeySequence(Qt::CTRL | Qt::Key_F1), this, [this] { setMode(Mode::Run); });
  auto* exploreMode = viewMenu->addAction(tr("&Explore mode"), QKeySequence(Qt::CTRL | Qt::Key_F2), this,
                                          [this] { setMode(Mode::Explore); });
  auto* codeMode =
      viewMenu->addAction(tr("&Code mode"), QKeySequence(Qt::CTRL | Qt::Key_F3), this, [this] { setMode(Mode::Code); });
  auto* resultsMode = viewMenu->addAction(tr("Re&sults mode"), QKeySequence(Qt::CTRL | Qt::Key_F4), this,
                                          [this] { setMode(Mode::Results); });
  (void)runMode;
  (void)exploreMode;
  (void)codeMode;
  (void)resultsMode;
  viewMenu->addSeparator();
  for (QDockWidget* dock : run_->docks()) viewMenu->addAction(dock->toggleViewAction());
  QMenu* helpMenu = menuBar()->addMenu(tr("&Help"));
  helpMenu->addAction(tr("&Keyboard shortcuts"), QKeySequence(Qt::CTRL | Qt::Key_Slash), this,
                      &MainWindow::showKeyboardShortcuts);
  // Code keys may not take the window's keys (nor the Run mode's Esc, which Code mode shares).
  std::vector<KeyBinding> reserved = windowKeyBindings();
  for (const KeyBinding& b : run_->keyBindings()) reserved.push_back(b);
  for (QAction* menu : menuBar()->actions()) {
    const QKeySequence mnemonic = QKeySequence::mnemonic(menu->text());
    if (!mnemonic.isEmpty())
      reserved.push_back(
          {mnemonic.toString(QKeySequence::NativeText), tr("the %1 menu").arg(menu->text().remove(QLatin1Char('&')))});
  }
  code_->setWindowKeys(std::move(reserved));

  connect(controller_, &LiveTrialController::trialStarted, this, [this](qint64 id) {
    lastFailure_.clear();
    liveTrialId_ = id;
    statusBar()->showMessage(tr("Trial %1 running, recorded to %2").arg(id).arg(run_->setup()->databasePath()));
  });
  connect(controller_, &LiveTrialController::pausedChanged, this, [this](bool paused) {
    statusBar()->showMessage(paused ? tr("Trial %1 paused (Space resumes), recorded to %2")
                                          .arg(liveTrialId_)
                                          .arg(run_->setup()->databasePath())
                                    : tr("Trial %1 running, recorded to %2")
                                          .arg(liveTrialId_)
                                          .arg(run_->setup()->databasePath()));
  });
  connect(controller_, &LiveTrialController::trialFinished, this,
          [this](const QString& status, const QString&, qint64 id) {
            if (status == QLatin1String("aborted") && !lastFailure_.isEmpty())
              statusBar()->showMessage(
                  tr("Trial %1 aborted: %2. Everything recorded up to then is kept.").arg(id).arg(lastFailure_));
            else
              statusBar()->showMessage(tr("Trial %1 ended (%2); its record is complete.").arg(id).arg(status));
            lastFailure_.clear();
            explore_->browser()->refresh(run_->setup()->databasePath());
            explore_->browser()->select(id);
          });
  connect(controller_, &LiveTrialController::trialFailed, this, [this](const QString& message) {
    lastFailure_ = message;
    statusBar()->showMessage(tr("Trial failed: %1").arg(message));
  });

  resize(1600, 1000);
  restoreGeometry(WorkbenchSettings::value(WorkbenchSettings::WindowGeometry).toByteArray());
  restoreState(WorkbenchSettings::value(WorkbenchSettings::WindowState).toByteArray());
  run_->restoreLayout();
  explore_->splitter()->restoreState(WorkbenchSettings::value(WorkbenchSettings::ExploreSplitter).toByteArray());
  run_->controls()->setTimeLimitMinutes(WorkbenchSettings::value(WorkbenchSettings::TimeLimitMinutes).toInt());
  run_->controls()->setSpeed(WorkbenchSettings::value(WorkbenchSettings::Speed).toDouble());
  const QString savedMode = WorkbenchSettings::value(WorkbenchSettings::Mode).toString();
  for (Mode m : {Mode::Run, Mode::Explore, Mode::Code, Mode::Results})
    if (savedMode == QLatin1String(modeKey(m))) setMode(m);
  updateModeKeys();
  explore_->browser()->refresh(run_->setup()->databasePath());
  statusBar()->showMessage(tr("Ready"));
}

MainWindow::~MainWindow() = default;

void MainWindow::setMode(Mode mode) { modes_->setCurrentIndex(static_cast<int>(mode)); }

MainWindow::Mode MainWindow::mode() const { return static_cast<Mode>(modes_->currentIndex()); }

qint64 MainWindow::interchangeTrial() const {
  if (code_->trialId() != 0) return code_->trialId();
  return explore_->data() ? explore_->data()->trial.id : 0;
}

void MainWindow::addInterchangeMenus(QMenu* trialMenu) {
  trialMenu->addSeparator();
  QMenu* exportMenu = trialMenu->addMenu(tr("&Export"));
  struct Entry {
    QString text;
    TrialExportFormat format;
    bool withMedia;
    QString filter;
  };
  const Entry entries[] = {
      {tr("ELAN (.eaf)..."), TrialExportFormat::Eaf, false, tr("ELAN (*.eaf)")},
      {tr("ELAN (.eaf) with media..."), TrialExportFormat::Eaf, true, tr("ELAN (*.eaf)")},
      {tr("BORIS (.boris)..."), TrialExportFormat::Boris, false, tr("BORIS (*.boris)")},
      {tr("BORIS (.boris) with media..."), TrialExportFormat::Boris, true, tr("BORIS (*.boris)")},
      {tr("Coded events (CSV)..."), TrialExportFormat::AnnotationsCsv, false, tr("CSV (*.csv)")},
      {tr("Logged events (CSV)..."), TrialExportFormat::EventsCsv, false, tr("CSV (*.csv)")},
      {tr("Frames (CSV)..."), TrialExportFormat::FramesCsv, false, tr("CSV (*.csv)")},
  };
  for (const Entry& entry : entries)
    exportMenu->addAction(entry.text, this, [this, entry] {
      const qint64 trial = interchangeTrial();
      if (trial == 0) {
        statusBar()->showMessage(tr("Open a trial in Code or Explore mode to export it."));
        return;
      }
      const QString path = QFileDialog::getSaveFileName(this, tr("Export trial %1").arg(trial), QString(), entry.filter);
      if (path.isEmpty()) return;
      const InterchangeOutcome outcome =
          exportTrialFile(this, run_->setup()->databasePath(), trial, entry.format, path, entry.withMedia);
      statusBar()->showMessage(outcome.message);
      if (!outcome.ok) QMessageBox::warning(this, tr("Export"), outcome.message);
    });
  trialMenu->addAction(tr("&Import annotations..."), this, [this] {
    const qint64 trial = interchangeTrial();
    if (trial == 0) {
      statusBar()->showMessage(tr("Open a trial in Code or Explore mode to import annotations into it."));
      return;
    }
    const QString path = QFileDialog::getOpenFileName(this, tr("Import annotations into trial %1").arg(trial), QString(),
                                                      tr("Annotations (*.eaf *.boris *.csv)"));
    if (path.isEmpty()) return;
    const QString database = run_->setup()->databasePath();
    InterchangeOutcome outcome = importAnnotationFile(this, database, trial, path, code_->coder());
    if (outcome.duplicate &&
        QMessageBox::question(this, tr("Import"), outcome.message + tr("\n\nReplace what that import brought?")) ==
            QMessageBox::Yes)
      outcome = importAnnotationFile(this, database, trial, path, code_->coder(), true);
    statusBar()->showMessage(outcome.message);
    if (!outcome.ok) QMessageBox::warning(this, tr("Import"), outcome.message);
    if (outcome.ok && code_->trialId() == trial) code_->openTrial(database, trial);
  });
}

void MainWindow::updateModeKeys() {
  run_->controls()->pauseAction()->setShortcut(mode() == Mode::Code ? QKeySequence() : kPauseKey);
}

std::vector<KeyBinding> MainWindow::windowKeyBindings() const {
  std::vector<KeyBinding> keys;
  QAction* pause = run_->controls()->pauseAction();
  for (QMenu* menu : menuBar()->findChildren<QMenu*>())
    for (QAction* action : menu->actions()) {
      if (action == pause) {
        keys.push_back({kPauseKey.toString(QKeySequence::NativeText),
                        tr("Pause / resume the trial (in Code mode Space plays / pauses the video instead)")});
        continue;
      }
      QStringList names;
      for (const QKeySequence& k : action->shortcuts()) names << k.toString(QKeySequence::NativeText);
      if (!names.isEmpty()) keys.push_back({names.join(QStringLiteral(", ")), action->text().remove(QLatin1Char('&'))});
    }
  return keys;
}

std::vector<KeyboardShortcutsDialog::Group> MainWindow::keyBindings() const {
  return {{tr("Window"), windowKeyBindings()},
          {tr("Run mode"), run_->keyBindings()},
          {tr("Code mode"), code_->keyBindings()}};
}

void MainWindow::showKeyboardShortcuts() {
  // One dialog at a time, rebuilt for the current scheme's keys.
  if (auto* old = findChild<KeyboardShortcutsDialog*>()) old->close();
  auto* dialog = new KeyboardShortcutsDialog(keyBindings(), this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->show();
}

void MainWindow::addVideoLinkMenus(QMenu* trialMenu) {
  trialMenu->addSeparator();
  linkVideo_ = trialMenu->addAction(tr("&Link external video..."), this, [this] { showLinkVideo(); });
  linkVideo_->setObjectName(QStringLiteral("linkVideoAction"));
  linkVideo_->setStatusTip(tr("Link a video recorded elsewhere (a room camera) to the trial open in Code mode"));
  unlinkVideo_ = trialMenu->addAction(tr("&Remove external video link"), this, [this] {
    const auto link = code_->externalLink();
    if (!link) return;
    if (code_->unlinkVideo())
      statusBar()->showMessage(tr("Trial %1 no longer links %2 (the file itself is untouched).")
                                   .arg(code_->trialId())
                                   .arg(QString::fromStdString(link->path)));
    else
      QMessageBox::warning(this, tr("Remove external video link"), code_->lastError());
  });
  unlinkVideo_->setObjectName(QStringLiteral("unlinkVideoAction"));
  auto update = [this] {
    linkVideo_->setEnabled(code_->trialId() != 0);
    unlinkVideo_->setEnabled(code_->externalLink().has_value());
  };
  connect(code_, &CodePage::trialOpened, this, update);
  connect(code_, &CodePage::externalLinkChanged, this, update);
  update();
}

LinkVideoDialog* MainWindow::showLinkVideo() {
  if (code_->trialId() == 0) {
    statusBar()->showMessage(tr("Open a trial in Code mode to link an external video to it."));
    return nullptr;
  }
  auto* dialog = new LinkVideoDialog(code_, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this] {
    setMode(Mode::Code);
    const auto& link = code_->externalLink();
    if (!link) return;
    statusBar()->showMessage(
        tr("Trial %1: %2 linked at offset %3 ms; align it with Alt+Left / Alt+Right on an event seen in both videos.")
            .arg(code_->trialId())
            .arg(QString::fromStdString(link->path))
            .arg(link->offset_ms));
  });
  dialog->open();
  return dialog;
}

void MainWindow::saveSettings() const {
  WorkbenchSettings::setValue(WorkbenchSettings::WindowGeometry, saveGeometry());
  WorkbenchSettings::setValue(WorkbenchSettings::WindowState, saveState());
  WorkbenchSettings::setValue(WorkbenchSettings::Mode, QString::fromLatin1(modeKey(mode())));
  WorkbenchSettings::setValue(WorkbenchSettings::ExploreSplitter, explore_->splitter()->saveState());
  WorkbenchSettings::setValue(WorkbenchSettings::TimeLimitMinutes, run_->controls()->timeLimitMinutes());
  WorkbenchSettings::setValue(WorkbenchSettings::Speed, run_->controls()->simulationSpeed());
  run_->saveLayout();
  run_->setup()->saveSettings();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveSettings();
  if (controller_->isRunning()) {
    // No question asked: the trial is ended and recorded as aborted.
    controller_->abort();
    statusBar()->showMessage(
        tr("Trial %1 was still running when the window closed: recorded as aborted.").arg(controller_->trialId()));
  }
  QMainWindow::closeEvent(event);
}

}  // namespace eiha::app
