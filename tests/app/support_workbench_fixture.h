#pragma once

#include <gtest/gtest.h>

#include <QAction>
#include <QString>
#include <QTemporaryDir>
#include <QToolButton>
#include <QWidget>

#include "sessions/records.h"

namespace eiha::app {
class SessionBrowser;
}

namespace eiha::app::testing {

/// Waits (event loop running) until the browser's refresh has read its list; false on timeout.
bool waitForList(SessionBrowser* browser, int timeout_ms = 30000);

/// Base fixture of the window tests: a fresh temporary folder per test holding the
/// study database and the settings (INI files under a per-test organisation name),
/// so no test touches the user's files or sees another test's settings.
class WorkbenchTest : public ::testing::Test {
 protected:
  void SetUp() override;

  /// Trial `id` as stored in databasePath_ (read without crash recovery).
  eiha::sessions::TrialRow trialRow(int64_t id) const;
  /// The tool button showing `action` inside `parent`, or nullptr.
  static QToolButton* buttonOf(QWidget* parent, QAction* action);

  QTemporaryDir directory_;
  QString databasePath_;  ///< study.sqlite in directory_
};

}  // namespace eiha::app::testing
