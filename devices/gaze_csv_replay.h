#pragma once

#include <mutex>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "devices/face_detector.h"
#include "devices/live_source.h"

namespace eiha::devices {

/// One row of a Pupil Player gaze_positions.csv export.
struct GazeCsvRow {
  double timestamp_s = 0.0;  ///< gaze_timestamp, Pupil time
  int64_t worldIndex = 0;    ///< world_index: the scene video frame
  double confidence = 0.0;
  double normX = 0.0;  ///< norm_pos_x
  double normY = 0.0;  ///< norm_pos_y, from the bottom
};

/// Reads gaze_positions.csv (columns found by name in the header; others ignored).
/// Throws std::runtime_error naming the file and the line of the first bad row or missing column.
std::vector<GazeCsvRow> readGazeCsv(const std::string& path);

/// Settings of a Pupil Player replay.
struct GazeReplayConfig {
  std::string csvPath;         ///< gaze_positions.csv
  std::string sceneVideoPath;  ///< world video (e.g. world.mp4); empty = attention unknown (NaN)
  double confidenceThreshold = 0.6;
  FaceDetectorConfig face;
};

/// A recorded eye-tracker session as a FrameSource ("eye-tracker": attention):
/// trial time t ms is recording time first_gaze_timestamp + t / 1000 s. A
/// worker in the "eye-tracker" thread detects the face in each scene
/// frame ahead of the replay; attention is NaN where that frame is not yet
/// analysed or the scene video is absent.
class GazeCsvReplaySource : public LiveSource {
  Q_OBJECT

 public:
  explicit GazeCsvReplaySource(GazeReplayConfig config, QObject* parent = nullptr);
  ~GazeCsvReplaySource() override;

  void sample(int64_t t_ms, const eiha::core::SensorLayout& layout, eiha::core::SensorimotorFrame& frame,
              std::vector<eiha::core::TrialEvent>& events) override;
  /// The replayed eye tracker stands for the scene camera: the simulation's rendered
  /// scene (with its simulated gaze) is not recorded beside the replayed gaze.
  std::vector<std::string> replacesImageKinds() const override { return {"scene_camera"}; }

  // --- called from the worker (thread safe) ---
  void setRows(std::vector<GazeCsvRow> rows);
  void setSceneFaces(int64_t worldIndex, cv::Size sceneSize, std::vector<cv::Rect> faces);
  /// Scene frames analysed so far.
  int64_t sceneFramesAnalysed() const;

 protected:
  QObject* createWorker() override;
  void startWorker(QObject* worker) override;
  void reconnectWorker(QObject* worker) override;
  void stopWorker(QObject* worker) override;

 private:
  const GazeReplayConfig config_;   // immutable
  mutable std::mutex replayMutex_;  // guards the members below
  std::vector<GazeCsvRow> rows_;
  size_t nextRow_ = 0;
  std::vector<std::vector<cv::Rect>> sceneFaces_;  // by world index
  cv::Size sceneSize_;
  int64_t lastGazeEvent_ms_ = -1000000;
};

}  // namespace eiha::devices
