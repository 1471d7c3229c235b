#pragma once

#include <gtest/gtest.h>

#include <QAction>
#include <QString>
#include <QTemporaryDir>
#include <QToolButton>
#include <QWidget>

namespace eiha::app::testing {

/// Base fixture of the window tests: a fresh temporary folder per test holding the
/// study database and the settings (INI files under a per-test organisation name),
/// so no test touches the user's files or sees another test's settings.
class WorkbenchTest : public ::testing::Test {
 protected:
  void SetUp() override;

  /// The tool button showing `action` inside `parent`, or nullptr.
  static QToolButton* buttonOf(QWidget* parent, QAction* action);

  QTemporaryDir directory_;
  QString databasePath_;  ///< study.sqlite in directory_
};

}  // namespace eiha::app::testing
