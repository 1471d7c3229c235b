// The video player view picks the frame by capture time (the last frame at or
// before the trial time, offset applied) and decodes only when the frame changes.

#include <gtest/gtest.h>

#include <QImage>

#include "widgets/video_player_view.h"

using eiha::widgets::VideoFrameSource;
using eiha::widgets::VideoPlayerView;

namespace {

/// Frames of one grey level each (index * 20), counting the requests.
class GreyFrames : public VideoFrameSource {
 public:
  QImage frame(int64_t index) override {
    ++requests;
    QImage image(8, 6, QImage::Format_RGB888);
    image.fill(QColor(int(index) * 20, int(index) * 20, int(index) * 20));
    return image;
  }
  int requests = 0;
};

}  // namespace

TEST(VideoPlayerView, FrameByCaptureTimeWithOffset) {
  VideoPlayerView view;
  auto source = std::make_shared<GreyFrames>();
  // Irregular capture times (a dropped frame between 95 and 130): no frame rate assumed.
  view.setVideo(source, {0, 40, 95, 130}, "robot camera", 1000);
  EXPECT_EQ(view.frameAt(999), std::nullopt);
  EXPECT_EQ(view.frameAt(1000), 0);
  EXPECT_EQ(view.frameAt(1094), 1);
  EXPECT_EQ(view.frameAt(1095), 2);
  EXPECT_EQ(view.frameAt(5000), 3);
  EXPECT_EQ(view.frameTime(2), 1095);
  EXPECT_EQ(view.trialFrameTimes(), (std::vector<int64_t>{1000, 1040, 1095, 1130}));
}

TEST(VideoPlayerView, DecodesOnlyWhenTheFrameChanges) {
  VideoPlayerView view;
  auto source = std::make_shared<GreyFrames>();
  view.setVideo(source, {0, 40, 80}, "scene camera");
  view.showTime(45);
  view.showTime(60);
  view.showTime(79);
  EXPECT_EQ(source->requests, 1);
  ASSERT_EQ(view.shownFrame(), 1);
  EXPECT_EQ(view.image().pixelColor(0, 0), QColor(20, 20, 20));
  view.showTime(80);
  EXPECT_EQ(source->requests, 2);
  EXPECT_EQ(view.image().pixelColor(0, 0), QColor(40, 40, 40));
}
