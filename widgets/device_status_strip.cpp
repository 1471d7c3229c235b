#include "widgets/device_status_strip.h"

#include <QHBoxLayout>

namespace eiha::widgets {

namespace {
QString colourOfState(const QString& state) {
  if (state == QLatin1String("live")) return QStringLiteral("#2ca02c");
  if (state == QLatin1String("connecting") || state == QLatin1String("reconnecting")) return QStringLiteral("#e0a000");
  if (state == QLatin1String("lost")) return QStringLiteral("#d62728");
  return QStringLiteral("#8a8a8a");
}
}  // namespace

DeviceStatusStrip::DeviceStatusStrip(QWidget* parent)
    : QWidget(parent), devicesBox_(new QWidget(this)), stepRate_(new QLabel(this)), experiences_(new QLabel(this)) {
  setObjectName(QStringLiteral("deviceStatusStrip"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* devicesLayout = new QHBoxLayout(devicesBox_);
  devicesLayout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(devicesBox_);
  layout->addSpacing(12);
  layout->addWidget(stepRate_);
  layout->addSpacing(12);
  layout->addWidget(experiences_);
  stepRate_->setObjectName(QStringLiteral("stepRateLabel"));
  experiences_->setObjectName(QStringLiteral("experienceCountLabel"));
  setStepRate(0.0);
  setExperienceCount(0);
}

void DeviceStatusStrip::setDeviceState(const QString& device, const QString& state) {
  QLabel*& label = devices_[device];
  if (!label) {
    label = new QLabel(devicesBox_);
    label->setObjectName(QStringLiteral("device_") + device);
    devicesBox_->layout()->addWidget(label);
  }
  label->setText(QStringLiteral("<span style='color:%1'>&#9679;</span> %2: %3")
                     .arg(colourOfState(state), device.toHtmlEscaped(), state.toHtmlEscaped()));
  label->setProperty("plainText", device + QStringLiteral(": ") + state);
}

void DeviceStatusStrip::clearDevices() {
  for (auto& [name, label] : devices_) delete label;
  devices_.clear();
}

void DeviceStatusStrip::setStepRate(double steps_per_s) {
  stepRate_->setText(tr("engine %1 steps/s").arg(steps_per_s, 0, 'f', steps_per_s < 100 ? 1 : 0));
}

void DeviceStatusStrip::setExperienceCount(qint64 count) { experiences_->setText(tr("%1 experiences").arg(count)); }

QString DeviceStatusStrip::deviceText(const QString& device) const {
  auto it = devices_.find(device);
  return it == devices_.end() ? QString() : it->second->property("plainText").toString();
}

QString DeviceStatusStrip::stepRateText() const { return stepRate_->text(); }
QString DeviceStatusStrip::experienceCountText() const { return experiences_->text(); }

}  // namespace eiha::widgets
