#include "widgets/logging.h"

Q_LOGGING_CATEGORY(lc_widgets, "eiha.widgets")
