#pragma once

#include <QLoggingCategory>

/// The logging category of the sessions layer ("eiha.sessions"); modules may declare
/// finer ones below it (for example "eiha.sessions.something").
Q_DECLARE_LOGGING_CATEGORY(lc_sessions)
