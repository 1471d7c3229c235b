// Code mode, offscreen, on a recorded simulated trial with rendered video:
// frame steps with the keys show the frame OpenCV decodes from the file on its
// own; turns coded with key presses land in the database at the frames' capture
// times; an edge dragged with the mouse; undo and redo; the learning criterion
// from the coder's events; proposed turns accepted and rejected with one key.

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <tuple>

#include "app/workbench/code_interchange.h"
#include "app/workbench/code_page.h"
#include "app/workbench/code_session.h"
#include "app/workbench/main_window.h"
#include "app/workbench/session_browser.h"
#include "core/analysis/coded_turns.h"
#include "sessions/coding_dao.h"
#include "sessions/database.h"
#include "sessions/media_dao.h"
#include "tests/app/support_code_trial.h"
#include "tests/app/support_workbench_fixture.h"
#include "tests/support/postgres_server.h"
#include "widgets/coding_timeline.h"
#include "widgets/video_player_view.h"

namespace {

using eiha::app::CodePage;
using eiha::sessions::CodedEvent;
namespace labels = eiha::core::coding_labels;

class CodeMode : public eiha::app::testing::WorkbenchTest {
 protected:
  void SetUp() override {
    WorkbenchTest::SetUp();
    chooseDatabase();
    if (IsSkipped() || HasFatalFailure()) return;
    trialId_ = eiha::app::testing::recordCodeTrial(databasePath_, kSteps);
    frameTimes_ = mediaFrameTimes("robot_camera");
    ASSERT_GT(frameTimes_.size(), 200u);
    page_ = new CodePage;
    page_->resize(1400, 900);
    page_->show();
    page_->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(page_));
    ASSERT_TRUE(page_->openTrial(databasePath_, trialId_)) << page_->lastError().toStdString();
    page_->setFocus();
  }
  void TearDown() override { delete page_; }
  /// Where the trial is recorded: databasePath_ (the temporary folder's study.sqlite).
  virtual void chooseDatabase() {}

  std::vector<int64_t> mediaFrameTimes(const std::string& kind) {
    eiha::sessions::Database database;
    eiha::sessions::StoreOptions options;
    options.recoverInterrupted = false;
    database.openOrThrow(databasePath_.toStdString(), options);
    eiha::sessions::MediaDao media(database.connection());
    for (const auto& row : media.media(trialId_))
      if (row.kind == kind) return media.frameTimes(row.id);
    return {};
  }
  /// Every coded event of the trial, read through a connection of its own.
  std::vector<CodedEvent> storedEvents() {
    eiha::sessions::Database database;
    eiha::sessions::StoreOptions options;
    options.recoverInterrupted = false;
    database.openOrThrow(databasePath_.toStdString(), options);
    return eiha::sessions::CodingDao(database).events(trialId_);
  }
  void key(Qt::Key k, Qt::KeyboardModifiers modifiers = Qt::NoModifier) { QTest::keyClick(page_, k, modifiers); }
  void frames(int n) {
    for (int i = 0; i < std::abs(n); ++i) key(n > 0 ? Qt::Key_Right : Qt::Key_Left);
  }
  /// Codes a state event by its key from frame `from` to frame `to` (absolute indices).
  void codeState(Qt::Key code, int from, int to) {
    page_->setPlayhead(frameTimes_[size_t(from)]);
    key(code);
    frames(to - from);
    key(code);
  }

  /// Opens `other` on the trial as bob, codes a robot peek-a-boo turn as alice in
  /// page_, and waits for it in `other`: ms until `other` showed it, -1 after 2 s.
  qint64 aliceCodesAndTheOtherWindowSees(CodePage& other) {
    other.resize(1400, 900);
    other.show();
    if (!other.openTrial(databasePath_, trialId_)) {
      ADD_FAILURE() << other.lastError().toStdString();
      return -1;
    }
    other.setCoder("bob");
    page_->setCoder("alice");
    page_->activateWindow();  // the keys go to alice's window
    if (!QTest::qWaitForWindowActive(page_)) return -1;
    page_->setFocus();
    QElapsedTimer clock;
    clock.start();
    codeState(Qt::Key_R, 10, 20);
    const bool seen = QTest::qWaitFor(
        [&] {
          const auto* alice = other.timeline()->track("coder:alice");
          return alice && alice->items.size() == 1;
        },
        2000);
    return seen ? clock.elapsed() : -1;
  }

