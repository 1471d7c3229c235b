// Trial diagnostics: every measurement on a hand-built log, pooling, CSV, and a short end-to-end run.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QProcess>
#include <QTemporaryDir>
#include <fstream>
#include <map>
#include <sstream>

#include "app/runtime/diagnostics.h"
#include "app/runtime/experiment.h"
#include "app/runtime/parameters_json.h"

using namespace eiha::app;
using eiha::core::ActionId;
using eiha::core::TrialEvent;

namespace {

TrialEvent ev(int64_t t_ms, const std::string& kind, const std::string& detail = "") {
  return {t_ms, kind, 0.0, detail};
}
std::string action(const std::string& name) { return R"({"action":")" + name + "\"}"; }

/// Robot action `name` from start to end (start and end events).
void act(std::vector<TrialEvent>& events, int64_t start_ms, int64_t end_ms, const std::string& name) {
  events.push_back(ev(start_ms, "action_start", action(name)));
  events.push_back(ev(end_ms, "action_end", action(name)));
}

StepRecord step(int64_t t_ms, ActionId executing, std::optional<ActionId> chosen, bool random, double hide, double drum,
                size_t experiences) {
  StepRecord s;
  s.t_ms = t_ms;
  s.executing = executing;
  s.chosen = chosen;
  s.randomCandidate = random;
  s.hideScore = hide;
  s.drumScore = drum;
  s.experienceCount = experiences;
  return s;
}

void sortByTime(std::vector<TrialEvent>& events) {
  std::stable_sort(events.begin(), events.end(),
                   [](const TrialEvent& a, const TrialEvent& b) { return a.t_ms < b.t_ms; });
}

// Scenario A (STM window W = 2 s). Robot actions (ms):
//   a0 hide-face 0-1000, a1 home 1000-2000            -> peek-a-boo turn P1 (closing 1000)
//   a2 left-arm-wave 2500-5500                        -> a break (an unrelated action)
//   a3 no-op 5500-6000, a4 hide-face 6000-7000, a5 home 7000-8000  -> P2 (closing 7000)
//   a6 no-op 9500-10000, a7 hide-face 10000-11000, a8 home 11000-12000 -> P3 (closing 11000)
//   a9 start-drum 12000-12800, a10 no-op 12800-13000, a11 drum-hit 13000-13600,
//   a12 right-arm-down 13600-14600                    -> drumming turn D1 (closing 13600)
// Partner: hide 1500-3000 (answer), hide 8200-9000 (answer), drum 14000-15000 (answer, beats
// at 14000 and 14500), hide 16000-17000 (offer), retires from drumming at 17500; robot beat at 13300.
// Face lost 1600-3000, 18500-21500, 25000-25500; gaze robot_face from 0, away 18000-22000.
std::vector<TrialEvent> scenarioEvents() {
  std::vector<TrialEvent> e;
  act(e, 0, 1000, "hide-face");
  act(e, 1000, 2000, "home");
  act(e, 2500, 5500, "left-arm-wave");
  act(e, 5500, 6000, "no-op");
  act(e, 6000, 7000, "hide-face");
  act(e, 7000, 8000, "home");
  act(e, 9500, 10000, "no-op");
  act(e, 10000, 11000, "hide-face");
  act(e, 11000, 12000, "home");
  act(e, 12000, 12800, "start-drum");
  act(e, 12800, 13000, "no-op");
  act(e, 13000, 13600, "drum-hit");
  act(e, 13600, 14600, "right-arm-down");
  const std::string answer = R"({"reason":"answer"})", offer = R"({"reason":"offer"})";
  e.push_back(ev(1500, "partner_hide_start", answer));
  e.push_back(ev(3000, "partner_hide_end", answer));
  e.push_back(ev(8200, "partner_hide_start", answer));
  e.push_back(ev(9000, "partner_hide_end", answer));
  e.push_back(ev(14000, "partner_drum_start", answer));
  e.push_back(ev(14000, "beat", R"({"source":"partner"})"));
  e.push_back(ev(14500, "beat", R"({"source":"partner"})"));
  e.push_back(ev(15000, "partner_drum_end", answer));
  e.push_back(ev(13300, "beat", R"({"source":"robot"})"));
  e.push_back(ev(16000, "partner_hide_start", offer));
  e.push_back(ev(17000, "partner_hide_end", offer));
  e.push_back(ev(17500, "partner_retires", R"({"game":"drumming"})"));
  e.push_back(ev(1600, "face_lost"));
  e.push_back(ev(3000, "face_found"));
  e.push_back(ev(18500, "face_lost"));
  e.push_back(ev(21500, "face_found"));
  e.push_back(ev(25000, "face_lost"));
  e.push_back(ev(25500, "face_found"));
  e.push_back(ev(0, "gaze", R"({"target":"robot_face"})"));
  e.push_back(ev(18000, "gaze", R"({"target":"away"})"));
  e.push_back(ev(22000, "gaze", R"({"target":"robot_face"})"));
  e.push_back(ev(500, "marker", R"({"label":"ignored"})"));
  sortByTime(e);
  return e;
}

