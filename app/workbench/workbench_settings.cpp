#include "app/workbench/workbench_settings.h"

#include <utility>

namespace eiha::app {

const SettingKey WorkbenchSettings::WindowGeometry{"window/geometry", QByteArray()};
const SettingKey WorkbenchSettings::WindowState{"window/state", QByteArray()};
const SettingKey WorkbenchSettings::RunLayoutState{"run/layout", QByteArray()};
const SettingKey WorkbenchSettings::ExploreSplitter{"explore/splitter", QByteArray()};
const SettingKey WorkbenchSettings::Mode{"window/mode", QStringLiteral("run")};
const SettingKey WorkbenchSettings::Study{"trial/study", QStringLiteral("pilot")};
const SettingKey WorkbenchSettings::Participant{"trial/participant", QStringLiteral("P01")};
const SettingKey WorkbenchSettings::Condition{"trial/condition", QStringLiteral("stm")};
const SettingKey WorkbenchSettings::Partner{"trial/partner", QStringLiteral("teacher")};
const SettingKey WorkbenchSettings::RobotProfile{"trial/robot_profile", QStringLiteral("icub")};
const SettingKey WorkbenchSettings::ParametersJson{"trial/parameters_json", QString()};
const SettingKey WorkbenchSettings::Seed{"trial/seed", QStringLiteral("1")};
const SettingKey WorkbenchSettings::RobotCameraSource{"sources/robot_camera", QStringLiteral("simulated")};
const SettingKey WorkbenchSettings::RobotCameraAddress{"sources/robot_camera_address", QStringLiteral("0")};
const SettingKey WorkbenchSettings::EyeTrackerSource{"sources/eye_tracker", QStringLiteral("simulated")};
const SettingKey WorkbenchSettings::EyeTrackerAddress{"sources/eye_tracker_address",
                                                      QStringLiteral("pupil://127.0.0.1:50020")};
const SettingKey WorkbenchSettings::DrumSource{"sources/drum", QStringLiteral("simulated")};
const SettingKey WorkbenchSettings::DrumAddress{"sources/drum_address", QStringLiteral("midi:")};
const SettingKey WorkbenchSettings::DatabasePath{"trial/database", QString()};
const SettingKey WorkbenchSettings::TimeLimitMinutes{"controls/time_limit_min", 10};
const SettingKey WorkbenchSettings::Speed{"controls/speed", 1.0};
const SettingKey WorkbenchSettings::MapColourMode{"views/map_colour_mode", QStringLiteral("value")};
const SettingKey WorkbenchSettings::GridVisible{"views/grid_visible", true};
const SettingKey WorkbenchSettings::Coder{"code/coder", QString()};
const SettingKey WorkbenchSettings::BlindCoding{"code/blind", false};
const SettingKey WorkbenchSettings::CodeLayout{"code/layout", 0};

void WorkbenchSettings::migrate(QSettings& settings) {
  // Version 1 is the first layout of keys; later versions rename keys here.
  if (settings.value(QStringLiteral("settings_version")).toInt() < 1)
    settings.setValue(QStringLiteral("settings_version"), 1);
  // Version 2: a device's source is "simulated" or "real"; a real source's address has its own key.
  if (settings.value(QStringLiteral("settings_version")).toInt() < 2) {
    for (const auto& [source, address] :
         {std::pair{RobotCameraSource, RobotCameraAddress}, std::pair{EyeTrackerSource, EyeTrackerAddress},
          std::pair{DrumSource, DrumAddress}}) {
      const QString old = settings.value(QLatin1String(source.key)).toString();
      if (!old.isEmpty() && old != QLatin1String("simulated") && old != QLatin1String("real")) {
        settings.setValue(QLatin1String(address.key), old);
        settings.setValue(QLatin1String(source.key), QStringLiteral("simulated"));
      }
    }
    settings.setValue(QStringLiteral("settings_version"), 2);
  }
}

QVariant WorkbenchSettings::value(const SettingKey& key) {
  QSettings settings;
  return settings.value(QLatin1String(key.key), key.defaultValue);
}

void WorkbenchSettings::setValue(const SettingKey& key, const QVariant& value) {
  QSettings settings;
  settings.setValue(QLatin1String(key.key), value);
}

}  // namespace eiha::app
