// Real device sources in the workbench window, offscreen: the setup names a
// bad address before the start, real sources force real time, and a trial
// fed by a camera (the video file Megamind.avi) and a drum (an audio file
// built from real drum samples) shows the camera's image with its face box,
// records the camera's values and images and the file's beats, and reports
// each device's state in the status bar.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include <QAction>
#include <QComboBox>
#include <QCoreApplication>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>

#include <opencv2/videoio.hpp>

#include "tests/app/support_workbench_fixture.h"
#include "app/workbench/explore_data.h"
#include "app/workbench/live_trial_controller.h"
#include "app/workbench/main_window.h"
#include "app/workbench/run_page.h"
#include "app/workbench/trial_controls.h"
#include "app/workbench/trial_setup_panel.h"
#include "core/sensor_layout.h"
#include "devices/face_detector.h"
#include "tests/support/drum_track.h"
#include "sessions/database.h"
#include "sessions/event_dao.h"
#include "sessions/frame_dao.h"
#include "sessions/trial_dao.h"
#include "widgets/device_status_strip.h"
#include "widgets/drum_strip.h"
#include "widgets/robot_camera_view.h"

namespace {

using eiha::app::DeviceSourceChoice;
using eiha::app::MainWindow;

const QString kVideo = QStringLiteral(EIHA_TEST_DATA_DIR "/video/Megamind.avi");

class WorkbenchDevices : public eiha::app::testing::WorkbenchTest {};

/// The 8x8 intensity image computed here independently of devices/intensity_grid:
/// mean of 0.3 R + 0.59 G + 0.11 B per cell, cell borders at floor(k * size / 8).
std::array<double, 64> referenceGrid(const cv::Mat& bgr) {
  std::array<double, 64> grid{};
  for (int row = 0; row < 8; ++row) {
    for (int column = 0; column < 8; ++column) {
      const int y0 = row * bgr.rows / 8, y1 = (row + 1) * bgr.rows / 8;
      const int x0 = column * bgr.cols / 8, x1 = (column + 1) * bgr.cols / 8;
      double sum = 0.0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
          sum += 0.11 * p[0] + 0.59 * p[1] + 0.3 * p[2];
        }
      grid[static_cast<size_t>(row * 8 + column)] = sum / ((y1 - y0) * (x1 - x0));
    }
  }
  return grid;
}

