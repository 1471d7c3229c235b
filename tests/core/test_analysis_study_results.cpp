// The turns proposed from a log as coded events, and the study tables'
// ordering and tests, on small cases worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/study_results.h"

using namespace eiha::core;

TEST(StudyResults, ReferenceFirstThenThePapersOrderThenByName) {
  auto row = [](int64_t id, const char* condition, bool learned, double time) {
    TrialResultRow r;
    r.trialId = id;
    r.condition = condition;
    r.behaviours[0] = {learned, learned ? std::optional<double>(time) : std::nullopt, 1, 1, 1};
    return r;
  };
  const std::vector<TrialResultRow> rows = {row(4, "zeta", true, 5), row(1, "none", false, 0), row(3, "stm", true, 10),
                                            row(2, "stm", true, 20), row(5, "alpha", true, 7)};
  const StudyResults r = buildStudyResults(rows);
  EXPECT_EQ(r.conditions, (std::vector<std::string>{"stm", "none", "alpha", "zeta"}));
  ASSERT_EQ(r.trials.size(), 5u);
  EXPECT_EQ(r.trials[0].trialId, 2);  // stm trials by id
  EXPECT_EQ(r.trials[1].trialId, 3);
  const ConditionSummary& stm = r.summary(Behaviour::Peekaboo, "stm");
  EXPECT_EQ(stm.times_s, (std::vector<std::optional<double>>{20.0, 10.0}));  // trial 2, then 3
  EXPECT_DOUBLE_EQ(*stm.meanTime_s, 15.0);
  EXPECT_NEAR(*stm.sdTime_s, std::sqrt(50.0), 1e-12);  // (25 + 25) / 1
  // none 0/1 against stm 2/2: [2,0; 0,1], successes 2 of 3, x = 1..2:
  // P(2) = C(2,2) C(1,0) / C(3,2) = 1/3: one-sided 1/3.
  const ConditionSummary& none = r.summary(Behaviour::Peekaboo, "none");
  EXPECT_NEAR(none.fisher->greater, 1.0 / 3.0, 1e-12);
  EXPECT_FALSE(none.permutation);
  EXPECT_EQ(r.summary(Behaviour::Peekaboo, "zeta").permutation->samples, 1000);
  // Drumming: no trial learned it anywhere.
  EXPECT_EQ(r.summary(Behaviour::Drumming, "stm").successes, 0);
  EXPECT_FALSE(r.summary(Behaviour::Drumming, "stm").meanTime_s);

  StudyOptions truncated;
  truncated.reference = "truncated";
  EXPECT_THROW(buildStudyResults(rows, truncated), std::invalid_argument);
  EXPECT_TRUE(buildStudyResults({}, truncated).conditions.empty());
  EXPECT_THROW(r.summary(Behaviour::Peekaboo, "long"), std::out_of_range);
}
