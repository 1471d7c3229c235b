// Code mode, offscreen, on a recorded simulated trial with rendered video:
// frame steps with the keys show the frame OpenCV decodes from the file on its
// own; turns coded with key presses land in the database at the frames' capture
// times; an edge dragged with the mouse; undo and redo; the learning criterion
// from the coder's events; proposed turns accepted and rejected with one key;
// the player's keys; a note's text prompt; the scheme dialog editing a code;
// the coder's name kept across restarts.

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QInputDialog>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QPointer>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QSettings>
#include <QShortcut>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <tuple>

#include "app/runtime/trial_recording.h"
#include "app/runtime/trial_runner.h"
#include "app/workbench/code_interchange.h"
#include "app/workbench/code_page.h"
#include "app/workbench/code_scheme_dialog.h"
#include "app/workbench/code_session.h"
#include "app/workbench/code_shortcuts_dialog.h"
#include "app/workbench/link_video_dialog.h"
#include "app/workbench/live_trial_controller.h"
#include "app/workbench/main_window.h"
#include "app/workbench/run_page.h"
#include "app/workbench/session_browser.h"
#include "app/workbench/trial_controls.h"
#include "app/workbench/trial_setup_panel.h"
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
  /// Expects `e` to be a `label` event from frame `from` to frame `to` (capture times).
  void expectEvent(const CodedEvent& e, std::string_view label, int from, int to) {
    EXPECT_EQ(e.label, label);
    EXPECT_EQ(e.start_ms, frameTimes_[size_t(from)]);
    EXPECT_EQ(e.end_ms, frameTimes_[size_t(to)]);
  }
  /// The open note prompt, active with the keyboard focus in its text field (nullptr when none is shown).
  QInputDialog* notePrompt() {
    for (auto* dialog : page_->findChildren<QInputDialog*>(QStringLiteral("notePrompt")))
      if (dialog->isVisible()) {
        // (QWindow::isActive() holds for a dialog of the active window already: wait for the focus itself.)
        dialog->activateWindow();
        if (!QTest::qWaitFor([dialog] { return QGuiApplication::focusWindow() == dialog->windowHandle(); }))
          ADD_FAILURE() << "the note prompt did not get the keyboard";
        if (auto* edit = dialog->findChild<QLineEdit*>()) edit->setFocus();
        return dialog;
      }
    return nullptr;
  }
  /// Types `text` into the open note prompt and presses Enter.
  void answerNote(const QString& text) {
    QInputDialog* prompt = notePrompt();
    ASSERT_NE(prompt, nullptr);
    auto* edit = prompt->findChild<QLineEdit*>();
    ASSERT_NE(edit, nullptr);
    QTest::keyClicks(edit, text);
    QTest::keyClick(edit, Qt::Key_Return);
    EXPECT_EQ(notePrompt(), nullptr);
    keysToThePage();
  }
  /// The page's window gets the keyboard back (a window manager's part when a dialog closes).
  void keysToThePage() {
    page_->activateWindow();
    EXPECT_TRUE(QTest::qWaitFor([this] { return QGuiApplication::focusWindow() == page_->windowHandle(); }));
    page_->setFocus();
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

/// Writes `bytes` to the file at `path`; false if it cannot.
bool writeFile(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
}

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
  key(Qt::Key_N);  // a note: a point event, with its text
  answerNote("looks at the drum");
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
  EXPECT_EQ(events[3].comment, "looks at the drum");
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

TEST_F(CodeMode, ExportToElanAndImportBackKeepsTheCoderAndAFileWithoutCodersImportsAsTheCurrentOne) {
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
  // The file's tiers name their coder (ANNOTATOR="alice"): imported by bob, they stay alice's.
  ASSERT_TRUE(file.seek(0));
  QByteArray text = file.readAll();
  file.close();
  ASSERT_TRUE(text.contains("ANNOTATOR=\"alice\""));
  // Tiers without an annotator (as another coder's ELAN file may have) become the importing coder's.
  text.replace("ANNOTATOR=\"alice\"", "");
  const QString anonymous = directory_.filePath("anonymous.eaf");
  ASSERT_TRUE(writeFile(anonymous, text));
  const auto asBob = eiha::app::importAnnotationFile(page_, databasePath_, trialId_, anonymous, "bob");
  ASSERT_TRUE(asBob.ok) << asBob.message.toStdString();
  std::vector<CodedEvent> bobs, alices;
  for (const auto& e : storedEvents()) (e.coder == "bob" ? bobs : alices).push_back(e);
  ASSERT_EQ(bobs.size(), 2u);
  EXPECT_EQ(alices.size(), 2u);
  expectEvent(bobs[0], labels::kRobotPeekaboo, 10, 20);
  expectEvent(bobs[1], labels::kHumanPeekaboo, 22, 30);
  for (const auto& e : bobs) EXPECT_EQ(e.source, eiha::sessions::CodedEventSource::Imported);
}

TEST_F(CodeMode, PlayerKeysPlaySpeedJumpToEventEdgesAndSelectTracks) {
  page_->setCoder("alice");
  // Events at hand-picked times (not frame times), stored through a connection of the test's own.
  {
    eiha::sessions::Database database;
    eiha::sessions::StoreOptions options;
    options.recoverInterrupted = false;
    database.openOrThrow(databasePath_.toStdString(), options);
    eiha::sessions::CodingDao store(database);
    auto add = [&](std::string_view label, int64_t start, int64_t end) {
      CodedEvent e;
      e.trialId = trialId_;
      e.coder = "alice";
      e.label = std::string(label);
      e.start_ms = start;
      e.end_ms = end;
      store.insertEvent(e);
    };
    add(labels::kRobotPeekaboo, 1'234, 2'500);
    add(labels::kNote, 7'000, 7'000);
    add(labels::kHumanDrumming, 9'100, 9'900);
  }
  ASSERT_TRUE(page_->openTrial(databasePath_, trialId_)) << page_->lastError().toStdString();
  page_->setFocus();
  ASSERT_EQ(page_->timeline()->selectedTrack(), QStringLiteral("coder:alice"));

  // Ctrl+Right / Ctrl+Left: every start and end of the selected track, in order, then no farther.
  page_->setPlayhead(0);
  for (int64_t edge : {1'234, 2'500, 7'000, 9'100, 9'900}) {
    key(Qt::Key_Right, Qt::ControlModifier);
    EXPECT_EQ(page_->playhead(), edge);
  }
  key(Qt::Key_Right, Qt::ControlModifier);
  EXPECT_EQ(page_->playhead(), 9'900);
  for (int64_t edge : {9'100, 7'000, 2'500, 1'234}) {
    key(Qt::Key_Left, Qt::ControlModifier);
    EXPECT_EQ(page_->playhead(), edge);
  }
  key(Qt::Key_Left, Qt::ControlModifier);
  EXPECT_EQ(page_->playhead(), 1'234);
  page_->setPlayhead(8'000);  // between edges
  key(Qt::Key_Left, Qt::ControlModifier);
  EXPECT_EQ(page_->playhead(), 7'000);

  // Up / Down: the track above the coder's is the proposed turns, below it the criterion.
  key(Qt::Key_Up);
  EXPECT_EQ(page_->timeline()->selectedTrack(), QStringLiteral("proposed"));
  key(Qt::Key_Down);
  EXPECT_EQ(page_->timeline()->selectedTrack(), QStringLiteral("coder:alice"));
  key(Qt::Key_Down);
  EXPECT_EQ(page_->timeline()->selectedTrack(), QStringLiteral("criterion"));
  key(Qt::Key_Down);  // the last track: stays
  EXPECT_EQ(page_->timeline()->selectedTrack(), QStringLiteral("criterion"));

  // [ and ]: 1x down to 0.5x and 0.25x, no slower; up to 4x, no faster.
  EXPECT_EQ(page_->speed(), 1.0);
  for (double expected : {0.5, 0.25, 0.25}) {
    key(Qt::Key_BracketLeft);
    EXPECT_EQ(page_->speed(), expected);
  }
  for (double expected : {0.5, 1.0, 2.0, 4.0, 4.0}) {
    key(Qt::Key_BracketRight);
    EXPECT_EQ(page_->speed(), expected);
  }

  // Space plays (the playhead moves on), Space again pauses (it stays).
  page_->setPlayhead(frameTimes_[10]);
  key(Qt::Key_Space);
  EXPECT_TRUE(page_->playing());
  ASSERT_TRUE(QTest::qWaitFor([&] { return page_->playhead() > frameTimes_[12]; }, 5000));
  key(Qt::Key_Space);
  EXPECT_FALSE(page_->playing());
  const int64_t paused = page_->playhead();
  QTest::qWait(100);
  EXPECT_EQ(page_->playhead(), paused);
}

TEST_F(CodeMode, TheNoteKeyAsksForTheTextAndEscCodesNothing) {
  page_->setCoder("alice");
  page_->setPlayhead(frameTimes_[40]);
  key(Qt::Key_N);
  QInputDialog* prompt = notePrompt();
  ASSERT_NE(prompt, nullptr);
  EXPECT_TRUE(prompt->labelText().contains(eiha::widgets::formatTime_ms(frameTimes_[40])))
      << prompt->labelText().toStdString();
  QTest::keyClick(prompt, Qt::Key_Escape);
  EXPECT_EQ(notePrompt(), nullptr);
  EXPECT_TRUE(storedEvents().empty());
  keysToThePage();
  // Answered: stored at the time of the key press with its text, even if the playhead moved since.
  key(Qt::Key_N);
  page_->setPlayhead(frameTimes_[60]);
  answerNote("partner laughs");
  const auto events = storedEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].label, labels::kNote);
  EXPECT_EQ(events[0].start_ms, frameTimes_[40]);
  EXPECT_EQ(events[0].end_ms, frameTimes_[40]);
  EXPECT_EQ(events[0].comment, "partner laughs");
  // Undone like any coded event.
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(storedEvents().empty());
}

TEST_F(CodeMode, SchemeDialogEditsACodeAndItsNewKeyCodesTheNewName) {
  page_->setCoder("alice");
  const std::string other(labels::kOtherRobotAction);
  int64_t otherId = 0;
  for (const auto& c : page_->scheme())
    if (c.name == other) otherId = c.id;
  ASSERT_NE(otherId, 0);
  // In the dialog (as Coding scheme... opens it): the O code becomes "robot waves", key W, a point code.
  eiha::app::CodeSchemeDialog dialog(page_->scheme(), page_->reservedKeys());
  QTableWidget* table = dialog.table();
  int row = -1;
  for (int r = 0; r < table->rowCount(); ++r)
    if (table->item(r, 1)->text().toStdString() == other) row = r;
  ASSERT_GE(row, 0);
  // Space is a Code mode key: refused, the dialog stays open and says why.
  table->item(row, 0)->setText("Space");
  dialog.accept();
  EXPECT_EQ(dialog.result(), QDialog::Rejected);
  EXPECT_TRUE(dialog.problem().contains("Space") && dialog.problem().contains("Play / pause"))
      << dialog.problem().toStdString();
  table->item(row, 0)->setText("W");
  table->item(row, 1)->setText("robot waves");
  auto* kind = qobject_cast<QComboBox*>(table->cellWidget(row, 2));
  ASSERT_NE(kind, nullptr);
  kind->setCurrentIndex(1);  // point
  dialog.accept();
  ASSERT_EQ(dialog.result(), QDialog::Accepted) << dialog.problem().toStdString();
  page_->setScheme(dialog.codes());
  ASSERT_TRUE(page_->lastError().isEmpty()) << page_->lastError().toStdString();
  // Stored under the same id, read back through a connection of the test's own.
  {
    eiha::sessions::Database database;
    eiha::sessions::StoreOptions options;
    options.recoverInterrupted = false;
    database.openOrThrow(databasePath_.toStdString(), options);
    bool found = false;
    for (const auto& c : eiha::sessions::CodingDao(database).codes("code-study"))
      if (c.id == otherId) {
        found = true;
        EXPECT_EQ(c.name, "robot waves");
        EXPECT_EQ(c.key, "W");
        EXPECT_EQ(c.kind, eiha::sessions::CodeKind::Point);
      }
    EXPECT_TRUE(found);
  }
  // W codes the new name at once (a point); O codes nothing any more.
  page_->setPlayhead(frameTimes_[30]);
  key(Qt::Key_O);
  EXPECT_FALSE(page_->openCode());
  key(Qt::Key_W);
  const auto events = storedEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].label, "robot waves");
  EXPECT_EQ(events[0].start_ms, frameTimes_[30]);
  EXPECT_EQ(events[0].end_ms, frameTimes_[30]);
}

TEST_F(CodeMode, TheCoderNameIsRememberedAcrossRestarts) {
  page_->setCoder("dora");
  delete page_;
  // Written to the settings file (a temporary folder's INI file here), not only kept in memory.
  const QString file = QSettings().fileName();
  ASSERT_TRUE(file.startsWith(directory_.path())) << file.toStdString();
  QFile ini(file);
  ASSERT_TRUE(ini.open(QIODevice::ReadOnly)) << file.toStdString();
  EXPECT_TRUE(ini.readAll().contains("coder=dora"));
  page_ = new CodePage;
  EXPECT_EQ(page_->coder(), QStringLiteral("dora"));
  ASSERT_TRUE(page_->openTrial(databasePath_, trialId_)) << page_->lastError().toStdString();
  EXPECT_EQ(page_->coder(), QStringLiteral("dora"));
  EXPECT_NE(page_->timeline()->track("coder:dora"), nullptr);
}

TEST_F(CodeMode, ExportToBorisAndImportBackAsAnotherCoder) {
  page_->setCoder("alice");
  codeState(Qt::Key_R, 10, 20);
  codeState(Qt::Key_H, 22, 30);
  page_->setPlayhead(frameTimes_[41]);
  key(Qt::Key_N);  // a note (point event): its text becomes the event's comment
  answerNote("laughs");
  const std::vector<CodedEvent> coded = storedEvents();
  ASSERT_EQ(coded.size(), 3u);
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
  ASSERT_TRUE(writeFile(csv, "label,start_ms,end_ms\nrobot peek-a-boo turn,100,200\nhuman peek-a-boo turn,soon,300\n"));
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

namespace {

/// The window in Code mode on a recorded 20 s trial (the study in databasePath_).
class CodeWindow : public eiha::app::testing::WorkbenchTest {
 protected:
  void SetUp() override {
    WorkbenchTest::SetUp();
    // The window's default study (read at start) in the temporary folder, not the user's.
    qputenv("XDG_DATA_HOME", directory_.filePath("xdg").toLocal8Bit());
    trialId_ = eiha::app::testing::recordCodeTrial(databasePath_, 200);
    window_ = std::make_unique<eiha::app::MainWindow>();
    window_->resize(1600, 1000);
    window_->runPage()->setup()->setDatabasePath(directory_.filePath("live.sqlite"));
    window_->setMode(eiha::app::MainWindow::Mode::Code);
    window_->show();
    window_->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    code_ = window_->codePage();
    ASSERT_TRUE(code_->openTrial(databasePath_, trialId_)) << code_->lastError().toStdString();
    code_->setFocus();
  }
  void TearDown() override {
    window_.reset();
    qunsetenv("XDG_DATA_HOME");
  }

  std::vector<eiha::sessions::VideoLink> storedLinks() {
    eiha::sessions::Database database;
    eiha::sessions::StoreOptions options;
    options.recoverInterrupted = false;
    database.openOrThrow(databasePath_.toStdString(), options);
    return eiha::sessions::CodingDao(database).videoLinks(trialId_);
  }
  QAction* action(const char* name) { return window_->findChild<QAction*>(QString::fromLatin1(name)); }
  /// Trial > Link external video..., filled in and confirmed with its Link button; the dialog (gone if it linked).
  QPointer<eiha::app::LinkVideoDialog> linkThroughTheMenu(const QString& path, int offset_ms) {
    QAction* link = action("linkVideoAction");
    EXPECT_TRUE(link && link->isEnabled());
    if (!link) return nullptr;
    link->trigger();
    QPointer<eiha::app::LinkVideoDialog> dialog;
    for (auto* d : window_->findChildren<eiha::app::LinkVideoDialog*>())
      if (d->isVisible()) dialog = d;  // (an earlier one may wait for its deletion)
    EXPECT_TRUE(dialog && dialog->isVisible());
    if (!dialog) return nullptr;
    dialog->pathEdit()->setText(path);
    dialog->offsetBox()->setValue(offset_ms);
    dialog->labelEdit()->setText("room camera");
    QTest::mouseClick(dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok), Qt::LeftButton);
    QApplication::processEvents();
    return dialog && dialog->isVisible() ? dialog : nullptr;
  }

  int64_t trialId_ = 0;
  std::unique_ptr<eiha::app::MainWindow> window_;
  CodePage* code_ = nullptr;
};

/// The cells of the first column of every table of a Markdown file, split into
/// single keys (" / ", ", " and " or " separate them), lower-cased.
QSet<QString> keysOfMarkdownTables(const QString& path) {
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::ReadOnly | QIODevice::Text)) << path.toStdString();
  QSet<QString> keys;
  for (const QString& line : QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'))) {
    if (!line.startsWith(QLatin1Char('|'))) continue;
    const QString cell = line.section(QLatin1Char('|'), 1, 1).trimmed();
    for (const QString& k : cell.split(QRegularExpression(QStringLiteral(" / |, | or ")), Qt::SkipEmptyParts))
      keys.insert(k.trimmed().toLower());
  }
  return keys;
}

/// The single keys of a binding's keys text ("Return, Enter", "Wheel / Shift+wheel").
QStringList singleKeys(const QString& keys) {
  return keys.split(QRegularExpression(QStringLiteral(" / |, ")), Qt::SkipEmptyParts);
}

}  // namespace

