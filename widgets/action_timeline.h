#pragma once

#include <optional>
#include <vector>

#include <QImage>
#include <QString>
#include <QWidget>

namespace eiha::widgets {

/// The robot's actions over trial time as labelled blocks (names, not
/// numbers), the behaviour turns detected so far on a second lane, and
/// markers where a game's learning criterion was met. Times in seconds of
/// trial time; data must arrive in time order. Everything but the cursor is
/// drawn into a cached image when the data, the window or the size change;
/// moving the cursor repaints only the strips under its old and new place.
/// GUI thread only.
class ActionTimeline : public QWidget {
  Q_OBJECT
 public:
  /// One executed action; an open block (no end yet) extends to "now".
  struct ActionBlock {
    double start_s = 0.0;
    std::optional<double> end_s;
    int action = -1;  ///< core::ActionId index, for the colour
    QString name;     ///< e.g. "hide-face"
  };
  /// A detected behaviour turn (robot then human, or human then robot).
  struct Turn {
    double start_s = 0.0;
    double end_s = 0.0;
    int behaviour = 0;  ///< 0 peek-a-boo, 1 drumming
    QString label;      ///< e.g. "robot -> human"
  };
  /// The moment a game met the learning criterion.
  struct LearnedMarker {
    double t_s = 0.0;
    int behaviour = 0;
    QString label;  ///< e.g. "peek-a-boo learned"
  };

  explicit ActionTimeline(QWidget* parent = nullptr);

  /// Starts an action at t_s, closing the open block (if any) at t_s.
  void startAction(double t_s, int action, const QString& name);
  /// Closes the open block at t_s.
  void endAction(double t_s);
  void addTurn(const Turn& turn);
  void addLearnedMarker(const LearnedMarker& marker);
  /// Replaces every turn (a new analysis of the trial so far).
  void setTurns(std::vector<Turn> turns);
  /// Replaces every learned marker.
  void setLearnedMarkers(std::vector<LearnedMarker> markers);
  /// Replaces every action block (explore mode: a whole recorded trial).
  void setBlocks(std::vector<ActionBlock> blocks);
  /// Trial time "now" (the end of open blocks), seconds.
  void setNow(double t_s);
  void setTimeWindow(double start_s, double end_s);
  /// A vertical cursor (explore mode), or nullopt for none.
  void setCursor(std::optional<double> t_s);
  std::optional<double> cursor() const { return cursor_s_; }
  void clear();

  const std::vector<ActionBlock>& blocks() const { return blocks_; }
  const std::vector<Turn>& turns() const { return turns_; }
  const std::vector<LearnedMarker>& learnedMarkers() const { return markers_; }
  /// The block under trial time t_s, or nullptr.
  const ActionBlock* blockAt(double t_s) const;
  QSize sizeHint() const override { return {480, 90}; }
  QSize minimumSizeHint() const override { return {160, 70}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;

 private:
  /// Everything but the cursor (into the cache).
  void paintContent(QPainter& painter) const;
  /// The data changed: the cache is redrawn at the next paint.
  void invalidate();
  double xOf(double t_s) const;
  double timeAt(double x) const;
  QRectF plotRect() const;
  std::vector<ActionBlock> blocks_;
  std::vector<Turn> turns_;
  std::vector<LearnedMarker> markers_;
  double now_s_ = 0.0;
  double start_s_ = 0.0;
  double end_s_ = 30.0;
  std::optional<double> cursor_s_;
  QImage cache_;  // device pixels
  bool cacheValid_ = false;
};

}  // namespace eiha::widgets
