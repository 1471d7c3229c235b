// Agreement between two codings: Cohen's kappa on a time grid and event
// agreement with a tolerance, against values worked out by hand.
#include <gtest/gtest.h>

#include "core/analysis/agreement.h"

using namespace eiha::core;

namespace {

const LabelKappa& labelKappa(const GridAgreement& g, const std::string& label) {
  for (const auto& l : g.labels)
    if (l.label == label) return l;
  throw std::runtime_error("no label " + label);
}

const LabelEventAgreement& labelEvents(const EventAgreement& e, const std::string& label) {
  for (const auto& l : e.labels)
    if (l.label == label) return l;
  throw std::runtime_error("no label " + label);
}

}  // namespace

// A: x [0,400), y [600,1000); B: x [0,300), y [500,1000). Grid 100 ms, span
// 1000 ms: 10 cells with centres 50, 150, ..., 950.
//   A: x x x x - - y y y y      B: x x x - - y y y y y
// Confusion (rows A, columns B; order x, y, (none)):
//   x:    3 0 1
//   y:    0 4 0
//   none: 0 1 1
// p_o = 8/10; rows (4,4,2), columns (3,5,2): p_e = (12 + 20 + 4) / 100 = 0.36;
// kappa = 0.44 / 0.64 = 0.6875.
// Label x: both 3, only A 1, only B 0, neither 6: p_o 0.9, p_e = .4*.3 + .6*.7 = .54,
// kappa = .36 / .46. Label y: both 4, only B 1, neither 5: p_e = .4*.5 + .6*.5 = .5, kappa 0.8.
TEST(GridAgreement, KappaAndConfusionMatrixByHand) {
  const std::vector<LabelledInterval> a = {{"x", 0, 400}, {"y", 600, 1000}};
  const std::vector<LabelledInterval> b = {{"x", 0, 300}, {"y", 500, 1000}};
  const GridAgreement g = gridAgreement(a, b);
  EXPECT_EQ(g.grid_ms, 100);
  EXPECT_EQ(g.span_ms, 1000);
  ASSERT_EQ(g.categories, (std::vector<std::string>{"x", "y", "(none)"}));
  EXPECT_EQ(g.confusion, (std::vector<std::vector<int64_t>>{{3, 0, 1}, {0, 4, 0}, {0, 1, 1}}));
  EXPECT_EQ(g.overall.cells, 10);
  EXPECT_NEAR(g.overall.observedAgreement, 0.8, 1e-12);
  EXPECT_NEAR(g.overall.chanceAgreement, 0.36, 1e-12);
  ASSERT_TRUE(g.overall.kappa);
  EXPECT_NEAR(*g.overall.kappa, 0.6875, 1e-12);

  const LabelKappa& x = labelKappa(g, "x");
  EXPECT_EQ(x.bothPresent, 3);
  EXPECT_EQ(x.onlyA, 1);
  EXPECT_EQ(x.onlyB, 0);
  EXPECT_EQ(x.bothAbsent, 6);
  EXPECT_NEAR(*x.kappa.kappa, 0.36 / 0.46, 1e-12);
  EXPECT_NEAR(*labelKappa(g, "y").kappa.kappa, 0.8, 1e-12);
}

// The same codings on a 200 ms grid (centres 100, 300, 500, 700, 900):
//   A: x x - y y      B: x - y y y
// Confusion x: (1,0,1), y: (0,2,0), none: (0,1,0); p_o = 3/5; rows (2,2,1),
// columns (1,3,1): p_e = (2 + 6 + 1) / 25 = 0.36; kappa = 0.24 / 0.64 = 0.375.
TEST(GridAgreement, GridWidthChangesTheValue) {
  const std::vector<LabelledInterval> a = {{"x", 0, 400}, {"y", 600, 1000}};
  const std::vector<LabelledInterval> b = {{"x", 0, 300}, {"y", 500, 1000}};
  const GridAgreement g = gridAgreement(a, b, 200);
  EXPECT_EQ(g.confusion, (std::vector<std::vector<int64_t>>{{1, 0, 1}, {0, 2, 0}, {0, 1, 0}}));
  EXPECT_NEAR(*g.overall.kappa, 0.375, 1e-12);
}

// Overlapping labels form a combined category. A: r [0,300), h [200,500);
// B: r [0,300), h [300,500). Cells (centres 50..450): A r, r, h + r, h, h;
// B r, r, r, h, h. Categories h, h + r, r, (none). Diagonal 4 of 5: p_o 0.8;
// rows (2,1,2,0), columns (2,0,3,0): p_e = (4 + 0 + 6) / 25 = 0.4; kappa = 0.4/0.6.
TEST(GridAgreement, OverlappingLabelsCombine) {
  const GridAgreement g = gridAgreement({{"r", 0, 300}, {"h", 200, 500}}, {{"r", 0, 300}, {"h", 300, 500}});
  ASSERT_EQ(g.categories, (std::vector<std::string>{"h", "h + r", "r", "(none)"}));
  EXPECT_EQ(g.confusion[1][2], 1);  // A coded both, B only r
  EXPECT_NEAR(*g.overall.kappa, 2.0 / 3.0, 1e-12);
}

