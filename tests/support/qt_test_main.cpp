// Test main for tests that need Qt: one process-wide QApplication on the
// offscreen platform, so widgets, timers, threads and signals work headless.

#include <gtest/gtest.h>

#include <QApplication>

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication application(argc, argv);
  QApplication::setApplicationName(QStringLiteral("eiha-tests"));
  QApplication::setOrganizationName(QStringLiteral("eiha-tests"));
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
