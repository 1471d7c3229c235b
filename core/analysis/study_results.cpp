#include "core/analysis/study_results.h"

#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "core/random.h"

namespace eiha::core {

namespace {

/// Position in the paper's order of conditions (others after, by name).
int paperRank(const std::string& condition) {
  static const std::array<const char*, 3> order = {"stm", "truncated", "none"};
  for (size_t i = 0; i < order.size(); ++i)
    if (condition == order[i]) return static_cast<int>(i);
  return static_cast<int>(order.size());
}

std::vector<double> successfulTimes(const ConditionSummary& s) {
  std::vector<double> v;
  for (const auto& t : s.times_s)
    if (t) v.push_back(*t);
  return v;
}

}  // namespace

const ConditionSummary& StudyResults::summary(Behaviour b, const std::string& condition) const {
  for (const ConditionSummary& s : summaries[static_cast<size_t>(b)])
    if (s.condition == condition) return s;
  throw std::out_of_range("no condition '" + condition + "' in the results");
}

StudyResults buildStudyResults(std::vector<TrialResultRow> trials, const StudyOptions& options) {
  if (options.permutationSamples < 1) throw std::invalid_argument("results: permutation samples must be >= 1");
  StudyResults results;
  results.options = options;
  for (const auto& t : trials)
    if (std::find(results.conditions.begin(), results.conditions.end(), t.condition) == results.conditions.end())
      results.conditions.push_back(t.condition);
  if (!trials.empty() &&
      std::find(results.conditions.begin(), results.conditions.end(), options.reference) == results.conditions.end())
    throw std::invalid_argument("results: no trial of the reference condition '" + options.reference + "'");
  std::sort(results.conditions.begin(), results.conditions.end(), [&](const std::string& a, const std::string& b) {
    const auto key = [&](const std::string& c) { return std::make_tuple(c != options.reference, paperRank(c), c); };
    return key(a) < key(b);
  });
  auto conditionIndex = [&](const std::string& c) {
    return std::find(results.conditions.begin(), results.conditions.end(), c) - results.conditions.begin();
  };
  std::stable_sort(trials.begin(), trials.end(), [&](const TrialResultRow& a, const TrialResultRow& b) {
    const auto ia = conditionIndex(a.condition), ib = conditionIndex(b.condition);
    return ia != ib ? ia < ib : a.trialId < b.trialId;
  });
  results.trials = std::move(trials);

  for (int b = 0; b < kBehaviourCount; ++b) {
    auto& summaries = results.summaries[static_cast<size_t>(b)];
    for (const std::string& c : results.conditions) {
      ConditionSummary s;
      s.condition = c;
      for (const TrialResultRow& t : results.trials) {
        if (t.condition != c) continue;
        const TrialBehaviourResult& r = t.behaviours[static_cast<size_t>(b)];
        ++s.trials;
        s.successes += r.learned;
        s.times_s.push_back(r.learned ? r.learningTime_s : std::nullopt);
      }
      s.percent = s.trials ? 100.0 * s.successes / s.trials : 0.0;
      const auto times = successfulTimes(s);
      s.meanTime_s = mean(times);
      s.sdTime_s = sampleStandardDeviation(times);
      summaries.push_back(std::move(s));
    }
    if (summaries.empty()) continue;
    const ConditionSummary& reference = summaries.front();
    const auto referenceTimes = successfulTimes(reference);
    for (size_t i = 1; i < summaries.size(); ++i) {
      ConditionSummary& s = summaries[i];
      s.fisher = fisherExact(reference.successes, reference.trials - reference.successes, s.successes,
                             s.trials - s.successes);
      s.permutation = permutationTest(referenceTimes, successfulTimes(s), options.permutationSamples,
                                      deriveSeed(options.seed, static_cast<uint64_t>(b) * 1000 + i));
    }
  }
  return results;
}

}  // namespace eiha::core