  static constexpr int kSteps = 400;  // 40 s
  int64_t trialId_ = 0;
  std::vector<int64_t> frameTimes_;
  CodePage* page_ = nullptr;
};

/// The Code mode on a database of the test's own PostgreSQL server (recorded
/// media kept in the temporary folder).
class CodeModeOnPostgresql : public CodeMode {
 protected:
  void chooseDatabase() override {
    server_ = eiha::testing::PostgresServer::shared();
    if (!server_) GTEST_SKIP() << "no PostgreSQL server for the test: " << eiha::testing::PostgresServer::sharedError();
    qputenv("XDG_DATA_HOME", directory_.filePath("xdg").toLocal8Bit());
    databasePath_ = QString::fromStdString(server_->createDatabase());
  }
  void TearDown() override {
    CodeMode::TearDown();
    page_ = nullptr;
    if (server_ && !server_->running()) server_->start();
    if (server_) server_->dropDatabase(databasePath_.toStdString());
    qunsetenv("XDG_DATA_HOME");
  }
  eiha::testing::PostgresServer* server_ = nullptr;
};

/// Every frame of the video, decoded in order, as RGB.
std::vector<cv::Mat> decodeAll(const QString& path) {
  cv::VideoCapture capture(path.toStdString());
  std::vector<cv::Mat> frames;
  cv::Mat bgr;
  while (capture.read(bgr)) {
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    frames.push_back(rgb.clone());
  }
  return frames;
}

/// Largest difference of any channel between the shown image and a decoded frame.
int maxDifference(const QImage& shown, const cv::Mat& rgb) {
  const QImage image = shown.convertToFormat(QImage::Format_RGB888);
  if (image.width() != rgb.cols || image.height() != rgb.rows) return 256;
  int worst = 0;
  for (int y = 0; y < rgb.rows; ++y) {
    const uchar* a = image.constScanLine(y);
    const uchar* b = rgb.ptr<uchar>(y);
    for (int i = 0; i < rgb.cols * 3; ++i) worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
  }
  return worst;
}

}  // namespace

TEST_F(CodeMode, FrameKeysShowTheFramesOpenCvDecodes) {
  const std::vector<cv::Mat> decoded =
      decodeAll(eiha::app::testing::recordedVideoPath(databasePath_, trialId_, "robot_camera"));
  ASSERT_EQ(decoded.size(), frameTimes_.size());
  auto* view = page_->player(CodePage::VideoLayout::RobotCamera);
  EXPECT_EQ(page_->playhead(), frameTimes_[0]);
  ASSERT_EQ(view->shownFrame(), 0);
  // Right, one frame at a time: the playhead is each frame's capture time.
  for (int i = 1; i <= 12; ++i) {
    key(Qt::Key_Right);
    ASSERT_EQ(view->shownFrame(), i);
    EXPECT_EQ(page_->playhead(), frameTimes_[size_t(i)]);
    EXPECT_EQ(maxDifference(view->image(), decoded[size_t(i)]), 0) << "frame " << i;
  }
  // Shift+Right: one second on, then the last frame captured by then.
  const int64_t target = frameTimes_[12] + 1000;
  const auto expected =
      size_t(std::upper_bound(frameTimes_.begin(), frameTimes_.end(), target) - frameTimes_.begin()) - 1;
  key(Qt::Key_Right, Qt::ShiftModifier);
  ASSERT_EQ(view->shownFrame(), int64_t(expected));
  EXPECT_EQ(page_->playhead(), frameTimes_[expected]);
  EXPECT_EQ(maxDifference(view->image(), decoded[expected]), 0);
  // A far seek, then a step back (a seek backwards): still the exact frames.
  page_->setPlayhead(frameTimes_[300]);
  EXPECT_EQ(maxDifference(view->image(), decoded[300]), 0);
  key(Qt::Key_Left);
  ASSERT_EQ(view->shownFrame(), 299);
  EXPECT_EQ(maxDifference(view->image(), decoded[299]), 0);
  key(Qt::Key_Left, Qt::ShiftModifier);
  const auto back =
      size_t(std::upper_bound(frameTimes_.begin(), frameTimes_.end(), frameTimes_[299] - 1000) - frameTimes_.begin()) -
      1;
  ASSERT_EQ(view->shownFrame(), int64_t(back));
  EXPECT_EQ(maxDifference(view->image(), decoded[back]), 0);
}

