// Offscreen tests of the live trial views: each is fed plain data and its
// rendering is checked at positions worked out by hand from the layout rules
// documented in the headers.

#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QImage>
#include <QLabel>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>

#include "tests/widgets/support_painted_region.h"
#include "widgets/action_palette.h"
#include "widgets/action_timeline.h"
#include "widgets/device_status_strip.h"
#include "widgets/drum_strip.h"
#include "widgets/robot_camera_view.h"
#include "widgets/robot_pose_view.h"
#include "widgets/scene_view.h"
#include "widgets/scores_plot.h"

namespace {

using namespace eiha::widgets;
using eiha::testing::PaintedRegion;

// True when two colours differ by at most `tolerance` per channel.
bool near(QColor a, QColor b, int tolerance = 40) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

QImage render(QWidget& widget) { return widget.grab().toImage(); }

/// A black 320 x 240 image in a 640 x 480 view (scale 2, no letterbox).
void showBlackImage(RobotCameraView& view) {
  view.resize(640, 480);
  QImage black(320, 240, QImage::Format_RGB32);
  black.fill(Qt::black);
  view.setImage(black);
}

TEST(RobotCameraView, FaceBoxAndGridOverlayLandOnTheImage) {
  RobotCameraView view;
  showBlackImage(view);
  view.setGridVisible(true);
  // A 320x240 image in a 640x480 widget: scale 2, no letterbox.
  const QTransform t = view.imageToWidget();
  EXPECT_DOUBLE_EQ(t.m11(), 2.0);
  EXPECT_DOUBLE_EQ(t.dx(), 0.0);
  view.setFaceBox(QRectF(100, 50, 80, 80));  // widget box (200, 100) - (360, 260)
  QImage shot = render(view);
  EXPECT_TRUE(near(shot.pixelColor(200, 180), QColor(0x3c, 0xe0, 0x5a)))
      << shot.pixelColor(200, 180).name().toStdString();
  // Grid line at x = 640 / 8 = 80 is drawn in translucent white over black.
  EXPECT_GT(qGray(shot.pixel(80, 200)), 40);
  EXPECT_EQ(qGray(shot.pixel(100, 200)), 0);

  QSignalSpy toggled(&view, &RobotCameraView::gridVisibleChanged);
  QTest::mouseClick(view.gridToggle(), Qt::LeftButton);
  ASSERT_EQ(toggled.count(), 1);
  EXPECT_FALSE(toggled.first().first().toBool());
  EXPECT_FALSE(view.gridVisible());
  shot = render(view);
  EXPECT_EQ(qGray(shot.pixel(80, 200)), 0);
}

TEST(RobotCameraView, GridInsetShowsTheCellIntensities) {
  RobotCameraView view;
  showBlackImage(view);
  std::vector<double> cells(64, 0.0);
  cells[63] = 255.0;  // bottom-right cell white
  view.setGridCells(cells);
  ASSERT_EQ(view.gridCells().size(), 64u);
  // Inset: cell = clamp(640 / 40, 4, 10) = 10 px, origin (6, 480 - 80 - 6 = 394);
  // cell 63 (row 7, column 7) spans x 76..86, y 464..474.
  const QImage shot = render(view);
  EXPECT_EQ(qGray(shot.pixel(81, 469)), 255);
  EXPECT_EQ(qGray(shot.pixel(71, 469)), 0);
  view.setGridCells({1.0, 2.0});  // wrong size: cleared
  EXPECT_TRUE(view.gridCells().empty());
}

TEST(RobotCameraView, EveryNewImageIsShownAndAnOverlayChangeKeepsIt) {
  RobotCameraView view;
  view.resize(640, 480);
  view.setGridVisible(false);
  QImage image(320, 240, QImage::Format_RGB32);
  image.fill(Qt::black);
  view.setImage(image);
  EXPECT_EQ(render(view).pixelColor(300, 200), QColor(Qt::black));
  image.fill(QColor(10, 200, 30));  // the same object, new pixels
  view.setImage(image);
  EXPECT_EQ(render(view).pixelColor(300, 200), QColor(10, 200, 30));
  QImage white(320, 240, QImage::Format_RGB32);
  white.fill(Qt::white);
  view.setImage(white);
  EXPECT_EQ(render(view).pixelColor(300, 200), QColor(Qt::white));
  view.setGridCells(std::vector<double>(64, 0.0));  // an overlay change only
  view.setGridVisible(true);
  // (300, 200) is between the grid lines (every 80 px) and away from the inset.
  EXPECT_EQ(render(view).pixelColor(300, 200), QColor(Qt::white));
}

TEST(RobotCameraView, NewCellsRepaintOnlyTheInset) {
  RobotCameraView view;
  showBlackImage(view);
  view.setGridCells(std::vector<double>(64, 0.0));
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  QCoreApplication::processEvents();
  PaintedRegion painted;
  view.installEventFilter(&painted);
  std::vector<double> cells(64, 0.0);
  cells[63] = 255.0;
  view.setGridCells(cells);
  QCoreApplication::processEvents();
  view.removeEventFilter(&painted);
  // The inset spans x 6..86, y 394..474 (GridInsetShowsTheCellIntensities); 2 px of margin.
  EXPECT_TRUE(painted.region.contains(QPoint(81, 469)));
  EXPECT_FALSE(painted.region.contains(QPoint(300, 200)));
  EXPECT_LE(painted.region.boundingRect().width(), 84);
  EXPECT_LE(painted.region.boundingRect().height(), 84);
  EXPECT_EQ(qGray(render(view).pixel(81, 469)), 255);
}

TEST(SceneView, AttentionHighlightsTheRobotFace) {
  SceneView view;
  view.resize(640, 480);
  QImage grey(640, 480, QImage::Format_RGB32);
  grey.fill(QColor(100, 100, 100));
  view.setImage(grey);
  view.setRobotFaceBox(QRectF(300, 200, 100, 100));
  view.setGazePoint(QPointF(350, 250));
  view.setAttention(false);
  QImage shot = render(view);
  EXPECT_EQ(shot.pixelColor(320, 280), QColor(100, 100, 100));  // inside the box, away from the gaze mark
  view.setAttention(true);
  shot = render(view);
  const QColor tinted = shot.pixelColor(320, 280);
  EXPECT_GT(tinted.green(), 120);  // green wash (alpha 60 of #3ce05a over grey)
  EXPECT_LT(tinted.red(), 100);
  EXPECT_TRUE(view.attention());
  ASSERT_TRUE(view.gazePoint().has_value());
  // The gaze ring (radius 9 px) passes through (359, 250).
  EXPECT_TRUE(near(shot.pixelColor(359, 250), QColor(0x3c, 0xe0, 0x5a), 70));
}

TEST(DrumStrip, BeatsAndHitsOnTheirLanes) {
  DrumStrip strip;
  strip.resize(462, 100);
  strip.setTimeWindow(0.0, 10.0);
  strip.addHumanBeat(5.0, 1.0);
  strip.addRobotHit(2.5);
  strip.addRobotHit(20.0);  // outside the window
  EXPECT_EQ(strip.humanBeatCount(), 1u);
  EXPECT_EQ(strip.robotHitCount(), 2u);
  // Plot x from 56 to 456 (400 px for 10 s); lanes 2..42 (human) and 42..82 (robot).
  const QImage shot = render(strip);
  EXPECT_TRUE(near(shot.pixelColor(256, 30), QColor(0x1f, 0x77, 0xb4)))
      << shot.pixelColor(256, 30).name().toStdString();
  EXPECT_TRUE(near(shot.pixelColor(156, 60), ActionPalette::actionColour(9)));
  EXPECT_FALSE(near(shot.pixelColor(156, 30), QColor(0x1f, 0x77, 0xb4)));
}

TEST(ScoresPlot, HoldsEverySampleWithUnitsAndLegend) {
  ScoresPlot plot;
  plot.resize(600, 300);
  for (int i = 0; i < 100; ++i) plot.addSample(i * 0.1, i % 2, 0.5, -0.5, 1.0 + 0.01 * i);
  EXPECT_EQ(plot.sampleCount(), 100);
  EXPECT_DOUBLE_EQ(plot.rewardGraph()->data()->at(99)->value, 1.99);
  EXPECT_DOUBLE_EQ(plot.drumGraph()->data()->at(10)->value, -0.5);
  EXPECT_DOUBLE_EQ(plot.attentionGraph()->data()->at(3)->value, 1.0);
  EXPECT_EQ(plot.plot()->legend->itemCount(), 4);
  EXPECT_TRUE(plot.plot()->xAxis->label().contains(QStringLiteral("(s)")));
  EXPECT_TRUE(plot.hideGraph()->name().contains(QStringLiteral("0..1")));
  // The y range follows the largest reward (1.99 + 0.15 headroom).
  EXPECT_NEAR(plot.plot()->yAxis->range().upper, 2.14, 1e-9);
  plot.setTimeWindow(5.0, 15.0);
  EXPECT_DOUBLE_EQ(plot.plot()->xAxis->range().lower, 5.0);
  plot.clear();
  EXPECT_EQ(plot.sampleCount(), 0);
}

TEST(ActionTimeline, BlocksTurnsAndMarkers) {
  ActionTimeline timeline;
  timeline.resize(462, 100);
  timeline.setTimeWindow(0.0, 10.0);
  timeline.startAction(0.0, 0, QStringLiteral("home"));
  timeline.startAction(2.0, 1, QStringLiteral("hide-face"));
  timeline.endAction(3.5);
  timeline.startAction(4.0, 9, QStringLiteral("drum-hit"));
  timeline.setNow(6.0);
  timeline.addTurn({2.0, 5.0, 0, QStringLiteral("robot -> human")});
  timeline.addLearnedMarker({8.0, 1, QStringLiteral("drumming learned")});
  ASSERT_EQ(timeline.blocks().size(), 3u);
  EXPECT_DOUBLE_EQ(*timeline.blocks()[0].end_s, 2.0);  // closed by the next start
  EXPECT_DOUBLE_EQ(*timeline.blocks()[1].end_s, 3.5);
  EXPECT_FALSE(timeline.blocks()[2].end_s.has_value());
  ASSERT_NE(timeline.blockAt(2.5), nullptr);
  EXPECT_EQ(timeline.blockAt(2.5)->name, QStringLiteral("hide-face"));
  EXPECT_EQ(timeline.blockAt(3.8), nullptr);  // gap between 3.5 and 4.0
  ASSERT_NE(timeline.blockAt(5.5), nullptr);  // open block runs to now (6 s)
  EXPECT_EQ(timeline.blockAt(6.5), nullptr);
  // Plot x 56..456 (40 px/s), height 100 - 16 - 4 = 80 px: action lane 2..51.6, turn lane below.
  const QImage shot = render(timeline);
  EXPECT_TRUE(near(shot.pixelColor(56 + 40 * 1, 10), ActionPalette::actionColour(0), 10));
  EXPECT_TRUE(near(shot.pixelColor(56 + 100, 10), ActionPalette::actionColour(1), 10));
  EXPECT_TRUE(near(shot.pixelColor(56 + 200, 10), ActionPalette::actionColour(9), 10));
  // Learned marker line at 8 s (x = 376) on the turn lane.
  EXPECT_TRUE(near(shot.pixelColor(376, 70), ActionPalette::behaviourColour(1).darker(130), 20));
}

TEST(ScoresPlot, MovingTheCursorRedrawsOnlyItsLayer) {
  ScoresPlot plot;
  plot.resize(600, 300);
  for (int i = 0; i <= 100; ++i) plot.addSample(i * 0.1, 0, 0.5, 0.0, 1.0);
  plot.setTimeWindow(0.0, 10.0);
  QCoreApplication::processEvents();  // the queued replot
  QSignalSpy replots(plot.plot(), &QCustomPlot::beforeReplot);
  plot.setCursor(2.0);
  plot.setCursor(7.0);
  QCoreApplication::processEvents();
  EXPECT_EQ(replots.count(), 0);
  ASSERT_TRUE(plot.cursor().has_value());
  EXPECT_DOUBLE_EQ(*plot.cursor(), 7.0);
  const QImage shot = plot.grab().toImage();
  const auto x = [&](double t_s) { return static_cast<int>(std::lround(plot.plot()->xAxis->coordToPixel(t_s))); };
  const auto y = [&](double value) { return static_cast<int>(std::lround(plot.plot()->yAxis->coordToPixel(value))); };
  // A colour within 2 px of (px, py) along x (vertical lines) or y (horizontal lines), antialiasing aside.
  const auto around = [](const QImage& image, int px, int py, bool alongX, const QColor& colour) {
    for (int d = -2; d <= 2; ++d)
      if (near(image.pixelColor(alongX ? px + d : px, alongX ? py : py + d), colour, 30)) return true;
    return false;
  };
  const QColor red(0xe0, 0x30, 0x30);
  EXPECT_TRUE(around(shot, x(7.0), y(0.75), true, red));
  EXPECT_FALSE(around(shot, x(2.0), y(0.75), true, red));
  // The graphs are still there: the hide score at 0.5.
  EXPECT_TRUE(around(shot, x(8.5), y(0.5), false, ActionPalette::behaviourColour(0)));
  plot.setCursor(std::nullopt);
  EXPECT_FALSE(around(plot.grab().toImage(), x(7.0), y(0.75), true, red));
}

TEST(ActionTimeline, MovingTheCursorRepaintsOnlyTheStripsUnderIt) {
  ActionTimeline timeline;
  timeline.resize(462, 100);
  timeline.setTimeWindow(0.0, 10.0);
  timeline.setBlocks({{0.0, 10.0, 0, QStringLiteral("home")}});
  timeline.setCursor(2.0);
  timeline.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&timeline));
  QCoreApplication::processEvents();
  PaintedRegion painted;
  timeline.installEventFilter(&painted);
  timeline.setCursor(5.0);
  QCoreApplication::processEvents();
  timeline.removeEventFilter(&painted);
  // Plot x 56..456 (40 px/s): the cursor leaves x = 136 and reaches x = 256.
  EXPECT_TRUE(painted.region.contains(QPoint(136, 30)));
  EXPECT_TRUE(painted.region.contains(QPoint(256, 30)));
  EXPECT_FALSE(painted.region.contains(QPoint(200, 30)));
  EXPECT_LE(painted.region.boundingRect().width(), 256 - 136 + 8);
  const QColor red(0xe0, 0x30, 0x30);
  QImage shot = render(timeline);
  EXPECT_TRUE(near(shot.pixelColor(256, 30), red, 10)) << shot.pixelColor(256, 30).name().toStdString();
  EXPECT_TRUE(near(shot.pixelColor(136, 30), ActionPalette::actionColour(0), 10));
  // New blocks are drawn (the cached image is redrawn), the cursor stays.
  timeline.setBlocks({{0.0, 10.0, 9, QStringLiteral("drum-hit")}});
  shot = render(timeline);
  EXPECT_TRUE(near(shot.pixelColor(136, 30), ActionPalette::actionColour(9), 10));
  EXPECT_TRUE(near(shot.pixelColor(256, 30), red, 10));
}

