// The experience map and the experience table, offscreen.

#include <gtest/gtest.h>

#include <cstdlib>

#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTest>

#include "tests/widgets/support_painted_region.h"
#include "widgets/action_palette.h"
#include "widgets/experience_map_view.h"
#include "widgets/experience_table_model.h"

namespace {

using namespace eiha::widgets;

bool near(QColor a, QColor b, int tolerance = 12) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

MapPoint point(int64_t id, double x, double y, double value, int dominant, uint32_t count) {
  MapPoint p;
  p.id = id;
  p.x = x;
  p.y = y;
  p.value = value;
  p.dominantAction = dominant;
  if (dominant >= 0) p.actionCounts[static_cast<size_t>(dominant)] = count;
  p.mass = count;
  return p;
}

QStringList actionNames() {
  return {"home",          "hide-face",      "no-op",         "right-arm-up", "left-arm-up", "right-arm-down",
          "left-arm-down", "right-arm-wave", "left-arm-wave", "drum-hit",     "start-drum"};
}

TEST(ExperienceMapView, PointsAreDrawnAndFoundWhereTheyAre) {
  ExperienceMapView map;
  map.resize(400, 400);
  map.setActionNames(actionNames());
  map.setValueRange(0.0, 2.0);
  map.setPoints({point(1, 0, 0, 0.0, 0, 1), point(2, 1, 0, 2.0, 1, 1), point(3, 0, 1, 1.0, 9, 1)});
  ASSERT_EQ(map.pointCount(), 3u);
  // Square plot 384 px; data box side 1 * 1.16 centred on (0.5, 0.5): point (0,0) at
  // x = 8 + 0.08 / 1.16 * 384 = 34.48, y = 392 - 34.48 = 357.52.
  const QPointF origin = map.widgetPosition(*map.find(1));
  EXPECT_NEAR(origin.x(), 8 + 0.08 / 1.16 * 384, 1e-6);
  EXPECT_NEAR(origin.y(), 392 - 0.08 / 1.16 * 384, 1e-6);
  EXPECT_EQ(map.pointAt(origin), std::optional<int64_t>(1));
  EXPECT_EQ(map.pointAt(map.widgetPosition(*map.find(3)) + QPointF(3, 0)), std::optional<int64_t>(3));
  EXPECT_FALSE(map.pointAt(QPointF(200, 200)).has_value());

  // Colour by value, quantised to 32 steps: point 2 (value 2 = top of the scale) is
  // drawn in the colour of the last step's centre, 31.5 / 32 of the range.
  QImage shot = map.grab().toImage();
  const QPoint p2 = map.widgetPosition(*map.find(2)).toPoint();
  EXPECT_TRUE(near(shot.pixelColor(p2), ActionPalette::valueColour(31.5 / 32 * 2, 0, 2), 3))
      << shot.pixelColor(p2).name().toStdString();
  // Colour by dominant action: hide-face red.
  QSignalSpy modeChanged(&map, &ExperienceMapView::colourModeChanged);
  map.setColourMode(ExperienceMapView::ColourMode::DominantAction);
  EXPECT_EQ(modeChanged.count(), 1);
  shot = map.grab().toImage();
  EXPECT_TRUE(near(shot.pixelColor(p2), ActionPalette::actionColour(1))) << shot.pixelColor(p2).name().toStdString();
}

TEST(ExperienceMapView, TooltipNamesIdValueMassAndActions) {
  ExperienceMapView map;
  map.setActionNames(actionNames());
  MapPoint p = point(7, 0, 0, 0.5, 1, 2);
  p.actionCounts[0] = 1;
  p.mass = 3;
  map.setPoints({p});
  const QString text = map.tooltipText(7);
  EXPECT_TRUE(text.contains(QStringLiteral("experience 7"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("value 0.500")));
  EXPECT_TRUE(text.contains(QStringLiteral("mass 3")));
  EXPECT_TRUE(text.contains(QStringLiteral("hide-face: 2")));
  EXPECT_TRUE(text.contains(QStringLiteral("home: 1")));
  EXPECT_FALSE(text.contains(QStringLiteral("drum-hit")));
  EXPECT_TRUE(map.tooltipText(99).isEmpty());
}

TEST(ExperienceMapView, NewValuesShowWhetherOrNotTheirColourStepChanges) {
  ExperienceMapView map;
  map.resize(400, 400);
  map.setActionNames(actionNames());
  map.setValueRange(0.0, 2.0);
  map.setPoints({point(1, 0, 0, 0.0, 0, 1), point(2, 1, 0, 2.0, 1, 1)});
  const QPoint p1 = map.widgetPosition(*map.find(1)).toPoint();
  QImage shot = map.grab().toImage();
  // Value 0: the first of 32 steps, drawn in the colour of its centre (0.5 / 32 of the range).
  EXPECT_TRUE(near(shot.pixelColor(p1), ActionPalette::valueColour(0.5 / 32 * 2, 0, 2), 3));
  // Value 0.03 stays in step 0 (0.03 / 2 * 32 = 0.48): drawn alike, but the point holds the new value.
  map.setPoints({point(1, 0, 0, 0.03, 0, 1), point(2, 1, 0, 2.0, 1, 1)});
  EXPECT_DOUBLE_EQ(map.find(1)->value, 0.03);
  EXPECT_TRUE(map.tooltipText(1).contains(QStringLiteral("value 0.030"))) << map.tooltipText(1).toStdString();
  shot = map.grab().toImage();
  EXPECT_TRUE(near(shot.pixelColor(p1), ActionPalette::valueColour(0.5 / 32 * 2, 0, 2), 3));
  // Value 1.0: step 16, centre 16.5 / 32 of the range.
  map.setPoints({point(1, 0, 0, 1.0, 0, 1), point(2, 1, 0, 2.0, 1, 1)});
  shot = map.grab().toImage();
  EXPECT_TRUE(near(shot.pixelColor(p1), ActionPalette::valueColour(16.5 / 32 * 2, 0, 2), 3))
      << shot.pixelColor(p1).name().toStdString();
  // Mass 1 -> 12: the dot grows from 4 to 8 px across, so 3 px right of its centre turns coloured.
  const QColor background = shot.pixelColor(p1 + QPoint(3, 0));
  map.setPoints({point(1, 0, 0, 1.0, 0, 12), point(2, 1, 0, 2.0, 1, 1)});
  shot = map.grab().toImage();
  EXPECT_NE(shot.pixelColor(p1 + QPoint(3, 0)), background);
  EXPECT_TRUE(near(shot.pixelColor(p1 + QPoint(3, 0)), ActionPalette::valueColour(16.5 / 32 * 2, 0, 2), 40));
}

TEST(ExperienceMapView, ANewCurrentExperienceRepaintsOnlyAroundTheMarks) {
  ExperienceMapView map;
  map.resize(400, 400);
  map.setPoints({point(1, 0, 0, 0.0, 0, 1), point(2, 1, 0, 2.0, 1, 1), point(3, 0, 1, 1.0, 9, 1)});
  map.setCurrent(1);
  map.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&map));
  QCoreApplication::processEvents();
  eiha::testing::PaintedRegion painted;
  map.installEventFilter(&painted);
  map.setCurrent(2);
  map.setPoints({point(1, 0, 0, 0.0, 0, 1), point(2, 1, 0, 2.0, 1, 1), point(3, 0, 1, 1.0, 9, 1)});  // alike: nothing
  QCoreApplication::processEvents();
  map.removeEventFilter(&painted);
  // Points 1 and 2 lie on one row (y 357.5, x 34.5 and 365.5, see PointsAreDrawnAndFoundWhereTheyAre):
  // 12 px around each mark, nothing near point 3 (x 34.5, y 26.5).
  const QPoint p1 = map.widgetPosition(*map.find(1)).toPoint(), p2 = map.widgetPosition(*map.find(2)).toPoint();
  EXPECT_TRUE(painted.region.contains(p1));
  EXPECT_TRUE(painted.region.contains(p2));
  EXPECT_FALSE(painted.region.contains(map.widgetPosition(*map.find(3)).toPoint()));
  EXPECT_LE(painted.region.boundingRect().height(), 26);
  EXPECT_EQ(map.current(), std::optional<int64_t>(2));
}

