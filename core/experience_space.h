#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/experience.h"
#include "core/neighbour_search.h"

namespace eiha::core {

/// Which experiences may be absorbed when an experience settles (the
/// original code's age test is ambiguous).
enum class MergeCandidates {
  Settled,  ///< only experiences whose future value is settled (default)
  Any,      ///< also young experiences
};

/// The value of an experience that absorbs another (merging).
enum class MergeValue {
  Max,   ///< the larger of the two, as the original ran: a merge never lowers a value
  Mean,  ///< the mean of the two: a recalled experience is revised toward its new outcome, downward too (the paper)
};

/// When values decay.
enum class DecayClock {
  Experience,  ///< once per experience created (every G frames), as the original ran (default)
  Frame,       ///< once per frame
};

/// Parameters of the experience metric space. Defaults: the paper / the original code.
struct ExperienceParameters {
  int horizon = 20;             ///< h, frames per experience (2 s at 10 Hz)
  int granularity = 2;          ///< G, a new experience every G frames
  int actionGap = 2;            ///< executing action credited to the experience this many creations back
  int futureHorizon = 40;       ///< FH, frames over which the future value is taken (MAX rule)
  double valueDecay = 0.001;    ///< subtracted from every value once per tick of valueDecayClock
  DecayClock valueDecayClock = DecayClock::Experience;  ///< original: per experience created (0.005/s at 10 Hz, G = 2)
  bool mergeEnabled = true;
  double mergeThreshold = 0.20; ///< merge when distance < this (mean bits per variable)
  MergeCandidates mergeCandidates = MergeCandidates::Settled;
  MergeValue mergeValue = MergeValue::Mean;  ///< the paper: values of recalled experiences are "revised downward"
  /// A settling experience below forgetThreshold is forgotten before it can merge (as run);
  /// false = it merges first, so a poor new outcome revises the old experience (the paper).
  bool forgetBeforeMerge = false;
  bool forgetEnabled = true;
  double forgetThreshold = 0.4; ///< settled experiences with value below this are deleted
  int maxNeighbours = 6;        ///< neighbour list length seen by the action selector
  double neighbourRadius = 3.0; ///< neighbours must be closer than this

  bool operator==(const ExperienceParameters&) const = default;
};

/// A change of the set of experiences during one step (for views and the recorder).
struct ExperienceChange {
  enum class Kind { Created, Merged, Forgotten };
  Kind kind = Kind::Created;
  ExperienceId id = 0;    ///< the experience created, absorbed or forgotten
  ExperienceId into = 0;  ///< for Merged: the experience that absorbed it
  int64_t step = 0;
  /// State of `id` at the change (its final state for Merged and Forgotten).
  double value = 0.0;
  std::array<uint32_t, kActionCount> actionCounts{};
  /// For Merged: the absorber's state after absorbing.
  double intoValue = 0.0;
  std::array<uint32_t, kActionCount> intoActionCounts{};
};

/// The growing, self-pruning metric space of experiences.
///
/// Per frame (addFrame), in this order:
///  1. every value decays by valueDecay (on frames that create an experience,
///     or on every frame with DecayClock::Frame);
///  2. each young experience (age 1..FH-1 frames) takes the frame's reward as
///     value when it is larger in magnitude (MAX rule, sign kept);
///  3. the experience reaching age FH settles: the nearest other candidate closer
///     than mergeThreshold is merged with it (the older one absorbs the newer:
///     action counts add, value = mean of both, or max with MergeValue::Max);
///     otherwise it is forgotten when its value is below forgetThreshold
///     (forgetBeforeMerge: forgotten first, then merged);
///  4. settled experiences whose value decayed below forgetThreshold are forgotten;
///  5. every G frames (once h frames exist) a new experience is made of the last
///     h frames, value = this frame's reward; the executing action is credited
///     to the experience created actionGap creations before it (or to the one
///     that absorbed it); its neighbours among the settled experiences are found.
/// Age = step - createdStep; settled = age >= FH. Not thread safe.
class ExperienceSpace {
 public:
  struct StepResult {
    std::optional<ExperienceId> created;   ///< the experience made at this step
    std::vector<ExperienceChange> changes;  ///< created / merged / forgotten this step
  };

  ExperienceSpace(ExperienceParameters parameters, size_t variables,
                  std::unique_ptr<NeighbourSearch> search = std::make_unique<LinearScanSearch>());

  /// Adds the quantised frame of `step` (0, 1, 2... consecutive) with its reward
  /// and the action executing during it.
  StepResult addFrame(int64_t step, const std::vector<uint8_t>& quantised, double reward, ActionId executing);

  const Experience* find(ExperienceId id) const;
  /// The live experiences in id order.
  std::vector<const Experience*> experiences() const;
  size_t size() const { return alive_.size(); }
  /// The newest experience (the robot's current experience).
  std::optional<ExperienceId> current() const { return current_; }
  /// The current neighbour list with live values and masses, nearest first.
  std::vector<Neighbour> neighbours() const;
  /// Where an absorbed experience went (follows chains), or nullopt if it is alive or was forgotten.
  std::optional<ExperienceId> resolve(ExperienceId id) const;
  bool isSettled(const Experience& e, int64_t step) const { return step - e.createdStep >= parameters_.futureHorizon; }
  int64_t lastStep() const { return lastStep_; }
  const ExperienceParameters& parameters() const { return parameters_; }
  const NeighbourSearch& search() const { return *search_; }

 private:
  void remove(ExperienceId id, ExperienceChange change, StepResult& result);
  static ExperienceChange forgotten(const Experience& e, int64_t step);
  void settle(Experience& e, int64_t step, StepResult& result);
  void forgetDecayed(int64_t step, StepResult& result);
  void create(int64_t step, double reward, ActionId executing, StepResult& result);

  ExperienceParameters parameters_;
  size_t variables_;
  std::unique_ptr<NeighbourSearch> search_;
  std::map<ExperienceId, std::unique_ptr<Experience>> alive_;
  std::map<ExperienceId, ExperienceId> mergedInto_;
  std::deque<ExperienceId> createdOrder_;  // last actionGap+1 created ids, newest last
  std::deque<std::vector<uint8_t>> frames_; // last h quantised frames
  std::optional<ExperienceId> current_;
  struct NeighbourRef {
    ExperienceId id;
    double distance;
  };
  std::vector<NeighbourRef> neighbours_;
  ExperienceId nextId_ = 1;
  int64_t framesSeen_ = 0;
  int64_t lastStep_ = -1;
};

}  // namespace eiha::core