// 22 step records: the selections at the action starts plus frames with hide or drum score.
std::vector<StepRecord> scenarioSteps() {
  using A = ActionId;
  return {
      step(0, A::Home, A::HideFace, true, 0, 0, 0),               //  1
      step(1000, A::HideFace, A::Home, true, 0, 0, 2),            //  2
      step(2000, A::Home, {}, false, 0.5, 0, 4),                  //  3 hide: partner hide 1500-3000 in (0, 2000]
      step(2500, A::Home, A::LeftArmWave, false, 0, 0, 5),        //  4
      step(4500, A::LeftArmWave, {}, false, 0.3, 0, 6),           //  5 hide: 1500-3000 meets (2500, 4500]
      step(5000, A::LeftArmWave, {}, false, 0.2, 0, 7),           //  6 hide: (3000, 5000] misses 1500-3000: other
      step(5500, A::LeftArmWave, A::NoOp, false, 0, 0, 8),        //  7
      step(6000, A::NoOp, A::HideFace, false, 0, 0, 9),           //  8
      step(7000, A::HideFace, A::Home, false, 0, 0, 10),          //  9
      step(9500, A::Home, A::NoOp, false, 0, 0, 12),              // 10
      step(10000, A::NoOp, A::HideFace, true, 0, 0, 12),          // 11
      step(11000, A::HideFace, A::Home, false, 0, 0, 13),         // 12
      step(12000, A::Home, A::StartDrum, false, 0, 0, 14),        // 13
      step(12800, A::StartDrum, A::NoOp, false, 0, 0, 14),        // 14
      step(13000, A::NoOp, A::DrumHit, true, 0, 0, 15),           // 15
      step(13600, A::DrumHit, A::RightArmDown, false, 0, 0, 15),  // 16
      step(14500, A::RightArmDown, {}, false, 0, 0.4, 15),        // 17 drum > 0
      step(17500, A::RightArmDown, {}, false, 0.4, 0, 13),        // 18 hide: offer 16000-17000 in (15500, 17500]
      step(20000, A::RightArmDown, {}, false, 0.6, 0, 12),        // 19 hide: look-away loss 18500-21500
      step(23000, A::RightArmDown, {}, false, 0.7, 0, 12),        // 20 hide: 18500-21500 meets (21000, 23000]
      step(25400, A::RightArmDown, {}, false, 0.1, 0, 11),        // 21 hide: loss 25000-25500, gaze on face: other
      step(26000, A::RightArmDown, {}, false, 0, 0.2, 11),        // 22 drum > 0
  };
}