TEST(ExperienceMapView, PointsDoNotJumpWhenOneIsAddedInside) {
  ExperienceMapView map;
  map.resize(400, 400);
  map.setPoints({point(1, 0, 0, 0, 0, 1), point(2, 4, 0, 0, 0, 1), point(3, 0, 4, 0, 0, 1)});
  const QPointF before = map.widgetPosition(*map.find(2));
  map.setPoints({point(1, 0, 0, 0, 0, 1), point(2, 4, 0, 0, 0, 1), point(3, 0, 4, 0, 0, 1), point(4, 2, 2, 0, 0, 1)});
  EXPECT_EQ(map.widgetPosition(*map.find(2)), before);
  // A point far outside grows the view; the map then fits all of them.
  map.setPoints({point(1, 0, 0, 0, 0, 1), point(2, 40, 0, 0, 0, 1)});
  const QPointF far = map.widgetPosition(*map.find(2));
  EXPECT_GE(far.x(), 0);
  EXPECT_LE(far.x(), 400);
}

TEST(ExperienceMapView, ClickReportsTheExperience) {
  ExperienceMapView map;
  map.resize(300, 300);
  map.setPoints({point(5, 0, 0, 1, 0, 1), point(6, 1, 1, 1, 0, 1)});
  map.setCurrent(6);
  map.setNeighbours({5});
  map.setSelected(5);
  QSignalSpy clicked(&map, &ExperienceMapView::experienceClicked);
  QTest::mouseClick(&map, Qt::LeftButton, {}, map.widgetPosition(*map.find(5)).toPoint());
  ASSERT_EQ(clicked.count(), 1);
  EXPECT_EQ(clicked.first().first().value<int64_t>(), 5);
  EXPECT_EQ(map.current(), std::optional<int64_t>(6));
  // The current experience's white ring (radius 9) passes 9 px right of it.
  const QImage shot = map.grab().toImage();
  const QPoint ring = (map.widgetPosition(*map.find(6)) + QPointF(9, 0)).toPoint();
  EXPECT_GT(qGray(shot.pixel(ring)), 200);
}

