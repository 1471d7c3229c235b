#pragma once

#include <map>
#include <optional>
#include <string>

#include <QJsonObject>
#include <QStringList>
#include <QWidget>

#include "app/workbench/trial_request.h"
#include "core/engine_parameters.h"
#include "devices/partner_model.h"

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace eiha::app {

class RobotChoiceWidget;

/// One device's source as chosen in the setup: simulated, or a real device at `address`.
struct DeviceSourceChoice {
  bool real = false;
  QString address;  ///< camera: index, file or URL; eye tracker: pupil://... or CSV[,VIDEO]; drum: midi:/audio:/file:
};

/// Checks a real source's address before a trial starts; returns the problem
/// (naming the field: "robot camera: ...", "eye tracker: ...", "drum: ...") or
/// an empty string. Files named must exist; Pupil ports must be 1..65535.
QString checkRobotCameraAddress(const QString& address);
QString checkEyeTrackerAddress(const QString& address);
QString checkDrumAddress(const QString& address);
/// Checks the study database path before a trial starts: its folder must exist
/// and be writable, and an existing path must be a writable file. Returns the
/// problem ("database: ...") or an empty string.
QString checkDatabasePath(const QString& path);

/// Trial setup: study, participant pseudonym, condition preset (STM,
/// truncated STM, no STM, and the three as the original ran) with every
/// engine parameter visible and editable, the simulated partner (trained
/// teacher or naive), the robot's timing (iCub or fast), sources per
/// device, seed and database. Values are checked as they are
/// typed: a wrong value is named and explained (EngineParameters::validate()
/// and the JSON reader's messages) before a trial can start. Last choices
/// are saved to and restored from the settings. GUI thread only.
class TrialSetupPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TrialSetupPanel(QWidget* parent = nullptr);

  /// The request when every field is valid, otherwise nullopt (and the problems are shown).
  std::optional<TrialRequest> request();
  /// The problems of the current values, one message per problem naming the parameter; empty when valid.
  QStringList problems() const { return problems_; }
  bool isValid() const { return problems_.isEmpty(); }
  /// Sets one parameter's text by its dotted name ("stm.mem_length_s", "frame_rate_hz"); false if unknown.
  bool setParameterText(const QString& dottedName, const QString& text);
  QString parameterText(const QString& dottedName) const;
  /// Selects a condition preset by name (EngineParameters::presetNames(): stm, truncated,
  /// none, original-stm, ...); loads its parameters.
  void setCondition(const QString& name);
  QString condition() const;
  /// The simulated partner of the next trial.
  void setPartner(eiha::devices::PartnerProfile profile);
  eiha::devices::PartnerProfile partner() const;
  /// The robot timing profile of the next trial: "icub" or "fast" (ActionLibrary::profileNames()).
  void setRobotProfile(const QString& profile);
  QString robotProfile() const;
  void setDatabasePath(const QString& path);
  QString databasePath() const;
  void setSeed(uint64_t seed);
  /// Chooses each device's source (what the researcher picks and types in the panel).
  void setRobotCameraSource(const DeviceSourceChoice& choice);
  void setEyeTrackerSource(const DeviceSourceChoice& choice);
  void setDrumSource(const DeviceSourceChoice& choice);
  /// Whether at least one device is set to a real source (trials then run in real time).
  bool usesRealSources() const;
  /// Saves the current choices to the settings.
  void saveSettings() const;
  /// Disables editing while a trial runs.
  void setLocked(bool locked);
  QLabel* problemLabel() const { return problemLabel_; }
  /// The Robot row: simulated, or the real iCub over YARP.
  RobotChoiceWidget* robotChoice() const { return robot_; }

 signals:
  void validityChanged(bool valid);
  /// At least one device switched to a real source (true) or all are simulated again (false).
  void realSourcesChanged(bool anyReal);

 private:
  void loadParameters(const eiha::core::EngineParameters& parameters);
  eiha::core::EngineParameters parametersFromEditors(QStringList& problems) const;
  void revalidate();
  QJsonObject editorsToJson(QStringList& problems) const;

  QLineEdit* study_;
  QLineEdit* participant_;
  QComboBox* condition_;
  QComboBox* partner_;
  QComboBox* robotTiming_;
  QLineEdit* seed_;
  QLineEdit* database_;
  /// One device's row: simulated / real, and the real source's address.
  struct SourceRow {
    QComboBox* kind = nullptr;
    QLineEdit* address = nullptr;
    DeviceSourceChoice choice() const;
    void set(const DeviceSourceChoice& choice);
  };
  SourceRow makeSourceRow(const QString& name, const QString& sourceSetting, const QString& addressSetting,
                          const QString& placeholder, const QString& tip);
  SourceRow robotCamera_;
  SourceRow eyeTracker_;
  SourceRow drum_;
  bool anyRealShown_ = false;
  RobotChoiceWidget* robot_ = nullptr;
  QTreeWidget* parameters_;
  QLabel* problemLabel_;
  std::map<QString, QTreeWidgetItem*> items_;  // by dotted name
  std::map<QString, QJsonValue::Type> types_;  // JSON type of each parameter
  QStringList problems_;
  bool loading_ = false;
};

}  // namespace eiha::app
