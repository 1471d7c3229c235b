#pragma once

#include <cstdint>
#include <string>

#include <QString>

namespace eiha::app::testing {

/// Records `steps` 10 Hz steps of a simulated trial (seed `seed`, teacher
/// partner) with rendered robot- and scene-camera video into the study database
/// at `databasePath`, ending it as complete; returns the trial's id.
int64_t recordCodeTrial(const QString& databasePath, int steps, uint64_t seed = 3);

/// The path (absolute) of the trial's recorded video of `kind` (robot_camera, scene_camera).
QString recordedVideoPath(const QString& databasePath, int64_t trialId, const std::string& kind);

}  // namespace eiha::app::testing