TEST(RobotPoseView, HandsFollowTheArmJoints) {
  RobotPoseView pose;
  pose.resize(280, 328);  // scale = min(280 / 7, 300 / 7.5) = 40 px; shoulders at y = 28 + 3.3 * 40 = 160
  std::vector<double> joints(38, 0.0);
  pose.setJointAngles(joints);
  // Arms hanging straight: hand below the shoulder, 1.25 + 1.15 = 2.4 units = 96 px.
  EXPECT_NEAR(pose.handPosition(0).x(), 140 + 40, 1e-9);  // robot's left hand on the viewer's right
  EXPECT_NEAR(pose.handPosition(0).y(), 160 + 96, 1e-9);
  EXPECT_NEAR(pose.handPosition(1).x(), 140 - 40, 1e-9);
  // Right arm abducted 90 degrees (shoulder roll = right_arm_1 = joint 23): hand level with the shoulder, 96 px out.
  joints[23] = 90.0;
  // Left arm raised forward (shoulder pitch -90 = joint 6): points at the viewer, hand drawn at the shoulder.
  joints[6] = -90.0;
  pose.setJointAngles(joints);
  EXPECT_NEAR(pose.handPosition(1).x(), 100 - 96, 1e-9);
  EXPECT_NEAR(pose.handPosition(1).y(), 160, 1e-9);
  EXPECT_NEAR(pose.handPosition(0).x(), 180, 1e-9);
  EXPECT_NEAR(pose.handPosition(0).y(), 160, 1e-9);
  // Forearm flexed 90 degrees on the raised arm: it then points up, 1.15 * 40 = 46 px above the shoulder.
  joints[9] = 90.0;  // left elbow
  pose.setJointAngles(joints);
  EXPECT_NEAR(pose.handPosition(0).y(), 160 - 46, 1e-9);
  pose.setJointAngles({1.0, 2.0});  // wrong size: ignored
  EXPECT_EQ(pose.jointAngles().size(), 38u);
  pose.setActionName(QStringLiteral("hide-face"));
  EXPECT_EQ(pose.actionName(), QStringLiteral("hide-face"));
  EXPECT_FALSE(render(pose).isNull());
}

TEST(DeviceStatusStrip, ShowsDevicesRateAndCount) {
  DeviceStatusStrip strip;
  strip.setDeviceState(QStringLiteral("simulation"), QStringLiteral("live"));
  strip.setDeviceState(QStringLiteral("camera"), QStringLiteral("lost"));
  strip.setDeviceState(QStringLiteral("camera"), QStringLiteral("reconnecting"));
  EXPECT_EQ(strip.deviceText(QStringLiteral("camera")), QStringLiteral("camera: reconnecting"));
  EXPECT_EQ(strip.deviceText(QStringLiteral("simulation")), QStringLiteral("simulation: live"));
  strip.setStepRate(99.5);
  EXPECT_EQ(strip.stepRateText(), QStringLiteral("engine 99.5 steps/s"));
  strip.setExperienceCount(1234);
  EXPECT_EQ(strip.experienceCountText(), QStringLiteral("1234 experiences"));
  strip.clearDevices();
  EXPECT_TRUE(strip.deviceText(QStringLiteral("camera")).isEmpty());
}

}  // namespace