TEST_F(WorkbenchDevices, SetupNamesABadAddressAndRealSourcesForceRealTime) {
  MainWindow window;
  auto* setup = window.runPage()->setup();
  auto* controls = window.runPage()->controls();
  setup->setDatabasePath(databasePath_);
  controls->setSpeed(10.0);
  ASSERT_TRUE(setup->isValid()) << setup->problems().join('\n').toStdString();
  EXPECT_FALSE(setup->usesRealSources());

  setup->setRobotCameraSource({true, QStringLiteral("/nonexistent/robot.avi")});
  ASSERT_EQ(setup->problems().size(), 1);
  EXPECT_EQ(setup->problems().first(), QStringLiteral("robot camera: no such video file \"/nonexistent/robot.avi\""));
  EXPECT_FALSE(controls->startAction()->isEnabled());
  // A real source runs in real time: 1x, every other speed disabled.
  EXPECT_TRUE(controls->realTimeOnly());
  EXPECT_EQ(controls->speed(), 1.0);
  auto* speed = controls->findChild<QComboBox*>(QStringLiteral("speedCombo"));
  ASSERT_NE(speed, nullptr);
  auto* model = qobject_cast<QStandardItemModel*>(speed->model());
  ASSERT_NE(model, nullptr);
  for (int i = 0; i < speed->count(); ++i)
    EXPECT_EQ(model->item(i)->isEnabled(), speed->itemData(i).toDouble() == 1.0) << i;
  EXPECT_FALSE(controls->speedActions().last()->isEnabled());  // "as fast as possible"

  setup->setRobotCameraSource({true, kVideo});
  setup->setEyeTrackerSource({true, QStringLiteral("pupil://127.0.0.1:99999")});
  EXPECT_EQ(setup->problems(),
            QStringList{QStringLiteral("eye tracker: bad port \"99999\" in \"pupil://127.0.0.1:99999\" (1..65535)")});
  setup->setEyeTrackerSource({true, QStringLiteral("pupil://:50020")});
  EXPECT_EQ(setup->problems(), QStringList{QStringLiteral("eye tracker: no host in \"pupil://:50020\" "
                                                          "(pupil://HOST[:PORT])")});
  setup->setEyeTrackerSource({true, QStringLiteral("/nonexistent/gaze_positions.csv")});
  EXPECT_EQ(setup->problems(),
            QStringList{QStringLiteral("eye tracker: no such gaze CSV file \"/nonexistent/gaze_positions.csv\"")});
  setup->setEyeTrackerSource({true, QStringLiteral("pupil://127.0.0.1")});
  setup->setDrumSource({true, QStringLiteral("drums.wav")});
  EXPECT_EQ(setup->problems(),
            QStringList{QStringLiteral("drum: \"drums.wav\" must be midi:PORT_NAME, audio:DEVICE or file:PATH")});
  setup->setDrumSource({true, QStringLiteral("midi:TD-17")});
  EXPECT_TRUE(setup->isValid()) << setup->problems().join('\n').toStdString();
  EXPECT_TRUE(controls->startAction()->isEnabled());
  const auto request = setup->request();
  ASSERT_TRUE(request.has_value());
  EXPECT_EQ(request->devices.camera, kVideo.toStdString());
  EXPECT_EQ(request->devices.eyeTracker, std::string("pupil://127.0.0.1"));
  EXPECT_FALSE(request->devices.gazeCsv.has_value());
  EXPECT_EQ(request->devices.drum, std::string("midi:TD-17"));

  // All simulated again: the simulation speed chosen before comes back.
  setup->setRobotCameraSource({false, kVideo});
  setup->setEyeTrackerSource({false, {}});
  setup->setDrumSource({false, {}});
  EXPECT_TRUE(setup->isValid());
  EXPECT_FALSE(controls->realTimeOnly());
  EXPECT_EQ(controls->speed(), 10.0);
  EXPECT_FALSE(setup->request()->usesRealSources());
}