TEST_F(CodeWindow, ExternalVideoLinkedFromTheTrialMenuIsAlignedWithAltArrowsAndKeptAfterReopening) {
  const QString video = QStringLiteral(EIHA_TEST_DATA_DIR "/video/Megamind.avi");
  const std::vector<cv::Mat> decoded = decodeAll(video);
  ASSERT_GT(decoded.size(), 100u);
  const double fps = cv::VideoCapture(video.toStdString()).get(cv::CAP_PROP_FPS);
  ASSERT_GT(fps, 1.0);
  const int64_t frame_ms = std::llround(1000.0 / fps);  // one shift of Alt+Right

  EXPECT_FALSE(action("unlinkVideoAction")->isEnabled());
  window_->setMode(eiha::app::MainWindow::Mode::Explore);  // linking brings the Code mode back
  ASSERT_EQ(linkThroughTheMenu(video, 1500), nullptr);
  EXPECT_EQ(window_->mode(), eiha::app::MainWindow::Mode::Code);
  EXPECT_TRUE(action("unlinkVideoAction")->isEnabled());
  auto links = storedLinks();
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(links[0].offset_ms, 1500);
  EXPECT_EQ(links[0].label, "room camera");
  EXPECT_EQ(QString::fromStdString(links[0].path), QFileInfo(video).absoluteFilePath());

  // Aligned one frame later with Alt+Right, stored at once.
  window_->activateWindow();  // back from the dialog (a window manager's part)
  ASSERT_TRUE(QTest::qWaitFor([this] { return QGuiApplication::focusWindow() == window_->windowHandle(); }));
  code_->setFocus();
  QTest::keyClick(code_, Qt::Key_Right, Qt::AltModifier);
  const int64_t offset = 1500 + frame_ms;
  links = storedLinks();
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(links[0].offset_ms, offset);

  // Reopened (as after a restart): the stored offset, and at trial time t the
  // frame OpenCV decodes at video time t - offset (mid-frame, so no rounding decides).
  window_ = std::make_unique<eiha::app::MainWindow>();
  window_->setMode(eiha::app::MainWindow::Mode::Code);
  window_->show();
  code_ = window_->codePage();
  ASSERT_TRUE(code_->openTrial(databasePath_, trialId_)) << code_->lastError().toStdString();
  ASSERT_TRUE(code_->externalLink());
  EXPECT_EQ(code_->externalLink()->offset_ms, offset);
  auto* external = code_->player(CodePage::VideoLayout::External);
  ASSERT_TRUE(external->hasVideo());
  for (int k : {0, 50, 137}) {
    const int64_t t = offset + std::llround((k + 0.5) * 1000.0 / fps);
    code_->setPlayhead(t);
    ASSERT_EQ(external->shownFrame(), k) << "trial time " << t;
    EXPECT_EQ(maxDifference(external->image(), decoded[size_t(k)]), 0) << "frame " << k;
  }

  // Linking again starts from the stored link.
  action("linkVideoAction")->trigger();
  eiha::app::LinkVideoDialog* again = nullptr;
  for (auto* d : window_->findChildren<eiha::app::LinkVideoDialog*>())
    if (d->isVisible()) again = d;
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(again->pathEdit()->text(), QFileInfo(video).absoluteFilePath());
  EXPECT_EQ(again->offsetBox()->value(), offset);
  EXPECT_EQ(again->labelEdit()->text(), QStringLiteral("room camera"));
  again->reject();

  // Trial > Remove external video link: gone from the store and the view; the file stays.
  action("unlinkVideoAction")->trigger();
  EXPECT_TRUE(storedLinks().empty());
  EXPECT_FALSE(external->hasVideo());
  EXPECT_FALSE(action("unlinkVideoAction")->isEnabled());
  EXPECT_TRUE(QFileInfo::exists(video));
}