// Scenario B: three answered peek-a-boo turns in a row (learned), no overlap.
//   hide-face 0-1000, home 1000-2000, partner hide 1200-2200; hide-face 3000-4000, home 4000-5000,
//   hide 4200-5200; hide-face 6000-7000, home 7000-8000, hide 7200-8200.
std::vector<TrialEvent> learnedEvents() {
  std::vector<TrialEvent> e;
  const std::string answer = R"({"reason":"answer"})";
  for (int64_t t : {0, 3000, 6000}) {
    act(e, t, t + 1000, "hide-face");
    act(e, t + 1000, t + 2000, "home");
    e.push_back(ev(t + 1200, "partner_hide_start", answer));
    e.push_back(ev(t + 2200, "partner_hide_end", answer));
  }
  sortByTime(e);
  return e;
}

std::vector<StepRecord> learnedSteps() {
  return {step(0, ActionId::Home, ActionId::HideFace, true, 0, 0, 3), step(8200, ActionId::Home, {}, false, 0, 0, 5)};
}

/// CSV text -> rows of fields (no quoting needed in these files).
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::string field;
    std::stringstream l(line);
    while (std::getline(l, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.push_back("");
    rows.push_back(fields);
  }
  return rows;
}

std::map<std::string, std::string> csvRow(const std::vector<std::vector<std::string>>& rows, size_t row) {
  std::map<std::string, std::string> out;
  EXPECT_EQ(rows[row].size(), rows[0].size()) << "row " << row;
  for (size_t i = 0; i < rows[0].size() && i < rows[row].size(); ++i) out[rows[0][i]] = rows[row][i];
  return out;
}

std::string readFile(const QString& path) {
  std::ifstream in(path.toStdString());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

constexpr size_t kPeekaboo = 0, kDrumming = 1;
size_t idx(ActionId a) { return static_cast<size_t>(a); }

}  // namespace

TEST(Diagnostics, StepRecordTakesTheRandomCandidateFromTheSelection) {
  eiha::core::AgentSnapshot s;
  s.t_ms = 300;
  s.hideScore = 0.25;
  s.executing = ActionId::LeftArmWave;
  s.experienceCount = 7;
  EXPECT_FALSE(StepRecord::from(s).randomCandidate);  // no selection at this step
  EXPECT_FALSE(StepRecord::from(s).chosen);
  s.chosen = ActionId::Home;
  s.selection = eiha::core::Selection{ActionId::Home, -1, 0, false, 3.0};
  const StepRecord random = StepRecord::from(s);
  EXPECT_TRUE(random.randomCandidate);
  EXPECT_EQ(random.chosen, ActionId::Home);
  EXPECT_EQ(random.t_ms, 300);
  EXPECT_EQ(random.hideScore, 0.25);
  EXPECT_EQ(random.executing, ActionId::LeftArmWave);
  EXPECT_EQ(random.experienceCount, 7u);
  s.selection->neighbourIndex = 2;
  EXPECT_FALSE(StepRecord::from(s).randomCandidate);
}

