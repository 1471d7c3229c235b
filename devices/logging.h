#pragma once

#include <QLoggingCategory>

/// The logging category of the devices layer ("eiha.devices"); modules may declare
/// finer ones below it (for example "eiha.devices.something").
Q_DECLARE_LOGGING_CATEGORY(lc_devices)