TEST_F(CodeMode, KeyPressesCodeTurnsAtFrameTimes) {
  page_->setCoder("alice");
  codeState(Qt::Key_R, 10, 25);  // robot peek-a-boo turn
  codeState(Qt::Key_H, 27, 37);  // human peek-a-boo turn
  codeState(Qt::Key_D, 50, 70);  // robot drumming turn
  page_->setPlayhead(frameTimes_[80]);
  key(Qt::Key_N);  // a note: a point event
  const std::vector<CodedEvent> events = storedEvents();
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].label, labels::kRobotPeekaboo);
  EXPECT_EQ(events[0].start_ms, frameTimes_[10]);
  EXPECT_EQ(events[0].end_ms, frameTimes_[25]);
  EXPECT_EQ(events[1].label, labels::kHumanPeekaboo);
  EXPECT_EQ(events[1].start_ms, frameTimes_[27]);
  EXPECT_EQ(events[1].end_ms, frameTimes_[37]);
  EXPECT_EQ(events[2].label, labels::kRobotDrumming);
  EXPECT_EQ(events[2].end_ms, frameTimes_[70]);
  EXPECT_EQ(events[3].label, labels::kNote);
  EXPECT_EQ(events[3].start_ms, frameTimes_[80]);
  EXPECT_EQ(events[3].end_ms, frameTimes_[80]);
  for (const auto& e : events) {
    EXPECT_EQ(e.coder, "alice");
    EXPECT_EQ(e.source, eiha::sessions::CodedEventSource::Manual);
  }
  // Esc drops an open state event: nothing stored.
  page_->setPlayhead(frameTimes_[90]);
  key(Qt::Key_O);
  ASSERT_TRUE(page_->openCode());
  key(Qt::Key_Escape);
  EXPECT_FALSE(page_->openCode());
  EXPECT_EQ(storedEvents().size(), 4u);
}

TEST_F(CodeMode, CriterionFromTheCodersOwnTurns) {
  page_->setCoder("alice");
  // Three robot peek-a-boo turns, each answered by a human one: learned at the
  // end of the third robot turn (the paper's three consecutive turns).
  codeState(Qt::Key_R, 10, 20);
  codeState(Qt::Key_H, 22, 30);
  EXPECT_TRUE(page_->criterionText().contains("peek-a-boo: run 1 of 3")) << page_->criterionText().toStdString();
  codeState(Qt::Key_R, 40, 50);
  codeState(Qt::Key_H, 52, 60);
  codeState(Qt::Key_R, 70, 80);
  EXPECT_TRUE(page_->criterionText().contains("peek-a-boo: run 2 of 3")) << page_->criterionText().toStdString();
  codeState(Qt::Key_H, 82, 90);
  const QString learnedAt = eiha::widgets::formatTime_ms(frameTimes_[80]);
  EXPECT_TRUE(page_->criterionText().contains("peek-a-boo: learned at " + learnedAt))
      << page_->criterionText().toStdString();
  const auto* criterion = page_->timeline()->track("criterion");
  ASSERT_NE(criterion, nullptr);
  bool marker = false;
  for (const auto& item : criterion->items) marker |= item.point() && item.start_ms == frameTimes_[80];
  EXPECT_TRUE(marker);
  // Another coder's events do not count for alice.
  page_->setCoder("bob");
  EXPECT_TRUE(page_->criterionText().contains("peek-a-boo: run 0 of 3")) << page_->criterionText().toStdString();
}

TEST_F(CodeMode, DraggingAnEdgeWithTheMouseRetimesTheStoredEvent) {
  page_->setCoder("alice");
  codeState(Qt::Key_R, 100, 120);
  auto* timeline = page_->timeline();
  timeline->setVisibleRange(frameTimes_[90], frameTimes_[140]);
  const int y = int(timeline->trackCentreY("coder:alice"));
  ASSERT_GT(y, 0);
  const QPoint from(int(std::lround(timeline->xOf(frameTimes_[120]))), y);
  const QPoint to(int(std::lround(timeline->xOf(frameTimes_[130]))), y);
  QTest::mousePress(timeline, Qt::LeftButton, Qt::NoModifier, from);
  QTest::mouseMove(timeline, QPoint((from.x() + to.x()) / 2, y));
  QTest::mouseMove(timeline, to);
  QTest::mouseRelease(timeline, Qt::LeftButton, Qt::NoModifier, to);
  const auto events = storedEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].start_ms, frameTimes_[100]);
  // The end snapped to frame 130's capture time (a pixel is about 5 ms here, a frame 100 ms).
  EXPECT_EQ(events[0].end_ms, frameTimes_[130]);
}