TEST(Diagnostics, HandBuiltLogGivesTheHandCountedNumbers) {
  const TrialDiagnostics d = diagnoseTrial(scenarioEvents(), scenarioSteps(), 2.0);

  EXPECT_EQ(d.frames, 22);
  // Selections: 0, 1000, 2500, 5500, 6000, 7000, 9500 (bin 0-10 s: 7, random at 0 and 1000: 2)
  // and 10000, 11000, 12000, 12800, 13000, 13600 (bin 10-30 s: 6, random at 10000 and 13000: 2).
  EXPECT_EQ(d.selections, 13);
  EXPECT_EQ(d.randomSelections, 4);
  EXPECT_EQ(d.binSelections[0], 7);
  EXPECT_EQ(d.binRandom[0], 2);
  EXPECT_DOUBLE_EQ(*d.randomShare(0), 2.0 / 7.0);
  EXPECT_EQ(d.binSelections[1], 6);
  EXPECT_DOUBLE_EQ(*d.randomShare(1), 2.0 / 6.0);
  for (size_t b = 2; b < kDiagnosticsBins; ++b) EXPECT_FALSE(d.randomShare(b)) << b;

  // Chosen: hide-face 3 (0, 6000, 10000), home 3 (1000, 7000, 11000), no-op 3 (5500, 9500, 12800),
  // left-arm-wave, start-drum, drum-hit, right-arm-down 1 each: 13.
  EXPECT_EQ(d.chosen[idx(ActionId::HideFace)], 3);
  EXPECT_EQ(d.chosen[idx(ActionId::Home)], 3);
  EXPECT_EQ(d.chosen[idx(ActionId::NoOp)], 3);
  EXPECT_EQ(d.chosen[idx(ActionId::LeftArmWave)], 1);
  EXPECT_EQ(d.chosen[idx(ActionId::StartDrum)], 1);
  EXPECT_EQ(d.chosen[idx(ActionId::DrumHit)], 1);
  EXPECT_EQ(d.chosen[idx(ActionId::RightArmDown)], 1);
  EXPECT_EQ(d.chosen[idx(ActionId::RightArmWave)], 0);
  // Executing per frame: home steps 1, 3, 4, 10, 13 = 5; hide-face 2, 9, 12 = 3; left-arm-wave 5-7 = 3;
  // no-op 8, 11, 15 = 3; start-drum 14 = 1; drum-hit 16 = 1; right-arm-down 17-22 = 6 (sum 22).
  EXPECT_EQ(d.executing[idx(ActionId::Home)], 5);
  EXPECT_EQ(d.executing[idx(ActionId::HideFace)], 3);
  EXPECT_EQ(d.executing[idx(ActionId::LeftArmWave)], 3);
  EXPECT_EQ(d.executing[idx(ActionId::NoOp)], 3);
  EXPECT_EQ(d.executing[idx(ActionId::StartDrum)], 1);
  EXPECT_EQ(d.executing[idx(ActionId::DrumHit)], 1);
  EXPECT_EQ(d.executing[idx(ActionId::RightArmDown)], 6);

  // Turns: P1, P2, P3 and D1. P1 answered by the hide at 1500 (in [1000, 2500): closing to the wave),
  // P2 by the hide at 8200 (in [7000, 10000): the no-op at 9500 does not count), P3 not (nothing in
  // [11000, 12000)), D1 by the drum turn at 14000 (>= 13600, no later action).
  const auto& peekaboo = d.games[kPeekaboo];
  const auto& drumming = d.games[kDrumming];
  EXPECT_EQ(peekaboo.robotTurns, 3);
  EXPECT_EQ(peekaboo.answeredTurns, 2);
  EXPECT_EQ(drumming.robotTurns, 1);
  EXPECT_EQ(drumming.answeredTurns, 1);
  // Overlap: after P1 the wave starts at 2500 while the hide 1500-3000 runs (1); after P2 the next
  // non-no-op action (hide-face at 10000) starts after the hide's end at 9000 (0); D1 has no next action.
  EXPECT_EQ(peekaboo.answersOverlapping, 1);
  EXPECT_EQ(drumming.answersOverlapping, 0);
  // Runs: P1 (1), the wave breaks, P2 (1), P3 unanswered (0): not learned.
  EXPECT_EQ(peekaboo.learned, 0);
  EXPECT_EQ(drumming.learned, 0);
  EXPECT_EQ(peekaboo.partnerAnswers, 2);
  EXPECT_EQ(peekaboo.partnerOffers, 1);
  EXPECT_EQ(drumming.partnerAnswers, 1);
  EXPECT_EQ(drumming.partnerOffers, 0);
  EXPECT_EQ(peekaboo.partnerRetires, 0);
  EXPECT_EQ(drumming.partnerRetires, 1);
  EXPECT_EQ(d.partnerBeats, 2);
  EXPECT_EQ(d.robotBeats, 1);

  // Hide reward: frames 3, 5, 6, 18, 19, 20, 21 = 7; partner hide in the window: 3, 5, 18 = 3;
  // look-away (loss 18500-21500 within away 18000-22000): 19, 20 = 2; other: 6, 21 = 2.
  EXPECT_EQ(d.hideFrames, 7);
  EXPECT_EQ(d.hideFromPartner, 3);
  EXPECT_EQ(d.hideFromLookAway, 2);
  EXPECT_EQ(d.hideOther, 2);
  EXPECT_EQ(d.drumFrames, 2);  // frames 17 and 22

  // Experiences: 0+2+4+5+6+7+8+9+10+12+12+13+14+14+15+15+15+13+12+12+11+11 = 220 over 22 frames.
  EXPECT_DOUBLE_EQ(*d.experiencesMean(), 10.0);
  EXPECT_EQ(d.experiencesMax, 15u);
  EXPECT_DOUBLE_EQ(d.experiencesAtEnd(), 11.0);

  // After start-drum (12000) the no-op (12800) is skipped: drum-hit (13000).
  for (size_t a = 0; a < d.afterStartDrum.size(); ++a)
    EXPECT_EQ(d.afterStartDrum[a], a == idx(ActionId::DrumHit) ? 1 : 0) << a;
}

