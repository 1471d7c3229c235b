#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QString>
#include <QWidget>

#include "app/workbench/code_trial.h"
#include "app/workbench/key_binding.h"
#include "sessions/coding_dao.h"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QSplitter;
class QTimer;
class QUndoStack;

namespace eiha::widgets {
class CodingTimeline;
class VideoPlayerView;
}  // namespace eiha::widgets

namespace eiha::app {

class CodeSession;
class CodeVideoSource;
class SessionBrowser;

/// The Code mode: a recorded trial's videos (robot and scene camera side by
/// side or one at a time, and linked external videos) over a timeline of the
/// robot's log, the proposed turns and every coder's coded events. The coder
/// codes with one key per code of the study's scheme at the playhead (a state
/// code's key starts and stops it), drags edges on the timeline, deletes,
/// relabels, comments; every change is an undoable command written to the
/// database at once. The learning criterion is computed from the coder's own
/// events as they change. GUI thread only.
class CodePage : public QWidget {
  Q_OBJECT
 public:
  enum class VideoLayout { SideBySide = 0, RobotCamera = 1, SceneCamera = 2, External = 3 };

  explicit CodePage(QWidget* parent = nullptr);
  ~CodePage() override;

  /// Opens a trial of the study database; false (with the reason shown and in lastError()) on failure.
  bool openTrial(const QString& databasePath, qint64 trialId);
  qint64 trialId() const { return trial_ ? trial_->trial.id : 0; }
  const QString& lastError() const { return lastError_; }
  const CodeTrial* trial() const { return trial_.get(); }

  /// The coder whose events the keys create and edit (remembered in the settings).
  void setCoder(const QString& name);
  QString coder() const;
  void setBlindCoding(bool blind);
  bool blindCoding() const;
  void setVideoLayout(VideoLayout layout);

  /// Trial time of the playhead (ms).
  int64_t playhead() const { return playhead_ms_; }
  void setPlayhead(int64_t t_ms);
  /// The frame times stepping goes by: the shown primary video's (trial clock), else 100 ms steps.
  const std::vector<int64_t>& stepTimes() const { return stepTimes_ms_; }
  void stepFrames(int frames);
  void stepSeconds(double seconds);
  void setPlaying(bool playing);
  bool playing() const { return playing_; }
  void setSpeed(double factor);  ///< 0.25 .. 4
  double speed() const { return speed_; }
  /// Moves the playhead to the next (+1) or previous (-1) event edge of the selected track.
  void jumpToEvent(int direction);

  // Coding at the playhead.
  /// Presses the code's key: a point code is stored at the playhead; a state code opens, or closes and is stored.
  void pressCode(const QString& name);
  /// Esc: drops the open state event.
  void cancelOpenEvent();
  std::optional<QString> openCode() const { return openCode_; }
  void deleteSelected();
  void relabelSelected(const QString& label);
  void commentSelected(const QString& comment);
  /// Selects one of the coder's events by handle (nullopt = none).
  void selectEvent(std::optional<int64_t> handle);
  std::optional<int64_t> selectedEvent() const;
  /// Accepts (into the coder's track) or rejects the proposal under the playhead; false if none.
  bool acceptProposal();
  bool rejectProposal();
  /// Proposals still open (neither accepted nor rejected), by index into trial()->proposals.
  std::vector<size_t> openProposals() const;

  /// The coder's events (handles as ids), by start.
  std::vector<sessions::CodedEvent> coderEvents() const;
  const std::vector<sessions::Code>& scheme() const { return scheme_; }
  void setScheme(std::vector<sessions::Code> codes);
  /// The criterion's summary line ("peek-a-boo: run 2 of 3 · drumming: learned at 01:02.300").
  QString criterionText() const;