TEST_F(CodeMode, UndoAndRedoWriteThroughAtOnce) {
  page_->setCoder("alice");
  codeState(Qt::Key_R, 10, 20);
  codeState(Qt::Key_H, 22, 30);
  ASSERT_EQ(storedEvents().size(), 2u);
  key(Qt::Key_Z, Qt::ControlModifier);
  ASSERT_EQ(storedEvents().size(), 1u);
  EXPECT_EQ(storedEvents()[0].label, labels::kRobotPeekaboo);
  key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  auto events = storedEvents();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].label, labels::kHumanPeekaboo);
  EXPECT_EQ(events[1].start_ms, frameTimes_[22]);
  EXPECT_EQ(events[1].end_ms, frameTimes_[30]);
  // Relabel the re-stored event, then undo the redo and the relabel one by one.
  const auto mine = page_->coderEvents();
  ASSERT_EQ(mine.size(), 2u);
  page_->selectEvent(mine[1].id);
  page_->relabelSelected(QString::fromUtf8(labels::kHumanDrumming.data(), qsizetype(labels::kHumanDrumming.size())));
  EXPECT_EQ(storedEvents()[1].label, labels::kHumanDrumming);
  page_->commentSelected("hands over the eyes late");
  EXPECT_EQ(storedEvents()[1].comment, "hands over the eyes late");
  key(Qt::Key_Z, Qt::ControlModifier);  // comment
  key(Qt::Key_Z, Qt::ControlModifier);  // relabel
  events = storedEvents();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].label, labels::kHumanPeekaboo);
  EXPECT_EQ(events[1].comment, "");
  // Delete with the key, and undo the deletion.
  page_->selectEvent(mine[0].id);
  key(Qt::Key_Delete);
  ASSERT_EQ(storedEvents().size(), 1u);
  key(Qt::Key_Z, Qt::ControlModifier);
  events = storedEvents();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].start_ms, frameTimes_[10]);
  EXPECT_EQ(events[0].end_ms, frameTimes_[20]);
}

TEST_F(CodeMode, OtherCodersAreReadOnlyAndHiddenWhenBlind) {
  page_->setCoder("alice");
  codeState(Qt::Key_R, 10, 20);
  page_->setCoder("bob");
  codeState(Qt::Key_D, 30, 40);
  const auto* alice = page_->timeline()->track("coder:alice");
  const auto* bob = page_->timeline()->track("coder:bob");
  ASSERT_NE(alice, nullptr);
  ASSERT_NE(bob, nullptr);
  EXPECT_FALSE(alice->editable);
  EXPECT_TRUE(bob->editable);
  EXPECT_EQ(page_->coderEvents().size(), 1u);
  page_->setBlindCoding(true);
  EXPECT_EQ(page_->timeline()->track("coder:alice"), nullptr);
  EXPECT_EQ(page_->timeline()->track("proposed"), nullptr);
  EXPECT_NE(page_->timeline()->track("coder:bob"), nullptr);
}

TEST_F(CodeMode, TwoWindowsCodingTheSameTrialSeeEachOthersEventsWithinTwoSeconds) {
  // A second window on the same trial (as a second process or desk would open it).
  CodePage other;
  const qint64 seen_ms = aliceCodesAndTheOtherWindowSees(other);
  ASSERT_GE(seen_ms, 0) << "the other window did not show alice's new event within 2 s";
  EXPECT_FALSE(other.timeline()->track("coder:alice")->editable);
  // And back: bob's event appears in alice's window.
  other.setFocus();
  other.setPlayhead(frameTimes_[40]);
  other.pressCode(QString::fromUtf8(labels::kRobotDrumming.data(), int(labels::kRobotDrumming.size())));
  other.setPlayhead(frameTimes_[50]);
  other.pressCode(QString::fromUtf8(labels::kRobotDrumming.data(), int(labels::kRobotDrumming.size())));
  ASSERT_EQ(other.coderEvents().size(), 1u);
  EXPECT_TRUE(QTest::qWaitFor(
      [&] {
        const auto* bob = page_->timeline()->track("coder:bob");
        return bob && bob->items.size() == 1;
      },
      2000));
}

