#include "devices/logging.h"

Q_LOGGING_CATEGORY(lc_devices, "eiha.devices")