TEST(GridAgreement, UndefinedWhenBothCodersUseOneCategoryAndBadInputIsNamed) {
  const GridAgreement g = gridAgreement({{"x", 0, 1000}}, {{"x", 0, 1000}});
  EXPECT_NEAR(g.overall.observedAgreement, 1.0, 1e-12);
  EXPECT_FALSE(g.overall.kappa);  // p_e = 1
  // An explicit span adds uncoded cells: 10 of x, 10 of (none) for both: kappa 1.
  EXPECT_NEAR(*gridAgreement({{"x", 0, 1000}}, {{"x", 0, 1000}}, 100, 2000).overall.kappa, 1.0, 1e-12);
  EXPECT_THROW(gridAgreement({{"x", 0, 10}}, {}, 0), std::invalid_argument);
  try {
    gridAgreement({{"x", 500, 100}}, {});
    FAIL() << "accepted an event that ends before it starts";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
  }
}

// Label t: A [1000,2000] [5000,6000] [9000,9500], B [1300,2200] [5600,6000] [20000,21000].
// With 500 ms tolerance only A1-B1 match (starts 300 apart, ends 200); A2-B2 starts 600 apart.
// P = R = 1/3, F1 = 2/6. Label u: A [0,100], B [400,600] (400 and 500 apart: within, the
// tolerance is inclusive) and [0,50] (0 and 50 apart, the closer): one match, P 1/2, R 1, F1 2/3.
// Overall: A 4, B 5, matched 2: P 2/5, R 2/4, F1 4/9.
TEST(EventAgreement, PrecisionRecallF1ByHand) {
  const std::vector<LabelledInterval> a = {{"t", 1000, 2000}, {"t", 5000, 6000}, {"t", 9000, 9500}, {"u", 0, 100}};
  const std::vector<LabelledInterval> b = {
      {"t", 1300, 2200}, {"t", 5600, 6000}, {"t", 20000, 21000}, {"u", 400, 600}, {"u", 0, 50}};
  const EventAgreement e = eventAgreement(a, b);
  EXPECT_EQ(e.tolerance_ms, 500);
  const auto& t = labelEvents(e, "t");
  EXPECT_EQ(t.matched, 1);
  EXPECT_NEAR(*t.precision, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(*t.recall, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(*t.f1, 1.0 / 3.0, 1e-12);
  const auto& u = labelEvents(e, "u");
  EXPECT_NEAR(*u.precision, 0.5, 1e-12);
  EXPECT_NEAR(*u.recall, 1.0, 1e-12);
  EXPECT_NEAR(*u.f1, 2.0 / 3.0, 1e-12);
  EXPECT_EQ(e.overall.eventsA, 4);
  EXPECT_EQ(e.overall.eventsB, 5);
  EXPECT_NEAR(*e.overall.precision, 0.4, 1e-12);
  EXPECT_NEAR(*e.overall.recall, 0.5, 1e-12);
  EXPECT_NEAR(*e.overall.f1, 4.0 / 9.0, 1e-12);
  EXPECT_EQ(e.pairs, (std::vector<std::pair<size_t, size_t>>{{0, 0}, {3, 4}}));
  // With 250 ms the starts of A1 and B1 (300 ms apart) are too far: no t matches.
  EXPECT_EQ(labelEvents(eventAgreement(a, b, 250), "t").matched, 0);
}

// Where greedy matching by time fails: A1 [1000,2000], A2 [1500,2500];
// B1 [1100,2100] (100/100 from A1, 400/400 from A2), B2 [600,1600] (400/400
// from A1, 900 from A2: too far). Greedy takes the closest pair A1-B1 and
// leaves A2 and B2 unmatched; the assignment pairs A1-B2 and A2-B1: 2 matches.
TEST(EventAgreement, OneToOneMatchingFindsMoreThanGreedy) {
  const std::vector<LabelledInterval> a = {{"t", 1000, 2000}, {"t", 1500, 2500}};
  const std::vector<LabelledInterval> b = {{"t", 1100, 2100}, {"t", 600, 1600}};
  const EventAgreement e = eventAgreement(a, b);
  EXPECT_EQ(e.overall.matched, 2);
  EXPECT_EQ(e.pairs, (std::vector<std::pair<size_t, size_t>>{{0, 1}, {1, 0}}));
  // Consensus: the mean of each pair, by start: [800,1800] and [1300,2300].
  EXPECT_EQ(consensusEvents(a, b),
            (std::vector<LabelledInterval>{{"t", 800, 1800}, {"t", 1300, 2300}}));
}

TEST(EventAgreement, LabelsCodedByOneSideOnly) {
  const EventAgreement e = eventAgreement({{"x", 0, 10}}, {});
  EXPECT_EQ(e.overall.matched, 0);
  EXPECT_FALSE(e.labels[0].precision);  // B coded nothing
  EXPECT_NEAR(*e.labels[0].recall, 0.0, 1e-12);
  EXPECT_NEAR(*e.labels[0].f1, 0.0, 1e-12);
  EXPECT_THROW(eventAgreement({}, {}, -1), std::invalid_argument);
}

// [[4,1,3],[2,0,5],[3,2,2]]: of the six assignments (sums 6, 11, 5, 9, 7, 6 for
// the permutations 012, 021, 102, 120, 201, 210) the minimum is 1 + 2 + 2 = 5.
TEST(Assignment, HungarianByHand) {
  EXPECT_EQ(minimumCostAssignment({{4, 1, 3}, {2, 0, 5}, {3, 2, 2}}), (std::vector<int>{1, 0, 2}));
  // More rows than columns: the costliest row stays unassigned.
  EXPECT_EQ(minimumCostAssignment({{1, 9}, {9, 1}, {5, 5}}), (std::vector<int>{0, 1, -1}));
  EXPECT_TRUE(minimumCostAssignment({}).empty());
}
