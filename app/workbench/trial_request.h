#pragma once

#include <string>

#include <QMetaType>
#include <QString>

#include "app/runtime/device_sources.h"
#include "app/runtime/trial_observer.h"
#include "core/engine_parameters.h"
#include "devices/partner_model.h"

namespace eiha::app {

/// Everything needed to start a trial in the window: produced by the setup
/// panel (TrialSetupPanel::request), run by the LiveTrialWorker. Plain data.
struct TrialRequest {
  TrialInfo info;                           ///< study, participant, condition, parameters, seed, sources
  eiha::core::EngineParameters parameters;  ///< validated
  QString databasePath;                     ///< study database the trial is recorded to
  QString robotCameraSource, eyeTrackerSource, drumSource;  ///< "simulated" or the real source's address
  /// The simulated partner (TrialRunnerConfig::partner.profile).
  eiha::devices::PartnerProfile partner = eiha::devices::PartnerProfile::Teacher;
  /// The robot's timing profile, "icub" or "fast" (TrialRunnerConfig::robotProfile).
  std::string robotProfile = "icub";
  /// The real devices to build (DeviceSources); absent ones stay simulated.
  DeviceSourceSpec devices;
  bool usesRealSources() const { return devices.any(); }
};

}  // namespace eiha::app

Q_DECLARE_METATYPE(eiha::app::TrialRequest)