TEST_F(CodeMode, ACoderCannotUndoAnotherCodersEventsAway) {
  page_->setCoder("alice");
  codeState(Qt::Key_R, 10, 20);
  ASSERT_TRUE(page_->undoStack()->canUndo());
  page_->setCoder("bob");  // the history was alice's
  EXPECT_FALSE(page_->undoStack()->canUndo());
  // Nor can bob's window change alice's event through the store.
  CodedEvent alices = storedEvents().at(0);
  alices.end_ms += 100;
  std::string refusal;
  try {
    page_->session()->update(alices.id, alices);
  } catch (const std::exception& error) {
    refusal = error.what();
  }
  EXPECT_NE(refusal.find("belongs to coder 'alice'; 'bob' cannot change or delete it"), std::string::npos) << refusal;
  EXPECT_EQ(storedEvents().at(0).end_ms, frameTimes_[20]);
}

TEST_F(CodeMode, ProposalsAcceptedAndRejectedWithOneKey) {
  page_->setCoder("alice");
  const auto& proposals = page_->trial()->proposals;
  ASSERT_GE(proposals.size(), 2u) << page_->trial()->proposalError.toStdString();
  // Accept the first: the coder's track gets it with the proposal's label and times.
  page_->setPlayhead((proposals[0].start_ms + proposals[0].end_ms) / 2);
  key(Qt::Key_Return);
  auto events = storedEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].label, proposals[0].label);
  EXPECT_EQ(events[0].start_ms, proposals[0].start_ms);
  EXPECT_EQ(events[0].end_ms, proposals[0].end_ms);
  EXPECT_EQ(events[0].source, eiha::sessions::CodedEventSource::ProposedAccepted);
  auto open = page_->openProposals();
  EXPECT_EQ(std::count(open.begin(), open.end(), size_t(0)), 0);
  // Reject the second: it leaves the proposals, nothing is coded; undo brings it back.
  page_->setPlayhead((proposals[1].start_ms + proposals[1].end_ms) / 2);
  key(Qt::Key_Backspace);
  open = page_->openProposals();
  EXPECT_EQ(std::count(open.begin(), open.end(), size_t(1)), 0);
  EXPECT_EQ(storedEvents().size(), 1u);
  key(Qt::Key_Z, Qt::ControlModifier);
  open = page_->openProposals();
  EXPECT_EQ(std::count(open.begin(), open.end(), size_t(1)), 1);
  // An accepted proposal edits like any event: its end dragged by a relabel here.
  page_->selectEvent(page_->coderEvents()[0].id);
  page_->commentSelected("checked on the video");
  EXPECT_EQ(storedEvents()[0].comment, "checked on the video");
}

TEST_F(CodeMode, KeyboardShortcutsListEveryCodeKey) {
  const auto bindings = page_->keyBindings();
  auto has = [&](const QString& keys) {
    return std::any_of(bindings.begin(), bindings.end(), [&](const auto& b) { return b.keys == keys; });
  };
  for (const QString& k :
       {"Space", "Left", "Right", "Shift+Left", "Shift+Right", "Del", "Esc", "Ctrl+Z", "R", "H", "D", "B", "O", "N"})
    EXPECT_TRUE(has(k)) << k.toStdString();
}

/// The picture in docs/screenshots/code-mode.png: the window in Code mode on a
/// simulated trial, every proposal accepted by one coder (and every other one
/// by a second coder), the view on the first game learned. Saved only when
/// EIHA_CODE_SCREENSHOT names the file.
class CodeModeScreenshot : public eiha::app::testing::WorkbenchTest {};

