#include "app/runtime/outcome.h"

#include <cstdio>
#include <map>
#include <sstream>

#include "app/runtime/text_format.h"
#include "core/analysis/statistics.h"

namespace eiha::app {

using eiha::core::Behaviour;

namespace {

using text::pad;
const auto& format = text::fmt;

std::string behaviourName(Behaviour b) { return std::string(eiha::core::ActionRepertoire::behaviourName(b)); }

}  // namespace

std::string formatTrialSummary(const TrialResult& r) {
  std::ostringstream out;
  out << "condition " << r.condition << ", seed " << r.seed << ", status " << r.status << "\n";
  out << "duration " << format("%.1f", r.duration_s) << " s, steps " << r.steps << ", experiences alive "
      << r.experiences << "\n";
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    const auto& o = r.outcomes[static_cast<size_t>(b)];
    out << pad(behaviourName(b), 10);
    if (o.learned)
      out << "learned in " << format("%.1f", *o.learningTime_s) << " s";
    else
      out << "not learned";
    out << " (robot turns " << o.robotTurns << ", answered " << o.answeredTurns << ", longest run " << o.longestRun;
    if (o.firstCharacteristic_ms)
      out << ", first " << (b == Behaviour::Peekaboo ? "hide-face" : "drum-hit") << " at "
          << format("%.1f", *o.firstCharacteristic_ms / 1000.0) << " s";
    out << ")\n";
  }
  if (r.trialId) out << "recorded as trial " << *r.trialId << "\n";
  out << "outcome " << r.outcomeJson << "\n";
  return out.str();
}

std::string formatExperimentTables(const ExperimentResults& results, int samples, uint64_t seed) {
  const auto& conditions = results.config.conditions;
  std::map<std::string, std::vector<const TrialResult*>> byCondition;
  for (const TrialResult& t : results.trials) byCondition[t.condition].push_back(&t);
  const std::string reference = conditions.empty() ? "" : conditions.front();
  auto learnedCount = [&](const std::string& c, Behaviour b) {
    int n = 0;
    for (const TrialResult* t : byCondition[c]) n += t->outcomes[static_cast<size_t>(b)].learned;
    return n;
  };
  auto times = [&](const std::string& c, Behaviour b) {
    std::vector<double> v;
    for (const TrialResult* t : byCondition[c])
      if (t->outcomes[static_cast<size_t>(b)].learned) v.push_back(*t->outcomes[static_cast<size_t>(b)].learningTime_s);
    return v;
  };

  std::ostringstream out;
  out << "Learning success: trials with 3 consecutive robot-human turns within " << format("%g", results.config.minutes)
      << " min (" << results.config.trials << " trials per condition)\n";
  out << pad("behaviour", 10) << pad("condition", 11) << pad("learned", 9) << pad("percent", 9)
      << pad("Fisher p vs " + reference + " (one-sided: " + reference + " more)", 42) << "Fisher p (two-sided)\n";
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    for (const std::string& c : conditions) {
      const int n = static_cast<int>(byCondition[c].size()), k = learnedCount(c, b);
      out << pad(behaviourName(b), 10) << pad(c, 11) << pad(std::to_string(k) + "/" + std::to_string(n), 9)
          << pad(format("%.0f%%", n ? 100.0 * k / n : 0.0), 9);
      if (c == reference) {
        out << pad("-", 42) << "-\n";
      } else {
        const int kr = learnedCount(reference, b), nr = static_cast<int>(byCondition[reference].size());
        const auto f = eiha::core::fisherExact(kr, nr - kr, k, n - k);
        out << pad(format("%.3f", f.greater), 42) << format("%.3f", f.twoSided) << "\n";
      }
    }
  }

  out << "\nLearning times (s) from the first characteristic action to the third consecutive turn; X = not learned\n";
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    for (const std::string& c : conditions) {
      out << pad(behaviourName(b), 10) << pad(c, 11);
      for (const TrialResult* t : byCondition[c]) {
        const auto& o = t->outcomes[static_cast<size_t>(b)];
        out << pad(o.learned ? format("%.1f", *o.learningTime_s) : "X", 7);
      }
      const auto m = eiha::core::mean(times(c, b));
      out << " mean " << (m ? format("%.1f", *m) : "-") << "\n";
    }
  }

  out << "\nDifference of mean learning time against " << reference << " (mean(condition) - mean(" << reference
      << "), successful trials; randomised permutation test, " << samples << " samples, seed " << seed
      << ", two-sided)\n";
  out << pad("behaviour", 10) << pad("condition", 11) << pad("avg diff (s)", 14) << "p\n";
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    for (const std::string& c : conditions) {
      if (c == reference) continue;
      out << pad(behaviourName(b), 10) << pad(c, 11);
      const auto test = eiha::core::permutationTest(
          times(reference, b), times(c, b), samples,
          eiha::core::deriveSeed(seed, static_cast<uint64_t>(b) * 1000 + (&c - &conditions[0])));
      if (test)
        out << pad(format("%.1f", test->meanDifference), 14) << format("%.3f", test->pTwoSided) << "\n";
      else
        out << pad("--", 14) << "--\n";
    }
  }
  return out.str();
}

std::string experimentCsv(const ExperimentResults& results) {
  std::ostringstream out;
  out << "condition,trial,seed,status,peekaboo_learned,peekaboo_learning_time_s,drumming_learned,drumming_learning_"
         "time_s,"
         "steps,experiences,duration_s\n";
  for (const TrialResult& t : results.trials) {
    out << t.condition << "," << t.trial << "," << t.seed << "," << t.status;
    for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
      const auto& o = t.outcomes[static_cast<size_t>(b)];
      out << "," << (o.learned ? "true" : "false") << "," << (o.learned ? format("%.1f", *o.learningTime_s) : "");
    }
    out << "," << t.steps << "," << t.experiences << "," << format("%.1f", t.duration_s) << "\n";
  }
  return out.str();
}

}  // namespace eiha::app