TEST(Diagnostics, WindowLengthDecidesTheHideSource) {
  // With W = 3 s the frame at 5000 ms sees (2000, 5000], which meets the hide 1500-3000: partner 4, other 1.
  const TrialDiagnostics d = diagnoseTrial(scenarioEvents(), scenarioSteps(), 3.0);
  EXPECT_EQ(d.hideFromPartner, 4);
  EXPECT_EQ(d.hideFromLookAway, 2);
  EXPECT_EQ(d.hideOther, 1);
}

// The observer's window is what the memory holds at the 10 Hz frame rate:
// stm 10 Hz x 4 s = 40 samples = 4 s; original-stm 20 x 4 = 80 samples = 8 s;
// original-truncated 20 x 1 = 20 samples = 2 s.
TEST(Diagnostics, ObserverWindowIsTheSamplesTheMemoryHolds) {
  const std::map<std::string, double> expected{{"stm", 4.0}, {"original-stm", 8.0}, {"original-truncated", 2.0}};
  for (const auto& [preset, window_s] : expected) {
    TrialInfo info;
    info.parametersJson = QJsonDocument(parametersToJson(*eiha::core::EngineParameters::preset(preset)))
                              .toJson(QJsonDocument::Compact)
                              .toStdString();
    DiagnosticsObserver observer;
    observer.trialStarted(info, eiha::core::SensorLayout::paperDefault());
    EXPECT_DOUBLE_EQ(observer.stmWindow_s(), window_s) << preset;
  }
}

