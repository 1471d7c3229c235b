#pragma once

#include <QSettings>
#include <QString>
#include <QVariant>

namespace eiha::app {

/// One persistent setting: its key and its default, declared once in
/// WorkbenchSettings and nowhere else.
struct SettingKey {
  const char* key;
  QVariant defaultValue;
};

/// The workbench's settings, stored with QSettings under the application's
/// organisation and name (tests point QSettings elsewhere with
/// QSettings::setPath and their own organisation name). Every key is declared
/// here with its default. GUI thread only.
class WorkbenchSettings {
 public:
  // Window
  static const SettingKey WindowGeometry;   ///< QByteArray, QMainWindow::saveGeometry
  static const SettingKey WindowState;      ///< QByteArray, QMainWindow::saveState
  static const SettingKey RunLayoutState;   ///< QByteArray, dock layout of the Run mode
  static const SettingKey ExploreSplitter;  ///< QByteArray, splitter state of the Explore mode
  static const SettingKey Mode;             ///< "run", "explore", "code", "results"
  // Trial setup (last choices)
  static const SettingKey Study;
  static const SettingKey Participant;
  static const SettingKey Condition;           ///< a preset name: stm, truncated, none, original-stm, ...
  static const SettingKey Partner;             ///< simulated partner: "teacher" or "naive"
  static const SettingKey RobotProfile;        ///< robot timing: "icub" or "fast"
  static const SettingKey ParametersJson;      ///< edited parameters, JSON text ("" = the condition's preset)
  static const SettingKey Seed;                ///< decimal text of a uint64
  static const SettingKey RobotCameraSource;   ///< "simulated" or "real"
  static const SettingKey RobotCameraAddress;  ///< camera index, video file or stream URL
  static const SettingKey EyeTrackerSource;    ///< "simulated" or "real"
  static const SettingKey EyeTrackerAddress;   ///< "pupil://HOST[:PORT]" or "gaze_positions.csv[,SCENE_VIDEO]"
  static const SettingKey DrumSource;          ///< "simulated" or "real"
  static const SettingKey DrumAddress;         ///< "midi:PORT_NAME", "audio:DEVICE" or "file:PATH"
  static const SettingKey DatabasePath;        ///< "" = app::defaultDatabasePath()
  // Controls
  static const SettingKey TimeLimitMinutes;  ///< trial time limit, minutes (paper: 10)
  static const SettingKey Speed;             ///< simulation speed factor: 1, 2, 5, 10 or 0 (as fast as possible)
  // Views
  static const SettingKey MapColourMode;  ///< "value" or "action"
  static const SettingKey GridVisible;    ///< robot camera 8x8 grid overlay
  // Code mode
  static const SettingKey Coder;        ///< the coder's name ("" = not chosen yet)
  static const SettingKey BlindCoding;  ///< hide other coders and the proposed turns
  static const SettingKey CodeLayout;   ///< videos: 0 side by side, 1 robot camera, 2 scene camera, 3 external

  /// Migrates keys of older versions to the current ones (version 2: a device source is
  /// "simulated" or "real", its address a key of its own).
  static void migrate(QSettings& settings);
  static QVariant value(const SettingKey& key);
  static void setValue(const SettingKey& key, const QVariant& value);
};

}  // namespace eiha::app