TEST_F(CodeWindow, LinkingAFileThatIsNoVideoNamesTheFileAndStoresNothing) {
  const QString text = directory_.filePath("notes.txt");
  ASSERT_TRUE(writeFile(text, "not a video\n"));
  for (const QString& path : {text, directory_.filePath("missing.mp4")}) {
    QPointer<eiha::app::LinkVideoDialog> dialog = linkThroughTheMenu(path, 0);
    ASSERT_TRUE(dialog) << "the dialog closed on " << path.toStdString();
    EXPECT_TRUE(dialog->problem().contains(path)) << dialog->problem().toStdString();
    EXPECT_GE(dialog->height(), dialog->heightForWidth(dialog->width()));  // the reason shown whole
    dialog->reject();
    EXPECT_TRUE(storedLinks().empty());
    EXPECT_FALSE(code_->externalLink());
  }
}

TEST_F(CodeWindow, SpaceIsPauseInRunModeAndPlayPauseInCodeMode) {
  auto* controller = window_->trialController();
  QSignalSpy started(controller, &eiha::app::LiveTrialController::trialStarted);
  QSignalSpy finished(controller, &eiha::app::LiveTrialController::trialFinished);
  window_->runPage()->controls()->setSpeed(1.0);
  window_->runPage()->controls()->startAction()->trigger();
  ASSERT_TRUE(started.count() > 0 || started.wait(30000));
  ASSERT_TRUE(controller->isRunning());
  // Code mode: Space plays and pauses the video; the live trial goes on.
  code_->setFocus();
  QTest::keyClick(code_, Qt::Key_Space);
  EXPECT_TRUE(code_->playing());
  EXPECT_FALSE(controller->isPaused());
  QTest::keyClick(code_, Qt::Key_Space);
  EXPECT_FALSE(code_->playing());
  EXPECT_FALSE(controller->isPaused());
  // Run mode: Space pauses and resumes the trial.
  window_->setMode(eiha::app::MainWindow::Mode::Run);
  window_->runPage()->setFocus();
  QTest::keyClick(window_->runPage(), Qt::Key_Space);
  EXPECT_TRUE(controller->isPaused());
  EXPECT_FALSE(code_->playing());
  QTest::keyClick(window_->runPage(), Qt::Key_Space);
  EXPECT_FALSE(controller->isPaused());
  controller->stop();
  ASSERT_TRUE(finished.count() > 0 || finished.wait(30000));
}

