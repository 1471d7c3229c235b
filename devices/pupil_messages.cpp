#include "devices/pupil_messages.h"

#include <cstring>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <msgpack.hpp>

namespace eiha::devices {

const char* pupilMessageErrorName(PupilMessageError error) {
  switch (error) {
    case PupilMessageError::None:
      return "none";
    case PupilMessageError::Truncated:
      return "truncated";
    case PupilMessageError::NotAMap:
      return "not-a-map";
    case PupilMessageError::MissingKey:
      return "missing-key";
    case PupilMessageError::WrongType:
      return "wrong-type";
    case PupilMessageError::Oversized:
      return "oversized";
    case PupilMessageError::BadImage:
      return "bad-image";
    case PupilMessageError::Unsupported:
      return "unsupported";
  }
  return "unknown";
}

namespace {

template <typename T>
PupilDecoded<T> failure(PupilMessageError error, std::string reason) {
  PupilDecoded<T> result;
  result.error = error;
  result.reason = std::move(reason);
  return result;
}

/// Unpacks a whole payload into `handle`; an error text when it is not one complete msgpack object.
/// Every element takes at least one byte, so no container of a well-formed payload counts more
/// than `size`: the limit refuses a header that claims more (msgpack allocates the count up
/// front, 24 bytes per element: 5 bytes could otherwise ask for 96 GiB).
std::optional<std::string> unpackAll(const void* data, size_t size, msgpack::object_handle& handle) {
  try {
    std::size_t offset = 0;
    const msgpack::unpack_limit limit(size, size, size, size, size, 64);
    handle = msgpack::unpack(static_cast<const char*>(data), size, offset, nullptr, nullptr, limit);
    if (offset != size) return "trailing bytes after msgpack object";
    return std::nullopt;
  } catch (const std::exception& error) {
    return std::string("msgpack: ") + error.what();
  }
}

const msgpack::object* findKey(const msgpack::object& map, std::string_view key) {
  for (uint32_t i = 0; i < map.via.map.size; ++i) {
    const auto& entry = map.via.map.ptr[i];
    if (entry.key.type == msgpack::type::STR &&
        std::string_view(entry.key.via.str.ptr, entry.key.via.str.size) == key) {
      return &entry.val;
    }
  }
  return nullptr;
}

std::optional<double> asNumber(const msgpack::object& value) {
  switch (value.type) {
    case msgpack::type::FLOAT32:
    case msgpack::type::FLOAT64:
      return value.via.f64;
    case msgpack::type::POSITIVE_INTEGER:
      return static_cast<double>(value.via.u64);
    case msgpack::type::NEGATIVE_INTEGER:
      return static_cast<double>(value.via.i64);
    default:
      return std::nullopt;
  }
}

std::optional<std::string> asString(const msgpack::object& value) {
  if (value.type == msgpack::type::STR) return std::string(value.via.str.ptr, value.via.str.size);
  if (value.type == msgpack::type::BIN) return std::string(value.via.bin.ptr, value.via.bin.size);
  return std::nullopt;
}

/// Fetches a numeric key; sets `error` when absent or not a number.
template <typename T>
bool numberKey(const msgpack::object& map, std::string_view key, double& out, PupilDecoded<T>& error) {
  const msgpack::object* value = findKey(map, key);
  if (!value) {
    error = failure<T>(PupilMessageError::MissingKey, "missing key '" + std::string(key) + "'");
    return false;
  }
  const auto number = asNumber(*value);
  if (!number) {
    error = failure<T>(PupilMessageError::WrongType, "key '" + std::string(key) + "' is not a number");
    return false;
  }
  out = *number;
  return true;
}

}  // namespace

PupilDecoded<GazeDatum> decodeGazeDatum(std::string_view topic, const void* data, size_t size) {
  msgpack::object_handle handle;
  if (auto error = unpackAll(data, size, handle)) return failure<GazeDatum>(PupilMessageError::Truncated, *error);
  const msgpack::object& map = handle.get();
  if (map.type != msgpack::type::MAP)
    return failure<GazeDatum>(PupilMessageError::NotAMap, "gaze payload is not a map");
  PupilDecoded<GazeDatum> result;
  GazeDatum gaze;
  gaze.topic = std::string(topic);
  const msgpack::object* normPos = findKey(map, "norm_pos");
  if (!normPos) return failure<GazeDatum>(PupilMessageError::MissingKey, "missing key 'norm_pos'");
  if (normPos->type != msgpack::type::ARRAY || normPos->via.array.size != 2) {
    return failure<GazeDatum>(PupilMessageError::WrongType, "'norm_pos' is not an array of 2 numbers");
  }
  const auto x = asNumber(normPos->via.array.ptr[0]);
  const auto y = asNumber(normPos->via.array.ptr[1]);
  if (!x || !y) return failure<GazeDatum>(PupilMessageError::WrongType, "'norm_pos' is not an array of 2 numbers");
  gaze.normX = *x;
  gaze.normY = *y;
  if (!numberKey(map, "confidence", gaze.confidence, result)) return result;
  if (!numberKey(map, "timestamp", gaze.timestamp_s, result)) return result;
  result.value = gaze;
  return result;
}

PupilDecoded<SceneFrameDatum> decodeSceneFrameDatum(const void* data, size_t size) {
  msgpack::object_handle handle;
  if (auto error = unpackAll(data, size, handle)) return failure<SceneFrameDatum>(PupilMessageError::Truncated, *error);
  const msgpack::object& map = handle.get();
  if (map.type != msgpack::type::MAP) {
    return failure<SceneFrameDatum>(PupilMessageError::NotAMap, "frame payload is not a map");
  }
  PupilDecoded<SceneFrameDatum> result;
  SceneFrameDatum frame;
  double width = 0, height = 0, index = 0;
  if (!numberKey(map, "width", width, result) || !numberKey(map, "height", height, result) ||
      !numberKey(map, "timestamp", frame.timestamp_s, result)) {
    return result;
  }
  if (findKey(map, "index")) {
    if (!numberKey(map, "index", index, result)) return result;
  }
  const msgpack::object* format = findKey(map, "format");
  if (!format) return failure<SceneFrameDatum>(PupilMessageError::MissingKey, "missing key 'format'");
  const auto formatText = asString(*format);
  if (!formatText) return failure<SceneFrameDatum>(PupilMessageError::WrongType, "'format' is not a string");
  if (width < 1 || height < 1 || width > 8192 || height > 8192) {
    return failure<SceneFrameDatum>(PupilMessageError::WrongType, "frame width/height out of range");
  }
  frame.width = static_cast<int>(width);
  frame.height = static_cast<int>(height);
  frame.index = static_cast<int64_t>(index);
  frame.format = *formatText;
  result.value = frame;
  return result;
}

PupilDecoded<cv::Mat> decodeSceneImage(const SceneFrameDatum& datum, const void* data, size_t size) {
  const size_t pixels = static_cast<size_t>(datum.width) * static_cast<size_t>(datum.height);
  cv::Mat image;
  if (datum.format == "jpeg") {
    try {
      const cv::Mat bytes(1, static_cast<int>(size), CV_8UC1, const_cast<void*>(data));
      image = cv::imdecode(bytes, cv::IMREAD_COLOR);
    } catch (const cv::Exception&) {
      image.release();
    }
    if (image.empty()) return failure<cv::Mat>(PupilMessageError::BadImage, "jpeg scene image cannot be decoded");
  } else if (datum.format == "bgr") {
    if (size != pixels * 3) return failure<cv::Mat>(PupilMessageError::BadImage, "bgr image size mismatch");
    image = cv::Mat(datum.height, datum.width, CV_8UC3, const_cast<void*>(data)).clone();
  } else if (datum.format == "gray") {
    if (size != pixels) return failure<cv::Mat>(PupilMessageError::BadImage, "gray image size mismatch");
    cv::cvtColor(cv::Mat(datum.height, datum.width, CV_8UC1, const_cast<void*>(data)), image, cv::COLOR_GRAY2BGR);
  } else {
    return failure<cv::Mat>(PupilMessageError::Unsupported, "scene image format '" + datum.format + "'");
  }
  PupilDecoded<cv::Mat> result;
  result.value = image;
  return result;
}

namespace {
using Packer = msgpack::packer<msgpack::sbuffer>;
void packString(Packer& packer, std::string_view text) {
  packer.pack_str(static_cast<uint32_t>(text.size()));
  packer.pack_str_body(text.data(), static_cast<uint32_t>(text.size()));
}
}  // namespace

std::string encodeGazeDatum(const GazeDatum& gaze) {
  msgpack::sbuffer buffer;
  Packer packer(buffer);
  packer.pack_map(4);
  packString(packer, "topic");
  packString(packer, gaze.topic);
  packString(packer, "norm_pos");
  packer.pack_array(2);
  packer.pack_double(gaze.normX);
  packer.pack_double(gaze.normY);
  packString(packer, "confidence");
  packer.pack_double(gaze.confidence);
  packString(packer, "timestamp");
  packer.pack_double(gaze.timestamp_s);
  return std::string(buffer.data(), buffer.size());
}

std::string encodeSceneFrameDatum(const SceneFrameDatum& frame) {
  msgpack::sbuffer buffer;
  Packer packer(buffer);
  packer.pack_map(6);
  packString(packer, "topic");
  packString(packer, "frame.world");
  packString(packer, "width");
  packer.pack_int(frame.width);
  packString(packer, "height");
  packer.pack_int(frame.height);
  packString(packer, "index");
  packer.pack_int64(frame.index);
  packString(packer, "timestamp");
  packer.pack_double(frame.timestamp_s);
  packString(packer, "format");
  packString(packer, frame.format);
  return std::string(buffer.data(), buffer.size());
}

std::string encodeAnnotation(const std::string& label, double timestamp_s, double duration_s) {
  msgpack::sbuffer buffer;
  Packer packer(buffer);
  packer.pack_map(4);
  packString(packer, "topic");
  packString(packer, "annotation");
  packString(packer, "label");
  packString(packer, label);
  packString(packer, "timestamp");
  packer.pack_double(timestamp_s);
  packString(packer, "duration");
  packer.pack_double(duration_s);
  return std::string(buffer.data(), buffer.size());
}

std::string encodeStartPluginNotification(const std::string& pluginName) {
  msgpack::sbuffer buffer;
  Packer packer(buffer);
  packer.pack_map(3);
  packString(packer, "subject");
  packString(packer, "start_plugin");
  packString(packer, "name");
  packString(packer, pluginName);
  packString(packer, "args");
  packer.pack_map(0);
  return std::string(buffer.data(), buffer.size());
}

std::optional<AnnotationDatum> decodeAnnotation(const void* data, size_t size) {
  msgpack::object_handle handle;
  if (unpackAll(data, size, handle)) return std::nullopt;
  const msgpack::object& map = handle.get();
  if (map.type != msgpack::type::MAP) return std::nullopt;
  AnnotationDatum annotation;
  const msgpack::object* label = findKey(map, "label");
  const msgpack::object* timestamp = findKey(map, "timestamp");
  const msgpack::object* duration = findKey(map, "duration");
  if (!label || !timestamp) return std::nullopt;
  const auto labelText = asString(*label);
  const auto time = asNumber(*timestamp);
  if (!labelText || !time) return std::nullopt;
  annotation.label = *labelText;
  annotation.timestamp_s = *time;
  if (duration) annotation.duration_s = asNumber(*duration).value_or(0.0);
  return annotation;
}

}  // namespace eiha::devices
