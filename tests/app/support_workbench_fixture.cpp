#include "tests/app/support_workbench_fixture.h"

#include <QCoreApplication>
#include <QSettings>
#include <QTest>

#include "app/workbench/session_browser.h"
#include "sessions/database.h"
#include "sessions/trial_dao.h"

namespace eiha::app::testing {

void WorkbenchTest::SetUp() {
  ASSERT_TRUE(directory_.isValid());
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, directory_.path());
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  QCoreApplication::setOrganizationName(QStringLiteral("eiha-test-%1").arg(QString::fromLatin1(test->name())));
  databasePath_ = directory_.filePath(QStringLiteral("study.sqlite"));
}

bool waitForList(SessionBrowser* browser, int timeout_ms) {
  return QTest::qWaitFor([browser] { return !browser->isLoading(); }, timeout_ms);
}

eiha::sessions::TrialRow WorkbenchTest::trialRow(int64_t id) const {
  eiha::sessions::Database database;
  eiha::sessions::StoreOptions options;
  options.recoverInterrupted = false;
  EXPECT_TRUE(database.open(databasePath_.toStdString(), options).ok());
  return eiha::sessions::TrialDao(database.connection()).get(id);
}

QToolButton* WorkbenchTest::buttonOf(QWidget* parent, QAction* action) {
  for (auto* button : parent->findChildren<QToolButton*>())
    if (button->defaultAction() == action) return button;
  return nullptr;
}

}  // namespace eiha::app::testing