TEST_F(CodeWindow, ShortcutsDialogShowsEveryKeyOfTheWindowAndTheDocsListEveryKeyOfTheDialog) {
  window_->setMode(eiha::app::MainWindow::Mode::Run);  // Space belongs to Pause here
  // Every shortcut anywhere in the window, found on its own.
  QSet<QString> keys;
  for (QAction* a : window_->findChildren<QAction*>())
    for (const QKeySequence& k : a->shortcuts()) keys.insert(k.toString(QKeySequence::NativeText));
  for (QShortcut* s : window_->findChildren<QShortcut*>()) keys.insert(s->key().toString(QKeySequence::NativeText));
  for (const char* k : {"F5", "Space", "Shift+F5", "Ctrl+1", "Ctrl+5", "Ctrl+F1", "Ctrl+F4", "Ctrl+/", "Esc", "Left",
                        "Alt+Right", "Ctrl+Z", "R", "N"})
    EXPECT_TRUE(keys.contains(k)) << k;
  // Help > Keyboard shortcuts (Ctrl+/).
  QTest::keyClick(window_.get(), Qt::Key_Slash, Qt::ControlModifier);
  auto* dialog = window_->findChild<eiha::app::KeyboardShortcutsDialog*>();
  ASSERT_TRUE(dialog && dialog->isVisible());
  QSet<QString> shown;
  bool emergencyStop = false;
  for (int row = 0; row < dialog->table()->rowCount(); ++row) {
    for (const QString& k : singleKeys(dialog->table()->item(row, 1)->text())) shown.insert(k);
    emergencyStop |= dialog->table()->item(row, 0)->text() == "Run mode" &&
                     dialog->table()->item(row, 1)->text() == "Esc" &&
                     dialog->table()->item(row, 2)->text().contains("Emergency stop");
  }
  EXPECT_TRUE(emergencyStop);
  for (const QString& k : keys) EXPECT_TRUE(shown.contains(k)) << "not in the dialog: " << k.toStdString();
  // Every key of the dialog is in a key table of docs/workbench.md.
  const QSet<QString> documented = keysOfMarkdownTables(QStringLiteral(EIHA_SOURCE_DIR "/docs/workbench.md"));
  for (int row = 0; row < dialog->table()->rowCount(); ++row)
    for (const QString& k : singleKeys(dialog->table()->item(row, 1)->text()))
      EXPECT_TRUE(documented.contains(k.toLower())) << "not in docs/workbench.md: " << k.toStdString() << " ("
                                                    << dialog->table()->item(row, 2)->text().toStdString() << ")";
}

