#pragma once

#include <QJsonObject>
#include <QString>

#include "core/engine_parameters.h"

namespace eiha::app {

/// Every engine parameter as a JSON object with snake_case keys grouped by module:
/// {"layout": {...}, "experience": {...}, "stm": {...}, "motivation": {...},
///  "selector": {...}, "frame_rate_hz": 10}. Keys match the names used by
/// EngineParameters::validate() (e.g. "stm.mem_length_s").
QJsonObject parametersToJson(const eiha::core::EngineParameters& parameters);

/// Reads parameters from JSON, starting from `base` for keys that are absent.
/// Throws std::runtime_error naming the key for an unknown key or a value of the wrong type.
eiha::core::EngineParameters parametersFromJson(const QJsonObject& json,
                                                const eiha::core::EngineParameters& base = {});

/// Loads a condition preset: a name ("stm", "truncated", "none": the files in
/// resources/presets/) or a path to a JSON file. Throws std::runtime_error naming
/// the preset or file when it cannot be read or parsed.
eiha::core::EngineParameters loadPreset(const QString& nameOrPath);

/// Writes parameters to a JSON file (indented). Throws std::runtime_error naming the file on failure.
void saveParameters(const eiha::core::EngineParameters& parameters, const QString& path);

}  // namespace eiha::app
