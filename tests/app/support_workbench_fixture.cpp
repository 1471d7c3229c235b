#include "tests/app/support_workbench_fixture.h"

#include <QCoreApplication>
#include <QSettings>

namespace eiha::app::testing {

void WorkbenchTest::SetUp() {
  ASSERT_TRUE(directory_.isValid());
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, directory_.path());
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  QCoreApplication::setOrganizationName(QStringLiteral("eiha-test-%1").arg(QString::fromLatin1(test->name())));
  databasePath_ = directory_.filePath(QStringLiteral("study.sqlite"));
}

QToolButton* WorkbenchTest::buttonOf(QWidget* parent, QAction* action) {
  for (auto* button : parent->findChildren<QToolButton*>())
    if (button->defaultAction() == action) return button;
  return nullptr;
}

}  // namespace eiha::app::testing
