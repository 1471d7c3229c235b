#pragma once

#include <QLoggingCategory>

/// The logging category of the widgets layer ("eiha.widgets"); modules may declare
/// finer ones below it (for example "eiha.widgets.something").
Q_DECLARE_LOGGING_CATEGORY(lc_widgets)