TEST_F(CodeModeScreenshot, WindowInCodeMode) {
  const char* file = std::getenv("EIHA_CODE_SCREENSHOT");
  if (!file) GTEST_SKIP() << "set EIHA_CODE_SCREENSHOT=FILE.png to save the picture";
  const int64_t trialId = eiha::app::testing::recordCodeTrial(databasePath_, 2400, 1);
  eiha::app::MainWindow window;
  window.resize(1600, 1000);
  window.setMode(eiha::app::MainWindow::Mode::Code);
  window.show();
  window.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
  CodePage* page = window.codePage();
  page->browser()->refresh(databasePath_);
  ASSERT_TRUE(page->openTrial(databasePath_, trialId)) << page->lastError().toStdString();
  page->setFocus();
  const auto proposals = page->trial()->proposals;
  for (const char* coder : {"bob", "alice"}) {
    page->setCoder(coder);
    for (size_t i = 0; i < proposals.size(); i += coder[0] == 'b' ? 2 : 1) {
      page->setPlayhead((proposals[i].start_ms + proposals[i].end_ms) / 2);
      page->acceptProposal();
    }
  }
  // The view: 50 s up to the first learned marker of alice's criterion (or the trial's first minute).
  int64_t focus = 50'000;
  if (const auto* criterion = page->timeline()->track("criterion"))
    for (const auto& item : criterion->items)
      if (item.point()) {
        focus = item.start_ms;
        break;
      }
  page->timeline()->setVisibleRange(std::max<int64_t>(0, focus - 45'000), focus + 8'000);
  page->setPlayhead(focus + 2'000);
  QTest::keyClick(page, Qt::Key_H);  // an open state event at the playhead
  page->stepFrames(25);
  QApplication::processEvents();
  ASSERT_TRUE(window.grab().save(QString::fromLocal8Bit(file)));
}

TEST_F(CodeMode, ExportToElanAndImportBackAsAnotherCoder) {
  page_->setCoder("alice");
  codeState(Qt::Key_R, 10, 20);
  codeState(Qt::Key_H, 22, 30);
  const QString eaf = directory_.filePath("trial.eaf");
  const auto exported =
      eiha::app::exportTrialFile(page_, databasePath_, trialId_, eiha::app::TrialExportFormat::Eaf, eaf, false);
  ASSERT_TRUE(exported.ok) << exported.message.toStdString();
  // The file references the recorded video by its path.
  QFile file(eaf);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  EXPECT_TRUE(file.readAll().contains("MEDIA_DESCRIPTOR"));
  // Remove alice's events, then import the file: they come back at the same frame times.
  for (const auto& e : page_->coderEvents()) {
    page_->selectEvent(e.id);
    page_->deleteSelected();
  }
  ASSERT_TRUE(storedEvents().empty());
  const auto imported = eiha::app::importAnnotationFile(page_, databasePath_, trialId_, eaf, "alice");
  ASSERT_TRUE(imported.ok) << imported.message.toStdString();
  std::vector<CodedEvent> events;
  for (const auto& e : storedEvents())
    if (e.label == labels::kRobotPeekaboo || e.label == labels::kHumanPeekaboo) events.push_back(e);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].start_ms, frameTimes_[10]);
  EXPECT_EQ(events[0].end_ms, frameTimes_[20]);
  EXPECT_EQ(events[1].start_ms, frameTimes_[22]);
  EXPECT_EQ(events[1].end_ms, frameTimes_[30]);
  // The same file again is refused as a duplicate.
  const auto again = eiha::app::importAnnotationFile(page_, databasePath_, trialId_, eaf, "alice");
  EXPECT_FALSE(again.ok);
  EXPECT_TRUE(again.duplicate) << again.message.toStdString();
}

