#include "core/experience_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/information_distance.h"

namespace eiha::core {

ExperienceSpace::ExperienceSpace(ExperienceParameters parameters, size_t variables, std::unique_ptr<NeighbourSearch> search)
    : parameters_(parameters), variables_(variables), search_(std::move(search)) {
  if (parameters_.horizon < 1 || parameters_.horizon > 255)
    throw std::invalid_argument("experience horizon must be 1..255 frames");
  if (parameters_.granularity < 1) throw std::invalid_argument("experience granularity must be at least 1 frame");
  if (parameters_.actionGap < 0) throw std::invalid_argument("experience_action_gap must not be negative");
  if (parameters_.futureHorizon < 1) throw std::invalid_argument("future horizon must be at least 1 frame");
  if (parameters_.maxNeighbours < 0) throw std::invalid_argument("max neighbours must not be negative");
}

const Experience* ExperienceSpace::find(ExperienceId id) const {
  auto it = alive_.find(id);
  return it == alive_.end() ? nullptr : it->second.get();
}

std::vector<const Experience*> ExperienceSpace::experiences() const {
  std::vector<const Experience*> all;
  all.reserve(alive_.size());
  for (const auto& [id, e] : alive_) all.push_back(e.get());
  return all;
}

std::optional<ExperienceId> ExperienceSpace::resolve(ExperienceId id) const {
  for (;;) {
    if (alive_.count(id)) return id;
    auto it = mergedInto_.find(id);
    if (it == mergedInto_.end()) return std::nullopt;
    id = it->second;
  }
}

std::vector<Neighbour> ExperienceSpace::neighbours() const {
  std::vector<Neighbour> list;
  list.reserve(neighbours_.size());
  for (const NeighbourRef& ref : neighbours_) {
    const Experience* e = find(ref.id);
    if (!e) continue;
    list.push_back({e->id, ref.distance, e->value, e->mass(), e->actionCounts});
  }
  return list;
}

void ExperienceSpace::remove(ExperienceId id, ExperienceChange change, StepResult& result) {
  search_->remove(id);
  alive_.erase(id);
  neighbours_.erase(std::remove_if(neighbours_.begin(), neighbours_.end(),
                                   [id](const NeighbourRef& n) { return n.id == id; }),
                    neighbours_.end());
  if (change.kind == ExperienceChange::Kind::Merged) mergedInto_[id] = change.into;
  if (current_ == id) current_.reset();
  result.changes.push_back(change);
}

ExperienceChange ExperienceSpace::forgotten(const Experience& e, int64_t step) {
  ExperienceChange change{ExperienceChange::Kind::Forgotten, e.id, 0, step};
  change.value = e.value;
  change.actionCounts = e.actionCounts;
  return change;
}

void ExperienceSpace::settle(Experience& e, int64_t step, StepResult& result) {
  const bool poor = parameters_.forgetEnabled && e.value < parameters_.forgetThreshold;
  if (poor && (parameters_.forgetBeforeMerge || !parameters_.mergeEnabled)) {
    remove(e.id, forgotten(e, step), result);
    return;
  }
  if (!parameters_.mergeEnabled) return;
  const bool settledOnly = parameters_.mergeCandidates == MergeCandidates::Settled;
  auto hits = search_->nearest(e, 1, parameters_.mergeThreshold, [&](const Experience& other) {
    return settledOnly ? isSettled(other, step) : true;
  });
  if (hits.empty()) {
    if (poor) remove(e.id, forgotten(e, step), result);
    return;
  }
  // The older experience absorbs the newer one.
  Experience& other = *alive_.at(hits.front().experience->id);
  Experience& keeper = other.id < e.id ? other : e;
  Experience& absorbed = other.id < e.id ? e : other;
  for (int a = 0; a < kActionCount; ++a) keeper.actionCounts[a] += absorbed.actionCounts[a];
  keeper.value = parameters_.mergeValue == MergeValue::Max ? std::max(keeper.value, absorbed.value)
                                                          : 0.5 * (keeper.value + absorbed.value);
  ExperienceChange change{ExperienceChange::Kind::Merged, absorbed.id, keeper.id, step};
  change.value = absorbed.value;
  change.actionCounts = absorbed.actionCounts;
  change.intoValue = keeper.value;
  change.intoActionCounts = keeper.actionCounts;
  remove(absorbed.id, change, result);
}

void ExperienceSpace::forgetDecayed(int64_t step, StepResult& result) {
  if (!parameters_.forgetEnabled) return;
  std::vector<ExperienceId> doomed;
  for (const auto& [id, e] : alive_)
    if (isSettled(*e, step) && e->value < parameters_.forgetThreshold) doomed.push_back(id);
  for (ExperienceId id : doomed) remove(id, forgotten(*alive_.at(id), step), result);
}

void ExperienceSpace::create(int64_t step, double reward, ActionId executing, StepResult& result) {
  std::vector<const std::vector<uint8_t>*> window;
  window.reserve(frames_.size());
  for (const auto& frame : frames_) window.push_back(&frame);

  auto e = std::make_unique<Experience>();
  e->id = nextId_++;
  e->createdStep = step;
  e->value = reward;
  e->window = ExperienceWindow(window);
  Experience* created = e.get();
  alive_.emplace(created->id, std::move(e));
  search_->insert(created);
  current_ = created->id;
  result.created = created->id;
  ExperienceChange change{ExperienceChange::Kind::Created, created->id, 0, step};
  change.value = created->value;
  result.changes.push_back(change);

  // Action credit: the action executing now goes to the experience created actionGap creations ago.
  createdOrder_.push_back(created->id);
  while (createdOrder_.size() > static_cast<size_t>(parameters_.actionGap) + 1) createdOrder_.pop_front();
  if (createdOrder_.size() == static_cast<size_t>(parameters_.actionGap) + 1) {
    if (auto target = resolve(createdOrder_.front())) ++alive_.at(*target)->actionCounts[static_cast<int>(executing)];
  }

  // Neighbours among the settled experiences.
  neighbours_.clear();
  auto hits = search_->nearest(*created, static_cast<size_t>(parameters_.maxNeighbours), parameters_.neighbourRadius,
                               [&](const Experience& other) { return isSettled(other, step); });
  for (const SearchHit& hit : hits) neighbours_.push_back({hit.experience->id, hit.distance});
}

ExperienceSpace::StepResult ExperienceSpace::addFrame(int64_t step, const std::vector<uint8_t>& quantised, double reward,
                                                      ActionId executing) {
  if (quantised.size() != variables_)
    throw std::invalid_argument("frame has " + std::to_string(quantised.size()) + " variables, expected " +
                                std::to_string(variables_));
  if (lastStep_ >= 0 && step != lastStep_ + 1)
    throw std::invalid_argument("frames must come with consecutive steps (got " + std::to_string(step) + " after " +
                                std::to_string(lastStep_) + ")");
  lastStep_ = step;
  StepResult result;

  frames_.push_back(quantised);
  if (frames_.size() > static_cast<size_t>(parameters_.horizon)) frames_.pop_front();
  ++framesSeen_;

  const bool creating =
      framesSeen_ >= parameters_.horizon && (framesSeen_ - parameters_.horizon) % parameters_.granularity == 0;
  const bool decaying = creating || parameters_.valueDecayClock == DecayClock::Frame;

  // 1-2: decay, then the MAX rule for young experiences.
  Experience* settling = nullptr;
  for (auto& [id, e] : alive_) {
    if (decaying) e->value -= parameters_.valueDecay;
    const int64_t age = step - e->createdStep;
    if (age >= 1 && age < parameters_.futureHorizon) {
      if (std::fabs(reward) > std::fabs(e->value)) e->value = reward;
    } else if (age == parameters_.futureHorizon) {
      settling = e.get();
    }
  }
  // 3-4: settle the experience reaching the future horizon, forget decayed ones.
  if (settling) settle(*settling, step, result);
  forgetDecayed(step, result);

  // 5: a new experience every G frames once h frames are there.
  if (creating) create(step, reward, executing, result);
  return result;
}

}  // namespace eiha::core