TEST(Diagnostics, PoolingSumsCountsAndAveragesPerTrial) {
  TrialDiagnostics b = diagnoseTrial(learnedEvents(), learnedSteps(), 4.0);
  // Three turns, each answered ([1000, 3000), [4000, 6000), [7000, end)): learned at the end of the
  // third home, 8000 ms, from the first hide-face at 0: 8.0 s. The hide 1200-2200 has ended before the
  // next hide-face at 3000 (no overlap), likewise 4200-5200 before 6000.
  EXPECT_EQ(b.games[kPeekaboo].robotTurns, 3);
  EXPECT_EQ(b.games[kPeekaboo].answeredTurns, 3);
  EXPECT_EQ(b.games[kPeekaboo].answersOverlapping, 0);
  EXPECT_EQ(b.games[kPeekaboo].learned, 1);
  EXPECT_DOUBLE_EQ(b.games[kPeekaboo].learningTimeSum_s, 8.0);

  TrialDiagnostics pooled;
  pooled.condition = "pooled";
  pooled.trials = 0;
  pooled.add(diagnoseTrial(scenarioEvents(), scenarioSteps(), 2.0));
  pooled.add(b);
  EXPECT_EQ(pooled.trials, 2);
  EXPECT_EQ(pooled.frames, 24);                       // 22 + 2
  EXPECT_EQ(pooled.binSelections[0], 8);              // 7 + 1
  EXPECT_DOUBLE_EQ(*pooled.randomShare(0), 3.0 / 8);  // (2 + 1) / 8
  EXPECT_EQ(pooled.games[kPeekaboo].robotTurns, 6);   // 3 + 3
  EXPECT_EQ(pooled.games[kPeekaboo].answeredTurns, 5);
  EXPECT_EQ(pooled.games[kPeekaboo].learned, 1);
  EXPECT_DOUBLE_EQ(*pooled.experiencesMean(), 228.0 / 24.0);  // (220 + 3 + 5) / 24
  EXPECT_EQ(pooled.experiencesMax, 15u);
  EXPECT_DOUBLE_EQ(pooled.experiencesAtEnd(), 8.0);  // (11 + 5) / 2

  // CSV: one header, one row per record, every row as wide as the header.
  pooled.trial = -1;
  const auto rows = parseCsv(diagnosticsCsv({pooled}));
  ASSERT_EQ(rows.size(), 2u);
  const auto row = csvRow(rows, 1);
  EXPECT_EQ(row.at("condition"), "pooled");
  EXPECT_EQ(row.at("trial"), "all");
  EXPECT_EQ(row.at("trials"), "2");
  EXPECT_EQ(row.at("random_share_0_10s"), "0.3750");
  EXPECT_EQ(row.at("random_share_30_60s"), "");  // no selection there
  EXPECT_EQ(row.at("peekaboo_robot_turns"), "6");
  EXPECT_EQ(row.at("peekaboo_answers_overlapping_next"), "1");
  EXPECT_EQ(row.at("peekaboo_mean_learning_time_s"), "8.000");
  EXPECT_EQ(row.at("hide_look_away"), "2");
  EXPECT_EQ(row.at("hide_partner_hide_share"), "0.4286");  // 3 / 7
  EXPECT_EQ(row.at("experiences_end"), "8.000");
  EXPECT_EQ(row.at("after_start_drum_drum_hit"), "1");
  EXPECT_EQ(row.at("time_share_right_arm_down"), "0.2500");  // 6 / 24
}

TEST(Diagnostics, TableNamesEveryCondition) {
  TrialDiagnostics d = diagnoseTrial(scenarioEvents(), scenarioSteps(), 2.0);
  d.condition = "stm";
  d.trial = 0;
  const std::string text = formatDiagnostics({d}, {d});
  EXPECT_NE(text.find("Random candidate"), std::string::npos);
  EXPECT_NE(text.find("0.286 (7)"), std::string::npos);        // 2 / 7 random in 0-10 s
  EXPECT_NE(text.find("drum-hit 100.0%"), std::string::npos);  // after start-drum
}

