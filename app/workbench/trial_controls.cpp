#include "app/workbench/trial_controls.h"

#include <QAction>
#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QStyle>
#include <QToolButton>

#include <cmath>

namespace eiha::app {

namespace {
QString clock(double seconds) {
  const int total = static_cast<int>(std::floor(std::max(0.0, seconds)));
  return QStringLiteral("%1:%2").arg(total / 60, 2, 10, QLatin1Char('0')).arg(total % 60, 2, 10, QLatin1Char('0'));
}

QToolButton* buttonFor(QAction* action, QWidget* parent) {
  auto* button = new QToolButton(parent);
  button->setDefaultAction(action);
  button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  return button;
}
}  // namespace

const QList<double>& TrialControls::speeds() {
  static const QList<double> values{1.0, 2.0, 5.0, 10.0, 0.0};
  return values;
}

TrialControls::TrialControls(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("trialControls"));
  start_ = new QAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("Start"), this);
  start_->setObjectName(QStringLiteral("startAction"));
  start_->setShortcut(QKeySequence(Qt::Key_F5));
  start_->setToolTip(tr("Start a trial (F5)"));
  pause_ = new QAction(style()->standardIcon(QStyle::SP_MediaPause), tr("Pause"), this);
  pause_->setObjectName(QStringLiteral("pauseAction"));
  pause_->setCheckable(true);
  pause_->setShortcut(QKeySequence(Qt::Key_Space));
  pause_->setToolTip(tr("Pause or resume the trial (Space)"));
  stop_ = new QAction(style()->standardIcon(QStyle::SP_MediaStop), tr("Stop"), this);
  stop_->setObjectName(QStringLiteral("stopAction"));
  stop_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
  stop_->setToolTip(tr("Stop the trial and complete its record (Shift+F5)"));
  connect(start_, &QAction::triggered, this, &TrialControls::startRequested);
  connect(pause_, &QAction::toggled, this, [this](bool paused) {
    if (running_ && paused != paused_) emit pauseToggled(paused);
  });
  connect(stop_, &QAction::triggered, this, &TrialControls::stopRequested);

  speedCombo_ = new QComboBox(this);
  speedCombo_->setObjectName(QStringLiteral("speedCombo"));
  for (int i = 0; i < speeds().size(); ++i) {
    const double factor = speeds()[i];
    const QString label = factor > 0 ? tr("%1x").arg(factor) : tr("as fast as possible");
    speedCombo_->addItem(label, factor);
    auto* action = new QAction(tr("Speed %1").arg(label), this);
    action->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + i)));
    connect(action, &QAction::triggered, this, [this, factor] { setSpeed(factor); });
    speedActions_ << action;
  }
  connect(speedCombo_, &QComboBox::currentIndexChanged, this, [this] { emit speedChanged(speed()); });

  limit_ = new QSpinBox(this);
  limit_->setObjectName(QStringLiteral("limitSpin"));
  limit_->setRange(1, 180);
  limit_->setValue(10);
  limit_->setSuffix(tr(" min"));
  connect(limit_, &QSpinBox::valueChanged, this, &TrialControls::timeLimitChanged);

  elapsed_ = new QLabel(this);
  elapsed_->setObjectName(QStringLiteral("elapsedLabel"));
  countdown_ = new QLabel(this);
  countdown_->setObjectName(QStringLiteral("countdownLabel"));
  QFont big = font();
  big.setPointSizeF(big.pointSizeF() * 1.4);
  big.setBold(true);
  elapsed_->setFont(big);
  countdown_->setFont(big);

  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(4, 4, 4, 4);
  grid->addWidget(buttonFor(start_, this), 0, 0);
  grid->addWidget(buttonFor(pause_, this), 0, 1);
  grid->addWidget(buttonFor(stop_, this), 0, 2);
  grid->addWidget(new QLabel(tr("Speed"), this), 1, 0);
  grid->addWidget(speedCombo_, 1, 1, 1, 2);
  grid->addWidget(new QLabel(tr("Limit"), this), 2, 0);
  grid->addWidget(limit_, 2, 1, 1, 2);
  grid->addWidget(new QLabel(tr("Elapsed"), this), 3, 0);
  grid->addWidget(elapsed_, 3, 1);
  grid->addWidget(countdown_, 3, 2);
  setElapsed(0.0);
  updateEnabled();
}

double TrialControls::speed() const { return speedCombo_->currentData().toDouble(); }

void TrialControls::setSpeed(double factor) {
  if (realTimeOnly_) {
    simulationSpeed_ = factor;  // applied when the sources are simulated again
    return;
  }
  for (int i = 0; i < speedCombo_->count(); ++i)
    if (speedCombo_->itemData(i).toDouble() == factor) speedCombo_->setCurrentIndex(i);
}

int TrialControls::timeLimitMinutes() const { return limit_->value(); }
void TrialControls::setTimeLimitMinutes(int minutes) { limit_->setValue(minutes); }

void TrialControls::setElapsed(double elapsed_s) {
  elapsed_->setText(clock(elapsed_s));
  const double left = timeLimitMinutes() * 60.0 - elapsed_s;
  countdown_->setText(tr("-%1").arg(clock(std::ceil(std::max(0.0, left)))));
  countdown_->setToolTip(tr("time left before the %1-minute limit").arg(timeLimitMinutes()));
}

QString TrialControls::elapsedText() const { return elapsed_->text(); }
QString TrialControls::countdownText() const { return countdown_->text(); }

void TrialControls::setState(bool running, bool paused) {
  running_ = running;
  paused_ = paused;
  pause_->setChecked(paused);
  pause_->setText(paused ? tr("Resume") : tr("Pause"));
  updateEnabled();
}

void TrialControls::setStartAllowed(bool allowed) {
  startAllowed_ = allowed;
  updateEnabled();
}

void TrialControls::setRealTimeOnly(bool on) {
  if (on == realTimeOnly_) return;
  if (on) {
    simulationSpeed_ = speed();
    setSpeed(1.0);
  }
  realTimeOnly_ = on;
  auto* model = qobject_cast<QStandardItemModel*>(speedCombo_->model());
  for (int i = 0; i < speedCombo_->count(); ++i) {
    const bool allowed = !on || speeds()[i] == 1.0;
    if (model) model->item(i)->setEnabled(allowed);
    speedActions_[i]->setEnabled(allowed);
  }
  speedCombo_->setToolTip(on ? tr("Real devices run in real time (1x)") : QString());
  if (!on) setSpeed(simulationSpeed_);
}

void TrialControls::updateEnabled() {
  start_->setEnabled(!running_ && startAllowed_);
  pause_->setEnabled(running_);
  stop_->setEnabled(running_);
  limit_->setEnabled(!running_);
}

}  // namespace eiha::app
