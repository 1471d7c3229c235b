#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace eiha::devices {

/// Why a Pupil message was rejected (each kind is counted by the client).
enum class PupilMessageError {
  None,
  Truncated,    ///< msgpack ended early / could not be decoded
  NotAMap,      ///< the payload is msgpack but not a map
  MissingKey,   ///< a required key (norm_pos, confidence, timestamp...) is absent
  WrongType,    ///< a key has the wrong type (norm_pos not 2 numbers, ...)
  Oversized,    ///< a frame is larger than the configured limit
  BadImage,     ///< scene image bytes do not match width/height/format
  Unsupported,  ///< e.g. an image format other than jpeg, bgr, gray
};
const char* pupilMessageErrorName(PupilMessageError error);

/// One gaze datum (topic "gaze.*").
struct GazeDatum {
  std::string topic;         ///< e.g. "gaze.3d.01."
  double normX = 0.0;        ///< norm_pos[0], 0..1 from the left
  double normY = 0.0;        ///< norm_pos[1], 0..1 from the BOTTOM
  double confidence = 0.0;   ///< 0..1
  double timestamp_s = 0.0;  ///< Pupil time, seconds
};

/// Frame Publisher scene frame header (topic "frame.world").
struct SceneFrameDatum {
  int width = 0;             ///< pixels
  int height = 0;            ///< pixels
  int64_t index = 0;         ///< world frame index
  double timestamp_s = 0.0;  ///< Pupil time, seconds
  std::string format;        ///< jpeg, bgr, gray (yuv is not supported)
};

/// A decode result: the value, or the error with a human-readable reason.
template <typename T>
struct PupilDecoded {
  std::optional<T> value;
  PupilMessageError error = PupilMessageError::None;
  std::string reason;
};

/// Decodes a gaze datum from its msgpack payload. Never throws.
PupilDecoded<GazeDatum> decodeGazeDatum(std::string_view topic, const void* data, size_t size);
/// Decodes a Frame Publisher datum header from its msgpack payload. Never throws.
PupilDecoded<SceneFrameDatum> decodeSceneFrameDatum(const void* data, size_t size);
/// Decodes the raw image frame that follows a scene datum into a BGR image. Never throws.
PupilDecoded<cv::Mat> decodeSceneImage(const SceneFrameDatum& datum, const void* data, size_t size);

/// msgpack of a gaze datum, as Pupil Capture publishes it (for test peers and replay).
std::string encodeGazeDatum(const GazeDatum& gaze);
/// msgpack of a Frame Publisher datum header (the image bytes go in the next frame).
std::string encodeSceneFrameDatum(const SceneFrameDatum& frame);
/// msgpack of an annotation {topic: "annotation", label, timestamp, duration} (Pupil time, seconds).
std::string encodeAnnotation(const std::string& label, double timestamp_s, double duration_s);
/// msgpack of a start_plugin notification {subject: "start_plugin", name, args: {}}.
std::string encodeStartPluginNotification(const std::string& pluginName);

/// Decoded annotation (for the test peer): label and timestamp, or nullopt.
struct AnnotationDatum {
  std::string label;
  double timestamp_s = 0.0;
  double duration_s = 0.0;
};
std::optional<AnnotationDatum> decodeAnnotation(const void* data, size_t size);

}  // namespace eiha::devices
