#pragma once

#include <QString>
#include <QWidget>

#include "app/runtime/device_sources.h"

class QComboBox;
class QLineEdit;

namespace eiha::app {

/// The trial setup's Robot choice: Simulated, or the real iCub over YARP with its name
/// server address (yarp://HOST[:PORT][/ROBOT_PREFIX]; no host = yarp.conf) and the wire
/// dialect (YARP 3.x, what iCubs run, or 4.x). GUI thread only.
class RobotChoiceWidget : public QWidget {
  Q_OBJECT
 public:
  explicit RobotChoiceWidget(QWidget* parent = nullptr);

  /// True when the real robot is chosen.
  bool real() const;
  /// Chooses the robot (what the researcher picks and types).
  void set(bool real, const QString& address = {},
           eiha::devices::yarp::YarpDialect dialect = eiha::devices::yarp::YarpDialect::V3);
  /// The problem with the address ("robot: ..."), empty when simulated or valid.
  QString problem() const;
  /// "simulated" or the address, for the trial's sources record.
  QString sourceText() const;
  /// Adds the body and its eye camera (<prefix>/cam/left, unless `cameraChosenElsewhere`) to `spec`.
  void addTo(DeviceSourceSpec& spec, bool cameraChosenElsewhere) const;
  /// Saves and restores the choice in the settings.
  void saveSettings() const;
  void setLocked(bool locked);

 signals:
  void changed();

 private:
  eiha::devices::yarp::YarpDialect dialect() const;
  void updateEnabled();

  QComboBox* kind_;
  QLineEdit* address_;
  QComboBox* dialect_;
};

}  // namespace eiha::app