TEST_F(WorkbenchDevices, CameraFileAndDrumFileFeedTheTrial) {
  if (!std::filesystem::exists(eiha::devices::DrumTrackSpec{}.kitDir)) GTEST_SKIP() << "hydrogen-data not installed";
  // The drum: 10 s of real drum samples, one hit per beat at 100..140 bpm (hits >= 430 ms apart).
  eiha::devices::DrumTrackSpec spec;
  spec.seed = 5;
  spec.duration_s = 10.0;
  spec.tempoStart_bpm = 100.0;
  spec.tempoEnd_bpm = 140.0;
  const eiha::devices::DrumTrack track = eiha::devices::buildDrumTrack(spec);
  const QString wav = directory_.filePath(QStringLiteral("drums.wav"));
  eiha::devices::writeWav(track, wav.toStdString());

  // Megamind.avi's frame size, read here.
  cv::VideoCapture video(kVideo.toStdString());
  ASSERT_TRUE(video.isOpened());
  std::vector<std::array<double, 64>> videoGrids;
  cv::Mat bgr;
  while (video.read(bgr)) videoGrids.push_back(referenceGrid(bgr));
  ASSERT_FALSE(videoGrids.empty());
  const cv::Size videoSize(static_cast<int>(video.get(cv::CAP_PROP_FRAME_WIDTH)),
                           static_cast<int>(video.get(cv::CAP_PROP_FRAME_HEIGHT)));

  MainWindow window;
  window.show();
  auto* run = window.runPage();
  auto* controls = run->controls();
  run->setup()->setDatabasePath(databasePath_);
  run->setup()->setRobotCameraSource({true, kVideo});
  run->setup()->setDrumSource({true, QStringLiteral("file:") + wav});
  ASSERT_TRUE(run->setup()->isValid()) << run->setup()->problems().join('\n').toStdString();
  auto* controller = window.trialController();
  QSignalSpy finished(controller, &eiha::app::LiveTrialController::trialFinished);
  QSignalSpy failed(controller, &eiha::app::LiveTrialController::trialFailed);
  // What the robot-camera view shows at each feed of the views.
  int feeds = 0, feedsWithVideoImage = 0, feedsWithFace = 0;
  QObject::connect(controller, &eiha::app::LiveTrialController::stepsShownChanged, &window, [&] {
    ++feeds;
    const QImage image = run->robotCamera()->image();
    if (image.width() == videoSize.width && image.height() == videoSize.height) {
      ++feedsWithVideoImage;
      const auto box = run->robotCamera()->faceBox();
      if (box && QRectF(0, 0, image.width(), image.height()).contains(*box)) ++feedsWithFace;
    }
  });
  QSignalSpy shown(controller, &eiha::app::LiveTrialController::stepsShownChanged);
  QTest::mouseClick(buttonOf(controls, controls->startAction()), Qt::LeftButton);
  ASSERT_TRUE(controller->isRunning());
  // 5 s of real time.
  while (controller->stepsShown() < 50) ASSERT_TRUE(shown.wait(20000)) << "no progress";
  EXPECT_EQ(failed.count(), 0) << (failed.isEmpty() ? "" : failed.first().at(0).toString().toStdString());
  EXPECT_EQ(window.statusStrip()->deviceText(QStringLiteral("camera")), QStringLiteral("camera: live"));
  EXPECT_EQ(window.statusStrip()->deviceText(QStringLiteral("drum")), QStringLiteral("drum: live"));
  EXPECT_EQ(window.statusStrip()->deviceText(QStringLiteral("simulation")), QStringLiteral("simulation: live"));
  // The view showed Megamind's frames, and a face box in nearly all of them
  // (the detector finds a face in >= 95% of Megamind's frames).
  EXPECT_GT(feedsWithVideoImage, feeds / 2);
  EXPECT_GE(feedsWithFace, feedsWithVideoImage * 8 / 10) << feedsWithFace << " of " << feedsWithVideoImage;
  EXPECT_GT(run->drumStrip()->humanBeatCount(), 0u);

  QTest::mouseClick(buttonOf(controls, controls->stopAction()), Qt::LeftButton);
  ASSERT_TRUE(finished.count() > 0 || finished.wait(30000));
  const qint64 trialId = finished.first().at(2).toLongLong();
  EXPECT_EQ(finished.first().at(0).toString(), QStringLiteral("complete"));
  EXPECT_EQ(window.statusStrip()->deviceText(QStringLiteral("camera")), QStringLiteral("camera: stopped"));

  eiha::sessions::Database database;
  eiha::sessions::StoreOptions options;
  options.recoverInterrupted = false;
  ASSERT_TRUE(database.open(databasePath_.toStdString(), options).ok());
  const auto trial = eiha::sessions::TrialDao(database.connection()).get(trialId);
  EXPECT_EQ(trial.status, "complete");
  const auto frames = eiha::sessions::FrameDao(database.connection()).frames(trialId);
  ASSERT_GE(frames.size(), 50u);
  const auto layout = eiha::core::SensorLayout::paperDefault();
  const size_t face = layout.require("face_detected");
  const size_t image0 = layout.require("image_00");
  // Every frame with camera values holds the grid of one of Megamind's frames
  // (not the rendered simulation), and face_detected is 1 in nearly all of them.
  // The face ratio is taken over the distinct video frames the trial saw: under
  // load the camera falls behind and one video frame is held over several steps.
  int cameraFrames = 0;
  std::map<size_t, bool> faceByVideoFrame;  // matched Megamind frame -> face_detected
  for (const auto& frame : frames) {
    if (std::isnan(frame.raw[image0])) continue;  // camera not live yet
    ++cameraFrames;
    double best = std::numeric_limits<double>::infinity();
    size_t bestIndex = 0;
    for (size_t g = 0; g < videoGrids.size(); ++g) {
      double worst = 0.0;
      for (size_t i = 0; i < 64; ++i) worst = std::max(worst, std::abs(videoGrids[g][i] - frame.raw[image0 + i]));
      if (worst < best) best = worst, bestIndex = g;
    }
    EXPECT_LT(best, 1.0) << "step " << frame.step << ": the image variables are not a Megamind frame's";
    faceByVideoFrame[bestIndex] = frame.raw[face] == 1.0;
  }
  EXPECT_GE(cameraFrames, static_cast<int>(frames.size()) - 10);  // live within the first second
  // Which of those video frames hold a face, found independently: the detector alone on
  // each frame, searched whole (the camera's region search falls back to a whole search,
  // so it finds at least these). Megamind has a run of hard frames (about 98-116) where
  // it misses, and which frames a trial sees depends on the load.
  std::map<size_t, bool> faceFoundAlone;
  {
    eiha::devices::FaceDetector detector(eiha::devices::fastFaceDetectorConfig());
    cv::VideoCapture again(kVideo.toStdString());
    cv::Mat bgr;
    for (size_t index = 0; again.read(bgr); ++index)
      if (faceByVideoFrame.count(index)) faceFoundAlone[index] = !detector.detect(bgr).empty();
  }
  int expectedFaces = 0, foundFaces = 0;
  for (const auto& [index, found] : faceByVideoFrame) {
    if (!faceFoundAlone[index]) continue;
    ++expectedFaces;
    if (found) ++foundFaces;
  }
  EXPECT_GE(expectedFaces * 10, static_cast<int>(faceByVideoFrame.size()) * 7)
      << expectedFaces << " of " << faceByVideoFrame.size() << " video frames hold a face";
  EXPECT_GE(foundFaces * 10, expectedFaces * 9)
      << "face_detected in " << foundFaces << " of the " << expectedFaces << " video frames holding a face";

  // The file's beats, at the track's hit times (trial time = file time), up to the end.
  const int64_t end_ms = frames.back().t_ms;
  // (The onset detector may fire once more, e.g. where the background noise starts at 0 s.)
  int matchedBeats = 0, otherBeats = 0;
  for (const auto& event : eiha::sessions::EventDao(database.connection()).events(trialId)) {
    if (event.kind != "beat" || event.detailJson.find("\"file\"") == std::string::npos) continue;
    double nearest_ms = 1e9;
    for (double hit : track.hitTimes_s) nearest_ms = std::min(nearest_ms, std::abs(hit * 1000.0 - event.t_ms));
    if (nearest_ms < 50.0)
      ++matchedBeats;
    else
      ++otherBeats;
  }
  int hitsBeforeEnd = 0;
  for (double hit : track.hitTimes_s) hitsBeforeEnd += hit * 1000.0 <= end_ms;
  ASSERT_GE(hitsBeforeEnd, 8);  // >= 5 s at >= 100 bpm
  EXPECT_NEAR(matchedBeats, hitsBeforeEnd, 1);
  EXPECT_LE(otherBeats, 1);

  // The recorded robot-camera video is the camera's, not the simulation's.
  const auto explore = eiha::app::loadExploreData(databasePath_.toStdString(), trialId);
  ASSERT_FALSE(explore->robotVideoPath.isEmpty());
  cv::VideoCapture recorded(explore->robotVideoPath.toStdString());
  ASSERT_TRUE(recorded.isOpened());
  EXPECT_EQ(static_cast<int>(recorded.get(cv::CAP_PROP_FRAME_WIDTH)), videoSize.width);
  EXPECT_EQ(static_cast<int>(recorded.get(cv::CAP_PROP_FRAME_HEIGHT)), videoSize.height);
}

}  // namespace
