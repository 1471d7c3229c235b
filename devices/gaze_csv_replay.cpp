#include "devices/gaze_csv_replay.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include <QMetaObject>
#include <QThread>
#include <QTimer>

#include <opencv2/videoio.hpp>

#include "devices/gaze_attention.h"

namespace eiha::devices {

namespace {
std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}
}  // namespace

std::vector<GazeCsvRow> readGazeCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read gaze CSV '" + path + "'");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("gaze CSV '" + path + "' is empty");
  const auto header = splitCsvLine(line);
  std::map<std::string, size_t> column;
  for (size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  const char* required[] = {"gaze_timestamp", "world_index", "confidence", "norm_pos_x", "norm_pos_y"};
  for (const char* name : required) {
    if (!column.count(name)) throw std::runtime_error("gaze CSV '" + path + "' has no column '" + name + "'");
  }
  std::vector<GazeCsvRow> rows;
  int lineNumber = 1;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (line.empty() || line == "\r") continue;
    const auto fields = splitCsvLine(line);
    try {
      auto at = [&](const char* name) -> const std::string& { return fields.at(column.at(name)); };
      GazeCsvRow row;
      row.timestamp_s = std::stod(at("gaze_timestamp"));
      row.worldIndex = std::stoll(at("world_index"));
      row.confidence = std::stod(at("confidence"));
      row.normX = std::stod(at("norm_pos_x"));
      row.normY = std::stod(at("norm_pos_y"));
      rows.push_back(row);
    } catch (const std::exception&) {
      throw std::runtime_error("gaze CSV '" + path + "' line " + std::to_string(lineNumber) + ": bad or missing value");
    }
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const GazeCsvRow& a, const GazeCsvRow& b) { return a.timestamp_s < b.timestamp_s; });
  return rows;
}

namespace {

/// Loads the CSV, then analyses scene frames one per timer tick (event loop stays responsive).
class ReplayWorker : public QObject {
 public:
  ReplayWorker(GazeReplayConfig config, GazeCsvReplaySource* sink) : config_(std::move(config)), sink_(sink) {}
  void open() {
    try {
      sink_->setRows(readGazeCsv(config_.csvPath));
      if (!config_.sceneVideoPath.empty()) {
        detector_ = std::make_unique<FaceDetector>(config_.face);
        if (!video_.open(config_.sceneVideoPath)) {
          throw std::runtime_error("cannot open scene video '" + config_.sceneVideoPath + "'");
        }
        timer_ = new QTimer(this);
        connect(timer_, &QTimer::timeout, this, [this] { analyseOne(); });
        timer_->start(0);
      }
    } catch (const std::exception& error) {
      sink_->setState(DeviceState::Lost, error.what());
      return;
    }
    sink_->setState(DeviceState::Live, "replaying '" + config_.csvPath + "'");
  }
  void close() {
    if (timer_) timer_->stop();
    video_.release();
  }

 private:
  void analyseOne() {
    cv::Mat image;
    if (!video_.read(image) || image.empty()) {
      timer_->stop();
      return;
    }
    sink_->setSceneFaces(index_++, image.size(), detector_->detect(image));
  }
  const GazeReplayConfig config_;
  GazeCsvReplaySource* const sink_;
  std::unique_ptr<FaceDetector> detector_;
  cv::VideoCapture video_;
  QTimer* timer_ = nullptr;
  int64_t index_ = 0;
};

}  // namespace

GazeCsvReplaySource::GazeCsvReplaySource(GazeReplayConfig config, QObject* parent)
    : LiveSource("eye-tracker", {"attention"}, parent), config_(std::move(config)) {}

GazeCsvReplaySource::~GazeCsvReplaySource() { stop(); }

void GazeCsvReplaySource::setRows(std::vector<GazeCsvRow> rows) {
  std::lock_guard lock(replayMutex_);
  rows_ = std::move(rows);
  nextRow_ = 0;
}

void GazeCsvReplaySource::setSceneFaces(int64_t worldIndex, cv::Size sceneSize, std::vector<cv::Rect> faces) {
  std::lock_guard lock(replayMutex_);
  if (static_cast<int64_t>(sceneFaces_.size()) <= worldIndex) sceneFaces_.resize(worldIndex + 1);
  sceneFaces_[worldIndex] = std::move(faces);
  sceneSize_ = sceneSize;
}

int64_t GazeCsvReplaySource::sceneFramesAnalysed() const {
  std::lock_guard lock(replayMutex_);
  return static_cast<int64_t>(sceneFaces_.size());
}

void GazeCsvReplaySource::sample(int64_t t_ms, const eiha::core::SensorLayout& layout,
                                 eiha::core::SensorimotorFrame& frame, std::vector<eiha::core::TrialEvent>& events) {
  if (state() == DeviceState::Live) {
    std::lock_guard lock(replayMutex_);
    if (!rows_.empty()) {
      const double replayTime_s = rows_.front().timestamp_s + t_ms / 1000.0;
      const GazeCsvRow* latest = nullptr;
      while (nextRow_ < rows_.size() && rows_[nextRow_].timestamp_s <= replayTime_s) {
        const GazeCsvRow& row = rows_[nextRow_++];
        if (row.confidence >= config_.confidenceThreshold) latest = &row;
      }
      if (latest) {
        double attention = std::numeric_limits<double>::quiet_NaN();
        if (latest->worldIndex >= 0 && latest->worldIndex < static_cast<int64_t>(sceneFaces_.size())) {
          attention = gazeOnFace(latest->normX, latest->normY, sceneSize_, sceneFaces_[latest->worldIndex]) ? 1 : 0;
        }
        publishValue("attention", attention);
        char detail[160];
        std::snprintf(detail, sizeof detail, "{\"x\":%.4f,\"y\":%.4f,\"confidence\":%.3f,\"world_index\":%lld}",
                      latest->normX, latest->normY, latest->confidence, static_cast<long long>(latest->worldIndex));
        publishEvent({t_ms, "gaze", latest->normX, detail});
      }
      // Past the end of the recording (by more than one and a half frames): attention unknown.
      if (nextRow_ >= rows_.size() && replayTime_s > rows_.back().timestamp_s + 0.15)
        publishValue("attention", std::numeric_limits<double>::quiet_NaN());
    }
  }
  LiveSource::sample(t_ms, layout, frame, events);
}

QObject* GazeCsvReplaySource::createWorker() { return new ReplayWorker(config_, this); }

void GazeCsvReplaySource::startWorker(QObject* worker) {
  auto* replay = static_cast<ReplayWorker*>(worker);
  QMetaObject::invokeMethod(
      replay, [replay] { replay->open(); }, Qt::QueuedConnection);
}

void GazeCsvReplaySource::reconnectWorker(QObject* worker) {
  auto* replay = static_cast<ReplayWorker*>(worker);
  QMetaObject::invokeMethod(
      replay,
      [replay] {
        replay->close();
        replay->open();
      },
      Qt::QueuedConnection);
}

void GazeCsvReplaySource::stopWorker(QObject* worker) { static_cast<ReplayWorker*>(worker)->close(); }

}  // namespace eiha::devices
