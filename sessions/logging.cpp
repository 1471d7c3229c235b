#include "sessions/logging.h"

Q_LOGGING_CATEGORY(lc_sessions, "eiha.sessions")