  /// The study's trials; activating one (double click, Enter) opens it here.
  SessionBrowser* browser() const { return browser_; }
  QUndoStack* undoStack() const { return undo_; }
  widgets::CodingTimeline* timeline() const { return timeline_; }
  widgets::VideoPlayerView* player(VideoLayout which) const;
  CodeSession* session() const { return session_.get(); }
  /// Every key of the mode, for the Help > Keyboard shortcuts dialog.
  std::vector<KeyBinding> keyBindings() const;
  /// Keys the window around the mode uses (Start, Pause, mode keys, menus...): the
  /// coding scheme dialog refuses them as code keys, naming what they do.
  void setWindowKeys(std::vector<KeyBinding> keys) { windowKeys_ = std::move(keys); }
  /// Keys a code may not take: the mode's own and the window's (setWindowKeys).
  std::vector<KeyBinding> reservedKeys() const;
  /// Shows the coding scheme dialog (modal).
  void editScheme();
  /// Links an external video to the open trial (replacing its link, if any) at
  /// `offset_ms` (trial time of the video's time 0) and shows it; false, with
  /// lastError() naming the file, when it cannot be opened (nothing is stored then).
  bool linkVideo(const QString& path, int64_t offset_ms = 0, const QString& label = {});
  /// Removes the open trial's external video link (the file stays); false if there is none.
  bool unlinkVideo();
  /// The open trial's external video link (shown or not: its file may be missing).
  const std::optional<sessions::VideoLink>& externalLink() const { return externalLink_; }
  /// Shifts the external video by one of its frames (the offset is stored with its link).
  void nudgeExternal(int frames);

 signals:
  void trialOpened(qint64 trialId);
  /// Coded events changed (after any command).
  void codingChanged();
  /// The external video was linked, unlinked or shifted, or another trial was opened.
  void externalLinkChanged();

 private:
  void buildActions();
  void rebuildCodeActions();
  void refreshTracks();
  void refreshTime();
  void updateVideoVisibility();
  void tick();
  void pushChange(const QString& text, int64_t handle, std::optional<sessions::CodedEvent> before,
                  std::optional<sessions::CodedEvent> after);
  std::optional<size_t> proposalUnderPlayhead() const;
  bool proposalDone(size_t index) const;
  /// Asks for a note's text (window-modal, not blocking); OK stores the note at `event`'s time, Cancel nothing.
  void promptNote(sessions::CodedEvent event);
  /// Shows the external link's video (or why it cannot be) in the external view.
  void showExternal();
  const sessions::Code* code(const QString& name) const;
  QString coderTrackKey() const;
  int64_t snapToFrame(int64_t t_ms) const;
  /// Frame times of an external video (ms of its own clock), from its container's frame rate.
  static std::vector<int64_t> externalFrameTimes(CodeVideoSource& source);

  std::unique_ptr<CodeTrial> trial_;
  std::unique_ptr<CodeSession> session_;
  std::vector<sessions::CodedEvent> events_;  ///< every coder's, refreshed after each change
  std::vector<sessions::Code> scheme_;
  std::vector<bool> rejected_;  ///< per proposal, rejected in this view
  std::optional<sessions::VideoLink> externalLink_;
  QString lastError_;

  SessionBrowser* browser_;
  QLabel* title_;
  QComboBox* coder_;
  QCheckBox* blind_;
  QComboBox* layout_;
  QComboBox* speedBox_;
  QLabel* time_;
  QLabel* criterion_;
  QLabel* legend_;
  QSplitter* videos_;
  widgets::VideoPlayerView* robotView_;
  widgets::VideoPlayerView* sceneView_;
  widgets::VideoPlayerView* externalView_;
  widgets::CodingTimeline* timeline_;
  QUndoStack* undo_;
  QTimer* playTimer_;
  QElapsedTimer playClock_;
  std::vector<QAction*> codeActions_;
  std::vector<KeyBinding> fixedBindings_;
  std::vector<KeyBinding> windowKeys_;

  int64_t playhead_ms_ = 0;
  double playStart_ms_ = 0;
  std::vector<int64_t> stepTimes_ms_;
  bool playing_ = false;
  double speed_ = 1.0;
  std::optional<QString> openCode_;
  int64_t openStart_ms_ = 0;
};

}  // namespace eiha::app