TEST_F(CodeWindow, CodingSchemeRefusesTheWindowsKeysNamingWhatTheyDo) {
  struct Taken {
    const char* key;
    const char* what;
  };
  for (const Taken& t :
       {Taken{"F5", "Start"}, Taken{"Shift+F5", "Stop"}, Taken{"Ctrl+3", "Speed 5x"}, Taken{"Ctrl+F2", "Explore mode"},
        Taken{"Ctrl+/", "Keyboard shortcuts"}, Taken{"Esc", "Cancel the open state event"},
        Taken{"Space", "Play / pause"}, Taken{"Alt+T", "Trial menu"}}) {
    eiha::app::CodeSchemeDialog dialog(code_->scheme(), code_->reservedKeys());
    dialog.table()->item(0, 0)->setText(t.key);
    dialog.accept();
    EXPECT_EQ(dialog.result(), QDialog::Rejected) << t.key;
    EXPECT_TRUE(dialog.problem().contains(t.key) && dialog.problem().contains(t.what))
        << t.key << ": " << dialog.problem().toStdString();
  }
  // A free key is taken.
  eiha::app::CodeSchemeDialog dialog(code_->scheme(), code_->reservedKeys());
  dialog.table()->item(0, 0)->setText("P");
  dialog.accept();
  EXPECT_EQ(dialog.result(), QDialog::Accepted) << dialog.problem().toStdString();
}

