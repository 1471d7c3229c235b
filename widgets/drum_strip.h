#pragma once

#include <optional>
#include <vector>

#include <QWidget>

namespace eiha::widgets {

/// Human drum beats and robot drum-hits as ticks on two lanes of one shared,
/// scrolling time axis (seconds of trial time). GUI thread only.
class DrumStrip : public QWidget {
  Q_OBJECT
 public:
  explicit DrumStrip(QWidget* parent = nullptr);

  /// A beat of the human partner at trial time t_s; velocity 0..1 sets the tick height.
  void addHumanBeat(double t_s, double velocity = 1.0);
  /// A drum-hit of the robot at trial time t_s.
  void addRobotHit(double t_s);
  /// The visible time range [start_s, end_s].
  void setTimeWindow(double start_s, double end_s);
  /// A vertical cursor (explore mode), or nullopt for none.
  void setCursor(std::optional<double> t_s);
  void clear();
  size_t humanBeatCount() const { return human_.size(); }
  size_t robotHitCount() const { return robot_.size(); }
  double windowStart_s() const { return start_s_; }
  double windowEnd_s() const { return end_s_; }
  QSize sizeHint() const override { return {480, 70}; }
  QSize minimumSizeHint() const override { return {160, 50}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Beat {
    double t_s;
    double velocity;
  };
  std::vector<Beat> human_;
  std::vector<double> robot_;
  double start_s_ = 0.0;
  double end_s_ = 30.0;
  std::optional<double> cursor_s_;
};

}  // namespace eiha::widgets