// 100 000 experiences exceed the budget of 20 000 dots: every 5th (100 000 / 20 000) is
// drawn, i.e. indices 0, 5, 10, ...; the corner says so; hover finds drawn points only.
TEST(ExperienceMapView, BeyondThePointBudgetAnEvenSampleIsDrawn) {
  ExperienceMapView map;
  map.resize(400, 400);
  std::vector<MapPoint> points;
  for (int64_t i = 0; i < 100000; ++i) points.push_back(point(i + 1, static_cast<double>(i % 1000), 0.0, 1.0, 0, 1));
  points[1].x = 0.0;      // index 1 (not drawn), alone in the top-left corner
  points[1].y = 1000.0;
  points[5].x = 1000.0;   // index 5 (drawn), alone in the top-right corner
  points[5].y = 1000.0;
  map.setPoints(points);
  EXPECT_EQ(map.sampleStride(), 5u);
  EXPECT_EQ(map.drawnPointCount(), 20000u);
  const QImage shot = map.grab().toImage();
  const QPointF undrawn = map.widgetPosition(*map.find(2)), drawn = map.widgetPosition(*map.find(6));
  EXPECT_EQ(shot.pixelColor(undrawn.toPoint()), map.palette().color(QPalette::Base));
  EXPECT_NE(shot.pixelColor(drawn.toPoint()), map.palette().color(QPalette::Base));
  EXPECT_FALSE(map.pointAt(undrawn).has_value());
  EXPECT_EQ(map.pointAt(drawn), std::optional<int64_t>(6));

  // 50 001 points: stride ceil(50 001 / 20 000) = 3, drawn ceil(50 001 / 3) = 16 667.
  points.resize(50001);
  map.setPoints(points);
  EXPECT_EQ(map.sampleStride(), 3u);
  EXPECT_EQ(map.drawnPointCount(), 16667u);
  // Within the budget everything is drawn.
  points.resize(20000);
  map.setPoints(points);
  EXPECT_EQ(map.sampleStride(), 1u);
  EXPECT_EQ(map.drawnPointCount(), 20000u);
  if (const char* dir = std::getenv("EIHA_SCREENSHOT_DIR")) {
    for (auto& p : points) p.y = static_cast<double>((p.id * 7919) % 1000);
    points.resize(100000, points.back());
    for (int64_t i = 20000; i < 100000; ++i) {
      points[static_cast<size_t>(i)].id = i + 1;
      points[static_cast<size_t>(i)].x = static_cast<double>(i % 1000);
      points[static_cast<size_t>(i)].y = static_cast<double>((i * 7919) % 1000);
      points[static_cast<size_t>(i)].value = static_cast<double>(i % 200) / 100.0;
    }
    map.setPoints(points);
    map.grab().save(QString::fromUtf8(dir) + "/experience_map_100k.png");
  }
}

TEST(ExperienceTableModel, SortsNumericallyThroughAProxy) {
  ExperienceTableModel model;
  model.setRows({{1, 0.5, 10, 3.0, "home"}, {2, 1.5, 2, 1.0, "hide-face"}, {10, -0.1, 100, 2.0, ""}});
  QSortFilterProxyModel proxy;
  proxy.setSourceModel(&model);
  proxy.setSortRole(ExperienceTableModel::kSortRole);
  proxy.sort(ExperienceTableModel::ValueColumn, Qt::DescendingOrder);
  EXPECT_EQ(proxy.data(proxy.index(0, 0), ExperienceTableModel::kIdRole).toLongLong(), 2);
  EXPECT_EQ(proxy.data(proxy.index(2, 0), ExperienceTableModel::kIdRole).toLongLong(), 10);
  proxy.sort(ExperienceTableModel::MassColumn, Qt::AscendingOrder);  // 2 < 10 < 100 numerically, not as text
  EXPECT_EQ(proxy.data(proxy.index(0, 0), ExperienceTableModel::kIdRole).toLongLong(), 2);
  EXPECT_EQ(proxy.data(proxy.index(1, 0), ExperienceTableModel::kIdRole).toLongLong(), 1);
  proxy.sort(ExperienceTableModel::AgeColumn, Qt::AscendingOrder);
  EXPECT_EQ(proxy.data(proxy.index(0, 0), ExperienceTableModel::kIdRole).toLongLong(), 2);
  EXPECT_EQ(model.data(model.index(2, ExperienceTableModel::DominantActionColumn), Qt::DisplayRole).toString(),
            QStringLiteral("(none)"));
  EXPECT_EQ(model.rowOf(10), std::optional<int>(2));
  EXPECT_EQ(model.headerData(ExperienceTableModel::AgeColumn, Qt::Horizontal, Qt::DisplayRole).toString(),
            QStringLiteral("age (s)"));
}

}  // namespace