TEST_F(CodeMode, ExportToBorisAndImportBackAsAnotherCoder) {
  page_->setCoder("alice");
  codeState(Qt::Key_R, 10, 20);
  codeState(Qt::Key_H, 22, 30);
  page_->setPlayhead(frameTimes_[41]);
  key(Qt::Key_N);  // a note (point event) with a comment
  const std::vector<CodedEvent> coded = storedEvents();
  ASSERT_EQ(coded.size(), 3u);
  page_->selectEvent(coded[2].id);
  page_->commentSelected("laughs");
  const QString boris = directory_.filePath("exports/trial.boris");
  ASSERT_TRUE(QDir(directory_.path()).mkpath("exports"));
  const auto exported =
      eiha::app::exportTrialFile(page_, databasePath_, trialId_, eiha::app::TrialExportFormat::Boris, boris, false);
  ASSERT_TRUE(exported.ok) << exported.message.toStdString();
  // The project names the recorded robot camera relative to its own folder, where BORIS looks.
  QFile file(boris);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QJsonObject observation = QJsonDocument::fromJson(file.readAll())
                                      .object()["observations"]
                                      .toObject()[QString("trial-%1").arg(trialId_)]
                                      .toObject();
  const QString media = observation["file"].toObject()["1"].toArray()[0].toString();
  EXPECT_TRUE(QFileInfo(media).isRelative()) << media.toStdString();
  const QString video = eiha::app::testing::recordedVideoPath(databasePath_, trialId_, "robot_camera");
  EXPECT_EQ(QFileInfo(QDir(directory_.filePath("exports")).filePath(media)).canonicalFilePath(),
            QFileInfo(video).canonicalFilePath());

  // Imported as bob: every one of alice's events, at the same frame times, with its comment.
  const auto imported = eiha::app::importAnnotationFile(page_, databasePath_, trialId_, boris, "bob");
  ASSERT_TRUE(imported.ok) << imported.message.toStdString();
  std::vector<CodedEvent> bob;
  for (const auto& e : storedEvents())
    if (e.coder == "bob") bob.push_back(e);
  ASSERT_EQ(bob.size(), 3u);
  std::sort(bob.begin(), bob.end(), [](const CodedEvent& a, const CodedEvent& b) { return a.start_ms < b.start_ms; });
  const std::vector<std::tuple<std::string, int64_t, int64_t, std::string>> expected = {
      {std::string(labels::kRobotPeekaboo), frameTimes_[10], frameTimes_[20], ""},
      {std::string(labels::kHumanPeekaboo), frameTimes_[22], frameTimes_[30], ""},
      {std::string(labels::kNote), frameTimes_[41], frameTimes_[41], "laughs"}};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(bob[i].label, std::get<0>(expected[i]));
    EXPECT_EQ(bob[i].start_ms, std::get<1>(expected[i]));
    EXPECT_EQ(bob[i].end_ms, std::get<2>(expected[i]));
    EXPECT_EQ(bob[i].comment, std::get<3>(expected[i]));
    EXPECT_EQ(bob[i].source, eiha::sessions::CodedEventSource::Imported);
  }
  // alice's own events are untouched.
  std::vector<CodedEvent> alice;
  for (const auto& e : storedEvents())
    if (e.coder == "alice") alice.push_back(e);
  ASSERT_EQ(alice.size(), 3u);
  EXPECT_EQ(alice[2].comment, "laughs");
}

TEST_F(CodeMode, ImportErrorsNameTheFileAndLine) {
  const QString csv = directory_.filePath("bad.csv");
  QFile file(csv);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write("label,start_ms,end_ms\nrobot peek-a-boo turn,100,200\nhuman peek-a-boo turn,soon,300\n");
  file.close();
  const auto outcome = eiha::app::importAnnotationFile(page_, databasePath_, trialId_, csv, "alice");
  EXPECT_FALSE(outcome.ok);
  EXPECT_TRUE(outcome.message.contains("bad.csv") && outcome.message.contains("line 3"))
      << outcome.message.toStdString();
  EXPECT_TRUE(storedEvents().empty());  // nothing of a bad file is imported
}

TEST_F(CodeModeOnPostgresql, TwoDesksSeeEachOthersEventsAndEditsMadeWhileTheServerIsDownAreKept) {
  CodePage other;  // a second desk on the same trial
  const qint64 seen_ms = aliceCodesAndTheOtherWindowSees(other);
  ASSERT_GE(seen_ms, 0) << "the other desk did not show alice's new event within 2 s";
  std::cout << "[ info ] seen by the other desk after " << seen_ms << " ms\n";

  // The server goes away: alice keeps coding, and sees what she codes.
  ASSERT_EQ(server_->stop(), "");
  codeState(Qt::Key_D, 50, 70);
  ASSERT_EQ(page_->coderEvents().size(), 2u);
  EXPECT_EQ(page_->coderEvents()[1].end_ms, frameTimes_[70]);
  EXPECT_EQ(page_->session()->pendingEdits(), 1u);
  // Back: the kept edit is stored within a few resend attempts (one a second), once.
  ASSERT_EQ(server_->start(), "");
  ASSERT_TRUE(QTest::qWaitFor([&] { return page_->session()->pendingEdits() == 0; }, 10000));
  const std::vector<CodedEvent> events = storedEvents();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].label, labels::kRobotDrumming);
  EXPECT_EQ(events[1].start_ms, frameTimes_[50]);
  EXPECT_EQ(events[1].end_ms, frameTimes_[70]);
  EXPECT_EQ(events[1].coder, "alice");
  // Editing it afterwards goes to the stored row.
  page_->selectEvent(page_->coderEvents()[1].id);
  page_->commentSelected("after the outage");
  EXPECT_EQ(storedEvents()[1].comment, "after the outage");
}
