#include "tests/app/support_results_study.h"

#include "core/analysis/coded_turns.h"
#include "sessions/annotation_dao.h"
#include "sessions/database.h"
#include "sessions/trial_dao.h"

namespace eiha::app::testing {

namespace L = core::coding_labels;

std::vector<core::LabelledInterval> codedGame(bool peekaboo, int64_t start_ms, std::optional<int64_t> learningTime_ms) {
  const std::string robot(peekaboo ? L::kRobotPeekaboo : L::kRobotDrumming);
  const std::string human(peekaboo ? L::kHumanPeekaboo : L::kHumanDrumming);
  std::vector<core::LabelledInterval> events;
  auto turn = [&](int64_t at, bool answered) {
    events.push_back({robot, at, at + 2000});
    if (answered) events.push_back({human, at + 2000, at + 3000});
  };
  if (!learningTime_ms) {
    turn(start_ms, true);
    turn(start_ms + 5000, true);
    turn(start_ms + 10000, false);
    return events;
  }
  if (*learningTime_ms > 12000) turn(start_ms, false);
  const int64_t p = start_ms + *learningTime_ms - 12000;
  for (int k = 0; k < 3; ++k) turn(p + 5000 * k, true);
  return events;
}

void buildResultsStudy(const std::string& databasePath) {
  using T = std::optional<int64_t>;
  struct Trial {
    const char* condition;
    T peekaboo, drumming;
  };
  const std::vector<Trial> trials = {
      {"stm", 20000, 100000},      {"stm", 30000, 120000},       {"stm", 40000, 140000},
      {"stm", 50000, 160000},      {"stm", 60000, std::nullopt}, {"truncated", 25000, 300000},
      {"truncated", 35000, 320000}, {"truncated", 45000, std::nullopt}, {"truncated", std::nullopt, 340000},
      {"truncated", 55000, std::nullopt}, {"none", 30000, std::nullopt}, {"none", 30000, std::nullopt},
      {"none", 30000, std::nullopt}, {"none", 30000, std::nullopt},      {"none", 30000, std::nullopt},
      {"stm", 20000, 100000}};
  sessions::Database db;
  db.openOrThrow(databasePath);
  sessions::TrialDao trialDao(db.connection());
  sessions::AnnotationDao annotations(db.connection());
  for (size_t i = 0; i < trials.size(); ++i) {
    const Trial& t = trials[i];
    const int64_t id = trialDao.insert({"results-test", "P01", t.condition, "{}", i + 1, "{}", ""}, "");
    trialDao.finish(id, {i + 1 == trials.size() ? "aborted" : "complete", "", 600000});
    std::vector<core::LabelledInterval> events = codedGame(true, 0, t.peekaboo);
    for (const auto& e : codedGame(false, 200000, t.drumming)) events.push_back(e);
    for (const auto& e : events) {
      annotations.insert({0, id, "anna", "turns", e.label, e.start_ms, e.end_ms, "manual", "", ""});
      if (std::string(t.condition) == "stm")
        annotations.insert({0, id, "ben", "turns", e.label, e.start_ms + 200, e.end_ms + 200, "manual", "", ""});
    }
    // A proposal nobody accepted is not anna's coding: counted, this other
    // robot action between the first and second turn of the run would break it.
    if (t.peekaboo) {
      const int64_t at = *t.peekaboo - 12000 + 3500;
      annotations.insert({0, id, "anna", "turns", std::string(L::kOtherRobotAction), at, at + 500, "proposed", "", ""});
    }
  }
}

}  // namespace eiha::app::testing
