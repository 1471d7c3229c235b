// The coding timeline: time formatting, snapping to frame times, zoom with the
// wheel, the playhead paging into view, a click asking for the playhead, and an
// edge dragged with the mouse snapping to a frame time.

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include "widgets/coding_timeline.h"

using eiha::widgets::CodingTimeline;
using eiha::widgets::formatTime_ms;

namespace {

/// A 800 x 200 timeline of a 60 s trial showing 0..4 s, with one editable
/// track holding a block [1000, 2000] ms and snap times every 40 ms.
class CodingTimelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    timeline_.resize(800, 200);
    timeline_.setDuration(60'000);
    timeline_.setVisibleRange(0, 4000);
    std::vector<int64_t> frames;
    for (int64_t t = 0; t <= 60'000; t += 40) frames.push_back(t);
    timeline_.setSnapTimes(frames);
    CodingTimeline::Track actions{"actions", "robot actions", {{1, 0, 3000, "hide-face", Qt::red}}, {}, false};
    CodingTimeline::Track coder{"coder:alice", "alice", {{7, 1000, 2000, "robot peek-a-boo turn", Qt::blue}}, {}, true};
    timeline_.setTracks({actions, coder});
    timeline_.show();
  }
  CodingTimeline timeline_;
};

}  // namespace

TEST(CodingTimelineFormat, MinutesSecondsMilliseconds) {
  EXPECT_EQ(formatTime_ms(0), "00:00.000");
  EXPECT_EQ(formatTime_ms(61'234), "01:01.234");
  EXPECT_EQ(formatTime_ms(600'000), "10:00.000");
  EXPECT_EQ(formatTime_ms(-1'500), "-00:01.500");
}

TEST_F(CodingTimelineTest, SnapsToTheNearestFrameTime) {
  EXPECT_EQ(timeline_.snap(59), 40);  // 19 ms from 40, 21 ms from 80
  EXPECT_EQ(timeline_.snap(61), 80);
  EXPECT_EQ(timeline_.snap(60), 40);  // a tie goes to the earlier frame
  EXPECT_EQ(timeline_.snap(-5), 0);
  EXPECT_EQ(timeline_.snap(70'000), 60'000);
}

TEST_F(CodingTimelineTest, TheFirstEditableTrackIsSelected) { EXPECT_EQ(timeline_.selectedTrack(), "coder:alice"); }

TEST_F(CodingTimelineTest, WheelZoomsAroundTheMouse) {
  const int64_t around = 2000;
  const QPointF pos(timeline_.xOf(around), timeline_.trackCentreY("actions"));
  QWheelEvent wheel(pos, timeline_.mapToGlobal(pos), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QCoreApplication::sendEvent(&timeline_, &wheel);
  // One notch zooms in by 1.25: 4000 ms become 3200 ms, the time under the mouse stays put.
  EXPECT_EQ(timeline_.visibleEnd() - timeline_.visibleStart(), 3200);
  EXPECT_NEAR(timeline_.timeAt(pos.x()), around, 6);
}

TEST_F(CodingTimelineTest, PlayheadOutsideTheWindowPagesTheView) {
  timeline_.setPlayhead(10'000);
  EXPECT_LE(timeline_.visibleStart(), 10'000);
  EXPECT_GE(timeline_.visibleEnd(), 10'000);
  EXPECT_EQ(timeline_.visibleEnd() - timeline_.visibleStart(), 4000);  // paging keeps the zoom
}

TEST_F(CodingTimelineTest, ClickAsksForThePlayheadThere) {
  QSignalSpy requested(&timeline_, &CodingTimeline::playheadRequested);
  const double x = timeline_.xOf(2500);
  QTest::mouseClick(&timeline_, Qt::LeftButton, Qt::NoModifier, QPoint(int(x), int(timeline_.trackCentreY("actions"))));
  ASSERT_EQ(requested.count(), 1);
  // One pixel is 4000 ms / (800 - 118 - 4) px = 5.9 ms.
  EXPECT_NEAR(requested.at(0).at(0).toLongLong(), 2500, 6);
}

TEST_F(CodingTimelineTest, DraggingAnEndSnapsToAFrame) {
  QSignalSpy retimed(&timeline_, &CodingTimeline::itemRetimed);
  const int y = int(timeline_.trackCentreY("coder:alice"));
  const QPoint from(int(std::round(timeline_.xOf(2000))), y);
  const QPoint to(int(std::round(timeline_.xOf(2910))), y);  // 2910 ms: nearest frame time 2920
  QTest::mousePress(&timeline_, Qt::LeftButton, Qt::NoModifier, from);
  QTest::mouseMove(&timeline_, QPoint((from.x() + to.x()) / 2, y));
  QTest::mouseMove(&timeline_, to);
  QTest::mouseRelease(&timeline_, Qt::LeftButton, Qt::NoModifier, to);
  ASSERT_EQ(retimed.count(), 1);
  EXPECT_EQ(retimed.at(0).at(0).toString(), "coder:alice");
  EXPECT_EQ(retimed.at(0).at(1).toLongLong(), 7);
  EXPECT_EQ(retimed.at(0).at(2).toLongLong(), 1000);  // the start stays
  const int64_t end = retimed.at(0).at(3).toLongLong();
  EXPECT_EQ(end % 40, 0) << end;  // on a frame
  EXPECT_NEAR(end, 2920, 40);
}

TEST_F(CodingTimelineTest, ReadOnlyTracksDoNotDrag) {
  QSignalSpy retimed(&timeline_, &CodingTimeline::itemRetimed);
  const int y = int(timeline_.trackCentreY("actions"));
  const QPoint from(int(timeline_.xOf(3000)), y);
  const QPoint to(int(timeline_.xOf(3500)), y);
  QTest::mousePress(&timeline_, Qt::LeftButton, Qt::NoModifier, from);
  QTest::mouseMove(&timeline_, to);
  QTest::mouseRelease(&timeline_, Qt::LeftButton, Qt::NoModifier, to);
  EXPECT_EQ(retimed.count(), 0);
}