class CodeInterrupted : public eiha::app::testing::WorkbenchTest {};

TEST_F(CodeInterrupted, AnInterruptedTrialOpensWithItsVideoLogAndCodedEvents) {
  // 120 steps (12 s) recorded with video, then the recorder goes while the trial runs.
  int64_t trialId = 0;
  {
    eiha::app::TrialRunnerConfig config;
    config.seed = 5;
    config.study = "code-study";
    eiha::app::TrialRunner trial(config);
    auto recorder = eiha::app::makeTrialRecorder(databasePath_.toStdString(), /*waitForVideo=*/true);
    auto* recording = dynamic_cast<eiha::app::TrialRecording*>(recorder.get());
    ASSERT_NE(recording, nullptr);
    trial.addObserver(recorder.get());
    trial.setRenderImages(true);
    for (int i = 0; i < 120; ++i) ASSERT_TRUE(trial.stepFrame());
    ASSERT_TRUE(recording->flush());
    trialId = *recording->trialId();
    recorder.reset();
  }
  ASSERT_EQ(trialRow(trialId).status, "interrupted");
  {
    eiha::sessions::Database database;
    eiha::sessions::StoreOptions options;
    options.recoverInterrupted = false;
    database.openOrThrow(databasePath_.toStdString(), options);
    CodedEvent e;
    e.trialId = trialId;
    e.coder = "erin";
    e.label = std::string(labels::kRobotPeekaboo);
    e.start_ms = 2'000;
    e.end_ms = 3'500;
    eiha::sessions::CodingDao(database).insertEvent(e);
  }
  CodePage page;
  page.resize(1400, 900);
  page.show();
  ASSERT_TRUE(page.openTrial(databasePath_, trialId)) << page.lastError().toStdString();
  EXPECT_EQ(page.trial()->trial.status, "interrupted");
  // The robot camera's video: its frames, shown at the playhead.
  auto* robot = page.player(CodePage::VideoLayout::RobotCamera);
  ASSERT_TRUE(robot->hasVideo());
  EXPECT_GE(robot->frameCount(), 100);
  page.setPlayhead(5'000);
  ASSERT_TRUE(robot->shownFrame());
  EXPECT_FALSE(robot->image().isNull());
  // The robot's logged actions and the coded event.
  const auto* actions = page.timeline()->track("actions");
  ASSERT_NE(actions, nullptr);
  EXPECT_FALSE(actions->items.empty());
  const auto* erin = page.timeline()->track("coder:erin");
  ASSERT_NE(erin, nullptr);
  ASSERT_EQ(erin->items.size(), 1u);
  EXPECT_EQ(erin->items[0].start_ms, 2'000);
  EXPECT_EQ(erin->items[0].end_ms, 3'500);
}

class CodeLinkVideoCommand : public eiha::app::testing::WorkbenchTest {
 protected:
  /// Runs `eiha link-video --db <study> ARGS...`; (exit code, stdout, stderr).
  std::tuple<int, QString, QString> run(const QStringList& args) {
    QProcess eiha;
    eiha.start(QStringLiteral(EIHA_BINARY_DIR "/app/eiha"), QStringList{"link-video", "--db", databasePath_} + args);
    if (!eiha.waitForFinished(60'000)) ADD_FAILURE() << "eiha link-video did not finish";
    return {eiha.exitCode(), QString::fromUtf8(eiha.readAllStandardOutput()),
            QString::fromUtf8(eiha.readAllStandardError())};
  }
  std::vector<eiha::sessions::VideoLink> storedLinks(int64_t trialId) {
    eiha::sessions::Database database;
    eiha::sessions::StoreOptions options;
    options.recoverInterrupted = false;
    database.openOrThrow(databasePath_.toStdString(), options);
    return eiha::sessions::CodingDao(database).videoLinks(trialId);
  }
};

TEST_F(CodeLinkVideoCommand, LinksListsReplacesAndRemovesAndNamesAFileItCannotRead) {
  const int64_t trialId = eiha::app::testing::recordCodeTrial(databasePath_, 30);
  const QString trial = QString::number(trialId);
  const QString video = QStringLiteral(EIHA_TEST_DATA_DIR "/video/Megamind.avi");
  auto [code, out, err] = run({"--trial", trial, "--offset-ms=-250", "--label", "room camera", video});
  ASSERT_EQ(code, 0) << err.toStdString();
  auto links = storedLinks(trialId);
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(QString::fromStdString(links[0].path), video);
  EXPECT_EQ(links[0].offset_ms, -250);
  EXPECT_EQ(links[0].label, "room camera");
  // Listed.
  std::tie(code, out, err) = run({"--trial", trial});
  EXPECT_EQ(code, 0);
  EXPECT_TRUE(out.contains(video) && out.contains("-250") && out.contains("room camera")) << out.toStdString();
  // A file that is no video: refused naming it, the link as it was.
  const QString text = directory_.filePath("notes.txt");
  ASSERT_TRUE(writeFile(text, "not a video\n"));
  std::tie(code, out, err) = run({"--trial", trial, text});
  EXPECT_EQ(code, 1);
  EXPECT_TRUE(err.contains(text)) << err.toStdString();
  links = storedLinks(trialId);
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(links[0].offset_ms, -250);
  // Linking again replaces the link; the Code mode shows it at its offset.
  std::tie(code, out, err) = run({"--trial", trial, "--offset-ms", "400", video});
  ASSERT_EQ(code, 0) << err.toStdString();
  links = storedLinks(trialId);
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(links[0].offset_ms, 400);
  {
    CodePage page;
    ASSERT_TRUE(page.openTrial(databasePath_, trialId)) << page.lastError().toStdString();
    ASSERT_TRUE(page.externalLink());
    EXPECT_EQ(page.player(CodePage::VideoLayout::External)->offset(), 400);
    EXPECT_TRUE(page.player(CodePage::VideoLayout::External)->hasVideo());
  }
  // Removed; the file stays.
  std::tie(code, out, err) = run({"--trial", trial, "--remove"});
  EXPECT_EQ(code, 0) << err.toStdString();
  EXPECT_TRUE(storedLinks(trialId).empty());
  EXPECT_TRUE(QFileInfo::exists(video));
  // An unknown trial is named.
  std::tie(code, out, err) = run({"--trial", "999", video});
  EXPECT_NE(code, 0);
  EXPECT_TRUE(err.contains("999")) << err.toStdString();
}
