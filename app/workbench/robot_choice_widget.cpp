#include "app/workbench/robot_choice_widget.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QSettings>
#include <QVBoxLayout>

namespace eiha::app {

namespace {
// Settings keys of this choice, with their defaults.
const char* const kKindKey = "run/robot_kind";  // "simulated" | "yarp"
const char* const kAddressKey = "run/robot_yarp_address";
const char* const kDialectKey = "run/robot_yarp_dialect";  // "3" | "4"
const char* const kDefaultAddress = "yarp://10.0.0.1:10000/icub";
}  // namespace

RobotChoiceWidget::RobotChoiceWidget(QWidget* parent) : QWidget(parent) {
  kind_ = new QComboBox(this);
  kind_->setObjectName(QStringLiteral("robotKindCombo"));
  kind_->addItem(tr("Simulated"), QStringLiteral("simulated"));
  kind_->addItem(tr("YARP"), QStringLiteral("yarp"));
  kind_->setToolTip(
      tr("Simulated: the simulated iCub. YARP: the real iCub (or iCub_SIM) through its YARP name server; "
         "trials then run in real time and start with a slow move to the rest pose"));
  address_ = new QLineEdit(this);
  address_->setObjectName(QStringLiteral("robotAddressEdit"));
  address_->setPlaceholderText(tr("yarp://HOST[:PORT][/ROBOT_PREFIX]"));
  address_->setToolTip(
      tr("The YARP name server (port 10000 by default; yarp:// alone = the one in yarp.conf) and "
         "the robot's port prefix (/icub by default). The eye camera is <prefix>/cam/left unless "
         "the Robot camera row names another source."));
  dialect_ = new QComboBox(this);
  dialect_->setObjectName(QStringLiteral("robotDialectCombo"));
  dialect_->addItem(tr("YARP 3.x"), QStringLiteral("3"));
  dialect_->addItem(tr("YARP 4.x"), QStringLiteral("4"));
  dialect_->setToolTip(tr("The robot's YARP version: 3.x is what iCubs run; 4.x uses other control-board commands"));
  // Kind and dialect on one line, the address below at full width (it is long).
  auto* rows = new QVBoxLayout(this);
  rows->setContentsMargins(0, 0, 0, 0);
  rows->setSpacing(2);
  auto* line = new QHBoxLayout();
  line->addWidget(kind_, 1);
  line->addWidget(dialect_, 1);
  rows->addLayout(line);
  rows->addWidget(address_);

  const QSettings settings;
  const int kind = kind_->findData(settings.value(kKindKey, QStringLiteral("simulated")).toString());
  kind_->setCurrentIndex(kind < 0 ? 0 : kind);
  address_->setText(settings.value(kAddressKey, QString::fromLatin1(kDefaultAddress)).toString());
  const int dialect = dialect_->findData(settings.value(kDialectKey, QStringLiteral("3")).toString());
  dialect_->setCurrentIndex(dialect < 0 ? 0 : dialect);
  updateEnabled();
  connect(kind_, &QComboBox::currentIndexChanged, this, [this] {
    updateEnabled();
    emit changed();
  });
  connect(address_, &QLineEdit::textChanged, this, &RobotChoiceWidget::changed);
  connect(dialect_, &QComboBox::currentIndexChanged, this, &RobotChoiceWidget::changed);
}

bool RobotChoiceWidget::real() const { return kind_->currentData().toString() == QLatin1String("yarp"); }

eiha::devices::yarp::YarpDialect RobotChoiceWidget::dialect() const {
  return dialect_->currentData().toString() == QLatin1String("4") ? eiha::devices::yarp::YarpDialect::V4
                                                                  : eiha::devices::yarp::YarpDialect::V3;
}

void RobotChoiceWidget::set(bool real, const QString& address, eiha::devices::yarp::YarpDialect dialect) {
  kind_->setCurrentIndex(real ? 1 : 0);
  if (!address.isEmpty()) address_->setText(address);
  dialect_->setCurrentIndex(dialect == eiha::devices::yarp::YarpDialect::V4 ? 1 : 0);
}

QString RobotChoiceWidget::problem() const {
  if (!real()) return {};
  try {
    parseYarpRobotSpec(address_->text().trimmed().toStdString(), dialect());
    address_->setStyleSheet(QString());
    return {};
  } catch (const std::invalid_argument& error) {
    address_->setStyleSheet(QStringLiteral("QLineEdit { background: #ffd0d0; }"));
    QString text = QString::fromStdString(error.what());
    if (text.startsWith(QLatin1String("--robot "))) text = text.mid(8);
    return tr("robot: %1").arg(text);
  }
}

QString RobotChoiceWidget::sourceText() const {
  return real() ? address_->text().trimmed() : QStringLiteral("simulated");
}

void RobotChoiceWidget::addTo(DeviceSourceSpec& spec, bool cameraChosenElsewhere) const {
  if (!real()) return;
  spec.robot = parseYarpRobotSpec(address_->text().trimmed().toStdString(), dialect());
  if (cameraChosenElsewhere) return;
  eiha::devices::yarp::YarpCameraConfig camera;
  camera.nameServer = spec.robot->nameServer;
  camera.dialect = spec.robot->dialect;
  camera.port = spec.robot->robotPrefix + "/cam/left";
  spec.robotCamera = camera;
}

void RobotChoiceWidget::saveSettings() const {
  QSettings settings;
  settings.setValue(kKindKey, kind_->currentData());
  settings.setValue(kAddressKey, address_->text().trimmed());
  settings.setValue(kDialectKey, dialect_->currentData());
}

void RobotChoiceWidget::setLocked(bool locked) {
  kind_->setEnabled(!locked);
  address_->setEnabled(!locked && real());
  dialect_->setEnabled(!locked && real());
}

void RobotChoiceWidget::updateEnabled() {
  address_->setEnabled(real());
  dialect_->setEnabled(real());
}

}  // namespace eiha::app
