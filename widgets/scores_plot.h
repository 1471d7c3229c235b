#pragma once

#include <optional>

#include <QWidget>

class QCustomPlot;
class QCPGraph;
class QCPItemStraightLine;
class QCPLayer;

namespace eiha::widgets {

/// Attention, peek-a-boo (hide) score, drumming score and reward over trial
/// time as scrolling QCustomPlot graphs with a legend. Units: the three
/// scores are dimensionless (attention 0/1, hide 0..1, drum -0.5..1); the
/// reward is their weighted sum. Samples must arrive in time order.
/// Replots are queued (coalesced to one per event-loop pass). GUI thread only.
class ScoresPlot : public QWidget {
  Q_OBJECT
 public:
  explicit ScoresPlot(QWidget* parent = nullptr);

  /// One engine step at trial time t_s.
  void addSample(double t_s, double attention, double hide, double drum, double reward);
  /// The visible time range in seconds.
  void setTimeWindow(double start_s, double end_s);
  /// A vertical cursor (explore mode), or nullopt for none. Moving it redraws only
  /// the cursor's own layer, not the graphs.
  void setCursor(std::optional<double> t_s);
  std::optional<double> cursor() const { return cursor_s_; }
  void clear();
  /// Number of samples held by each of the four graphs.
  int sampleCount() const;
  QCustomPlot* plot() const { return plot_; }
  QCPGraph* attentionGraph() const { return attention_; }
  QCPGraph* hideGraph() const { return hide_; }
  QCPGraph* drumGraph() const { return drum_; }
  QCPGraph* rewardGraph() const { return reward_; }
  QSize sizeHint() const override { return {480, 220}; }

 private:
  void requestReplot();
  QCustomPlot* plot_;
  QCPGraph* attention_;
  QCPGraph* hide_;
  QCPGraph* drum_;
  QCPGraph* reward_;
  QCPItemStraightLine* cursor_;
  QCPLayer* cursorLayer_;
  std::optional<double> cursor_s_;
  double maxReward_ = 1.0;
};

}  // namespace eiha::widgets
