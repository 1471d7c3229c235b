#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/action_repertoire.h"

namespace eiha::sessions {

/// What is known about a trial when it starts (the trial row's first values).
struct TrialStart {
  std::string study;
  std::string participant;     ///< pseudonym
  std::string condition;       ///< stm, truncated, none, custom
  std::string parametersJson;  ///< every engine parameter, JSON object text
  uint64_t seed = 0;
  std::string sourcesJson;  ///< devices or simulation, JSON object text
  std::string notes;
};

/// How a trial ended.
struct TrialFinish {
  std::string status = "complete";  ///< complete, aborted
  std::string outcomeJson;          ///< see docs/schema.md
  int64_t endedAt_ms = 0;           ///< session clock at the end (ms since start)
};

/// One row of `trial`.
struct TrialRow {
  int64_t id = 0;
  std::string study, participant, condition, parametersJson;
  uint64_t seed = 0;
  std::string sourcesJson;
  std::string startedAt;               ///< ISO 8601 UTC
  std::optional<std::string> endedAt;  ///< ISO 8601 UTC
  std::string status;                  ///< running, complete, aborted, interrupted
  std::optional<std::string> outcomeJson;
  std::string notes;
  std::optional<std::string> failure;  ///< why recording stopped early, if it did
};

/// A trial with the counts `eiha trials` shows.
struct TrialSummary {
  TrialRow trial;
  int64_t steps = 0;                   ///< frames recorded
  std::optional<int64_t> duration_ms;  ///< ended_at - started_at, or the last frame's t_ms
};

/// One row of `frame`: the agent's state at one 10 Hz step.
struct FrameRow {
  int64_t step = 0;
  int64_t t_ms = 0;
  std::vector<float> raw;          ///< per variable in layout order (NaN = missing)
  std::vector<uint8_t> quantised;  ///< bin per variable
  std::string action;              ///< executing action's name
  double reward = 0, attention = 0, hideScore = 0, drumScore = 0;
  std::optional<int64_t> experienceId;         ///< created at this step
  std::optional<int64_t> currentExperienceId;  ///< the robot's current experience
  std::optional<std::string> chosenAction;     ///< chosen at this step (robot was idle)
  std::optional<double> temperature;
};

/// One row of `neighbour`.
struct NeighbourRow {
  int64_t step = 0;
  int rank = 0;  ///< 0 = nearest
  int64_t experienceId = 0;
  double distance = 0;  ///< mean bits per variable
  double value = 0;
  int64_t mass = 0;
};

/// Action counts of an experience, indexed by core::ActionId.
using ActionCounts = std::array<uint32_t, core::kActionCount>;

/// One row of `experience`.
struct ExperienceRow {
  int64_t id = 0;
  int64_t createdStep = 0;
  double value = 0;
  int64_t valueStep = 0;  ///< the step at which `value`, `mass`, `action_counts` were last known
  int64_t mass = 0;
  ActionCounts actionCounts{};
  std::optional<int64_t> mergedInto, mergedAtStep, forgottenAtStep;
};

/// One row of `event`.
struct EventRow {
  int64_t id = 0;
  int64_t t_ms = 0;
  std::string kind;
  double value = 0;
  std::string detailJson = "{}";
};

/// One row of `media`.
struct MediaRow {
  int64_t id = 0;
  int64_t trialId = 0;
  std::string kind;  ///< robot_camera, scene_camera, audio
  std::string path;  ///< relative to the database's folder, or absolute
  std::string mimeType;
  std::optional<int> width, height;
  std::optional<double> nominalFps;
};

/// One row of `annotation`.
struct AnnotationRow {
  int64_t id = 0;
  int64_t trialId = 0;
  std::string coder;
  std::string tier;
  std::string label;
  int64_t start_ms = 0;
  int64_t end_ms = 0;
  std::string source = "manual";      ///< manual, proposed, proposed-accepted, imported
  std::string createdAt, modifiedAt;  ///< ISO 8601 UTC (filled in by the DAO when empty)
  std::string comment;                ///< free text
  std::optional<int64_t> importId;    ///< the annotation_import it came from, if imported from a file
};

/// JSON object text {"home": n, "hide-face": n, ...} with every action's count.
std::string actionCountsToJson(const ActionCounts& counts);
/// Parses actionCountsToJson's format (unknown names are an error).
ActionCounts actionCountsFromJson(const std::string& json);

/// The current UTC time as ISO 8601 text with milliseconds.
std::string nowIso();

}  // namespace eiha::sessions