// 2 conditions x 1 trial x 0.5 min, run with 1 and with 2 jobs.
TEST(Diagnostics, ExperimentRunWritesTheFilesAndDoesNotDependOnJobs) {
  ExperimentConfig config;
  config.conditions = {"stm", "none"};
  config.trials = 1;
  config.minutes = 0.5;
  config.seed = 4;
  config.diagnostics = true;
  const ExperimentResults one = runExperiment(config);
  config.jobs = 2;
  const ExperimentResults two = runExperiment(config);
  ASSERT_EQ(one.trials.size(), 2u);
  for (const TrialResult& t : one.trials) {
    ASSERT_TRUE(t.diagnostics) << t.condition;
    const TrialDiagnostics& d = *t.diagnostics;
    EXPECT_EQ(d.condition, t.condition);
    EXPECT_EQ(d.trial, 0);
    EXPECT_EQ(d.seed, t.seed);
    EXPECT_EQ(d.frames, t.steps);  // one record per agent step
    EXPECT_EQ(d.frames, 301);      // 0, 100, ..., 30000 ms
    EXPECT_DOUBLE_EQ(d.experiencesAtEnd(), static_cast<double>(t.experiences));
    for (size_t g = 0; g < 2; ++g) {  // the same turns as the trial's own analysis
      EXPECT_EQ(d.games[g].robotTurns, t.outcomes[g].robotTurns);
      EXPECT_EQ(d.games[g].answeredTurns, t.outcomes[g].answeredTurns);
    }
    EXPECT_GT(d.selections, 0);
    EXPECT_LE(d.selections, d.frames);
    EXPECT_EQ(d.binSelections[0] + d.binSelections[1], d.selections);  // 30 s: only 0-10 and 10-30
    EXPECT_EQ(d.hideFromPartner + d.hideFromLookAway + d.hideOther, d.hideFrames);
  }
  EXPECT_EQ(one.trials[1].diagnostics->hideFrames, 0);  // no STM, no hide score
  EXPECT_EQ(diagnosticsCsv(trialDiagnostics(one)), diagnosticsCsv(trialDiagnostics(two)));
  EXPECT_EQ(diagnosticsCsv(poolByCondition(one)), diagnosticsCsv(poolByCondition(two)));

  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString out = dir.filePath(QStringLiteral("diag"));  // created by the writer
  writeDiagnosticsFiles(one, out.toStdString());
  for (const char* name : {"diagnostics_trials.csv", "diagnostics_conditions.csv", "diagnostics.txt"})
    EXPECT_TRUE(QFile::exists(out + "/" + name)) << name;
  const auto trials = parseCsv(readFile(out + "/diagnostics_trials.csv"));
  ASSERT_EQ(trials.size(), 3u);  // header + 2 trials
  EXPECT_EQ(csvRow(trials, 1).at("condition"), "stm");
  EXPECT_EQ(csvRow(trials, 2).at("condition"), "none");
  EXPECT_EQ(csvRow(trials, 1).at("frames"), "301");
  const auto conditions = parseCsv(readFile(out + "/diagnostics_conditions.csv"));
  ASSERT_EQ(conditions.size(), 3u);
  EXPECT_EQ(csvRow(conditions, 1).at("trial"), "all");
  EXPECT_EQ(csvRow(conditions, 1).at("trials"), "1");
  const std::string text = readFile(out + "/diagnostics.txt");
  EXPECT_NE(text.find("Hide reward"), std::string::npos);
  EXPECT_NE(text.find("none"), std::string::npos);
}

// The CLI: eiha diagnose --out (1 trial x 0.2 min), when the eiha binary is built.
TEST(Diagnostics, DiagnoseCommandPrintsAndWrites) {
  const QString eiha = QStringLiteral(EIHA_BINARY_DIR "/app/eiha");
  if (!QFile::exists(eiha)) GTEST_SKIP() << "eiha not built";
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  QProcess process;
  process.start(eiha, {"diagnose", "--conditions", "stm", "--trials", "1", "--minutes", "0.2", "--out", dir.path()});
  ASSERT_TRUE(process.waitForFinished(120000));
  EXPECT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
  const std::string printed = process.readAllStandardOutput().toStdString();
  EXPECT_NE(printed.find("Random candidate"), std::string::npos);
  const auto rows = parseCsv(readFile(dir.filePath("diagnostics_trials.csv")));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(csvRow(rows, 1).at("frames"), "121");  // 0, 100, ..., 12000 ms
  EXPECT_TRUE(QFile::exists(dir.filePath("diagnostics_conditions.csv")));
  EXPECT_TRUE(QFile::exists(dir.filePath("diagnostics.txt")));

  process.start(eiha, {"diagnose", "--partner", "robot"});
  ASSERT_TRUE(process.waitForFinished(20000));
  EXPECT_NE(process.exitCode(), 0);
  EXPECT_NE(process.readAllStandardError().toStdString().find("robot"), std::string::npos);
}
