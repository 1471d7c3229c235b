#pragma once

#include <map>

#include <QLabel>
#include <QString>
#include <QWidget>

namespace eiha::widgets {

/// The status bar's permanent part: one coloured indicator per device with
/// its state (connecting, live, lost, reconnecting, stopped), the engine's
/// step rate and the number of experiences. GUI thread only.
class DeviceStatusStrip : public QWidget {
  Q_OBJECT
 public:
  explicit DeviceStatusStrip(QWidget* parent = nullptr);

  /// Adds or updates the indicator of `device` ("camera", "simulation"...) with a state name.
  void setDeviceState(const QString& device, const QString& state);
  /// Removes every device indicator.
  void clearDevices();
  /// Engine steps per second of wall time.
  void setStepRate(double steps_per_s);
  void setExperienceCount(qint64 count);
  /// The text shown for a device, e.g. "camera: live"; empty if unknown.
  QString deviceText(const QString& device) const;
  QString stepRateText() const;
  QString experienceCountText() const;

 private:
  QWidget* devicesBox_;
  std::map<QString, QLabel*> devices_;
  QLabel* stepRate_;
  QLabel* experiences_;
};

}  // namespace eiha::widgets
