#include "app/runtime/diagnostics.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "app/runtime/experiment.h"
#include "app/runtime/parameters_json.h"
#include "app/runtime/text_format.h"
#include "core/analysis/interaction_log.h"

namespace eiha::app {

using eiha::core::ActionId;
using eiha::core::ActionRepertoire;
using eiha::core::Behaviour;
using eiha::core::TrialEvent;

namespace {

constexpr int64_t kOpen_ms = INT64_MAX;  // end of an interval still running at the end of the log

/// A half-open time interval [start_ms, end_ms).
struct Interval {
  int64_t start_ms = 0;
  int64_t end_ms = kOpen_ms;
};

/// Intervals between a start and an end kind (a start while open is ignored; an open one runs on).
std::vector<Interval> intervalsOf(const std::vector<TrialEvent>& events, const std::string& startKind,
                                  const std::string& endKind) {
  std::vector<Interval> out;
  bool open = false;
  for (const TrialEvent& e : events) {
    if (e.kind == startKind && !open) {
      out.push_back({e.t_ms, kOpen_ms});
      open = true;
    } else if (e.kind == endKind && open) {
      out.back().end_ms = e.t_ms;
      open = false;
    }
  }
  return out;
}

/// Intervals during which the latest gaze sample's target is "away".
std::vector<Interval> awayIntervals(const std::vector<TrialEvent>& events) {
  std::vector<Interval> out;
  bool away = false;
  for (const TrialEvent& e : events) {
    if (e.kind != "gaze") continue;
    const bool isAway = eiha::core::jsonStringField(e.detail, "target").value_or("") == "away";
    if (isAway && !away) out.push_back({e.t_ms, kOpen_ms});
    if (!isAway && away) out.back().end_ms = e.t_ms;
    away = isAway;
  }
  return out;
}

/// Pairwise intersections of two lists of sorted, disjoint intervals.
std::vector<Interval> intersect(const std::vector<Interval>& a, const std::vector<Interval>& b) {
  std::vector<Interval> out;
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const int64_t start = std::max(a[i].start_ms, b[j].start_ms);
    const int64_t end = std::min(a[i].end_ms, b[j].end_ms);
    if (start < end) out.push_back({start, end});
    if (a[i].end_ms < b[j].end_ms)
      ++i;
    else
      ++j;
  }
  return out;
}

/// Whether any interval [a, b) meets the window (t - window, t].
bool overlapsWindow(const std::vector<Interval>& intervals, int64_t t_ms, double window_ms) {
  for (const Interval& in : intervals)
    if (in.start_ms < in.end_ms && in.start_ms <= t_ms && static_cast<double>(in.end_ms) > t_ms - window_ms)
      return true;
  return false;
}

std::optional<size_t> binOf(int64_t t_ms) {
  const double t_s = static_cast<double>(t_ms) / 1000.0;
  const auto& edges = TrialDiagnostics::kBinEdges_s;
  for (size_t b = 0; b < kDiagnosticsBins; ++b)
    if (t_s >= edges[b] && (t_s < edges[b + 1] || (b + 1 == kDiagnosticsBins && t_s == edges[b + 1]))) return b;
  return std::nullopt;
}

int gameIndex(Behaviour b) { return static_cast<int>(b); }

using text::fmt;
using text::pad;

std::string actionName(int index) { return std::string(ActionRepertoire::name(ActionRepertoire::fromIndex(index))); }
std::string columnName(int index) {
  std::string name = actionName(index);
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}
std::string binLabel(size_t b) {
  return fmt("%g", TrialDiagnostics::kBinEdges_s[b]) + "-" + fmt("%g", TrialDiagnostics::kBinEdges_s[b + 1]);
}

std::optional<double> share(int64_t part, int64_t whole) {
  if (whole <= 0) return std::nullopt;
  return static_cast<double>(part) / static_cast<double>(whole);
}
std::string percent(int64_t part, int64_t whole) {
  const auto s = share(part, whole);
  return s ? fmt("%.1f%%", 100.0 * *s) : "-";
}
std::string csvShare(int64_t part, int64_t whole) {
  const auto s = share(part, whole);
  return s ? fmt("%.4f", *s) : "";
}

}  // namespace

StepRecord StepRecord::from(const eiha::core::AgentSnapshot& s) {
  StepRecord r;
  r.t_ms = s.t_ms;
  r.hideScore = s.hideScore;
  r.drumScore = s.drumScore;
  r.reward = s.reward;
  r.attention = s.attention;
  r.executing = s.executing;
  r.chosen = s.chosen;
  r.randomCandidate = s.selection && s.selection->neighbourIndex == -1;
  r.experienceCount = s.experienceCount;
  return r;
}

std::optional<double> TrialDiagnostics::randomShare(size_t bin) const {
  return share(binRandom[bin], binSelections[bin]);
}

std::optional<double> TrialDiagnostics::experiencesMean() const {
  if (frames <= 0) return std::nullopt;
  return experienceSum / static_cast<double>(frames);
}

void TrialDiagnostics::add(const TrialDiagnostics& o) {
  trials += o.trials;
  frames += o.frames;
  selections += o.selections;
  randomSelections += o.randomSelections;
  for (size_t b = 0; b < kDiagnosticsBins; ++b) {
    binSelections[b] += o.binSelections[b];
    binRandom[b] += o.binRandom[b];
  }
  for (size_t a = 0; a < chosen.size(); ++a) {
    chosen[a] += o.chosen[a];
    executing[a] += o.executing[a];
    afterStartDrum[a] += o.afterStartDrum[a];
  }
  for (size_t g = 0; g < games.size(); ++g) {
    Game& m = games[g];
    const Game& n = o.games[g];
    m.robotTurns += n.robotTurns;
    m.answeredTurns += n.answeredTurns;
    m.answersOverlapping += n.answersOverlapping;
    m.learned += n.learned;
    m.learningTimeSum_s += n.learningTimeSum_s;
    m.partnerAnswers += n.partnerAnswers;
    m.partnerOffers += n.partnerOffers;
    m.partnerRetires += n.partnerRetires;
  }
  hideFrames += o.hideFrames;
  hideFromPartner += o.hideFromPartner;
  hideFromLookAway += o.hideFromLookAway;
  hideOther += o.hideOther;
  drumFrames += o.drumFrames;
  experienceSum += o.experienceSum;
  experiencesMax = std::max(experiencesMax, o.experiencesMax);
  experiencesEndSum += o.experiencesEndSum;
  partnerBeats += o.partnerBeats;
  robotBeats += o.robotBeats;
}

TrialDiagnostics diagnoseTrial(const std::vector<TrialEvent>& events, const std::vector<StepRecord>& steps,
                               double stmWindow_s, const eiha::core::TurnCriterion& criterion) {
  TrialDiagnostics d;
  int64_t end_ms = 0;
  for (const StepRecord& s : steps) end_ms = std::max(end_ms, s.t_ms);
  for (const TrialEvent& e : events) end_ms = std::max(end_ms, e.t_ms);

  // Turns, answers and the robot's next action after an answered turn.
  eiha::core::InteractionLogBuilder builder;
  for (const TrialEvent& e : events) builder.add(e);
  const eiha::core::InteractionLog log = builder.closedAt(end_ms);
  const eiha::core::TurnAnalysis turns = eiha::core::analyseTurns(log, criterion);
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    const auto& o = turns.outcome(b);
    auto& g = d.games[static_cast<size_t>(gameIndex(b))];
    g.robotTurns = o.robotTurns;
    g.answeredTurns = o.answeredTurns;
    g.learned = o.learned ? 1 : 0;
    g.learningTimeSum_s = o.learningTime_s.value_or(0.0);
  }
  for (const eiha::core::RobotTurn& turn : turns.robotTurns) {
    if (!turn.answer) continue;
    const eiha::core::HumanTurnRecord& human = log.humanTurns[*turn.answer];
    for (size_t i = turn.lastAction + 1; i < log.actions.size(); ++i) {
      const eiha::core::RobotActionRecord& next = log.actions[i];
      if (next.action == ActionId::NoOp) continue;
      if (human.start_ms <= next.start_ms && next.start_ms < human.end_ms)
        ++d.games[static_cast<size_t>(gameIndex(turn.game))].answersOverlapping;
      break;
    }
  }

  // Partner turns, retirements and beats.
  for (const TrialEvent& e : events) {
    if (e.kind == "partner_hide_start" || e.kind == "partner_drum_start") {
      auto& g = d.games[static_cast<size_t>(e.kind == "partner_hide_start" ? 0 : 1)];
      const std::string reason = eiha::core::jsonStringField(e.detail, "reason").value_or("");
      if (reason == "answer") ++g.partnerAnswers;
      if (reason == "offer") ++g.partnerOffers;
    } else if (e.kind == "partner_retires") {
      const std::string game = eiha::core::jsonStringField(e.detail, "game").value_or("");
      if (game == "peekaboo") ++d.games[0].partnerRetires;
      if (game == "drumming") ++d.games[1].partnerRetires;
    } else if (e.kind == "beat") {
      const std::string source = eiha::core::jsonStringField(e.detail, "source").value_or("");
      if (source == "partner") ++d.partnerBeats;
      if (source == "robot") ++d.robotBeats;
    }
  }

  // Sources of hide reward.
  const std::vector<Interval> hides = intervalsOf(events, "partner_hide_start", "partner_hide_end");
  const std::vector<Interval> lookAwayLosses =
      intersect(intervalsOf(events, "face_lost", "face_found"), awayIntervals(events));
  const double window_ms = stmWindow_s * 1000.0;

  // Per step: selections, time, scores, experiences.
  d.frames = static_cast<int64_t>(steps.size());
  for (size_t i = 0; i < steps.size(); ++i) {
    const StepRecord& s = steps[i];
    ++d.executing[static_cast<size_t>(ActionRepertoire::index(s.executing))];
    if (s.chosen) {
      ++d.selections;
      d.randomSelections += s.randomCandidate;
      ++d.chosen[static_cast<size_t>(ActionRepertoire::index(*s.chosen))];
      if (const auto bin = binOf(s.t_ms)) {
        ++d.binSelections[*bin];
        d.binRandom[*bin] += s.randomCandidate;
      }
      if (*s.chosen == ActionId::StartDrum) {
        for (size_t j = i + 1; j < steps.size(); ++j) {
          if (steps[j].chosen && *steps[j].chosen != ActionId::NoOp) {
            ++d.afterStartDrum[static_cast<size_t>(ActionRepertoire::index(*steps[j].chosen))];
            break;
          }
        }
      }
    }
    if (s.hideScore > 0.0) {
      ++d.hideFrames;
      if (overlapsWindow(hides, s.t_ms, window_ms))
        ++d.hideFromPartner;
      else if (overlapsWindow(lookAwayLosses, s.t_ms, window_ms))
        ++d.hideFromLookAway;
      else
        ++d.hideOther;
    }
    if (s.drumScore > 0.0) ++d.drumFrames;
    d.experienceSum += static_cast<double>(s.experienceCount);
    d.experiencesMax = std::max(d.experiencesMax, s.experienceCount);
  }
  d.experiencesEndSum = steps.empty() ? 0.0 : static_cast<double>(steps.back().experienceCount);
  return d;
}

// ---- Observer

void DiagnosticsObserver::trialStarted(const TrialInfo& info, const eiha::core::SensorLayout&) {
  condition_ = info.condition;
  seed_ = info.seed;
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(info.parametersJson));
  if (!doc.isObject()) return;
  // The window the memory really holds: resolution x mem_length samples arriving at the
  // frame rate (the original presets' 20 Hz module on 10 Hz input holds 8 s, not 4 s).
  const eiha::core::EngineParameters p = parametersFromJson(doc.object());
  stmWindow_s_ = p.stm.windowSamples() / p.frameRate_hz;
}

void DiagnosticsObserver::agentStepped(const eiha::core::AgentSnapshot& snapshot) {
  steps_.push_back(StepRecord::from(snapshot));
}

void DiagnosticsObserver::eventHappened(const TrialEvent& event) {
  static const char* const kKinds[] = {
      "action_start",     "action_end", "partner_hide_start", "partner_hide_end", "partner_drum_start",
      "partner_drum_end", "beat",       "face_lost",          "face_found",       "gaze",
      "partner_retires"};
  for (const char* kind : kKinds) {
    if (event.kind == kind) {
      events_.push_back(event);
      return;
    }
  }
}

void DiagnosticsObserver::trialEnded(const TrialEnd&) {
  TrialDiagnostics d = diagnoseTrial(events_, steps_, stmWindow_s_);
  d.condition = condition_;
  d.seed = seed_;
  result_ = std::move(d);
  events_ = {};
  steps_ = {};
}

// ---- Pooling and output

std::vector<TrialDiagnostics> trialDiagnostics(const ExperimentResults& results) {
  std::vector<TrialDiagnostics> out;
  for (const TrialResult& t : results.trials)
    if (t.diagnostics) out.push_back(*t.diagnostics);
  return out;
}

std::vector<TrialDiagnostics> poolByCondition(const ExperimentResults& results) {
  std::vector<TrialDiagnostics> out;
  for (const std::string& condition : results.config.conditions) {
    TrialDiagnostics pooled;
    pooled.condition = condition;
    pooled.trials = 0;
    for (const TrialResult& t : results.trials)
      if (t.condition == condition && t.diagnostics) pooled.add(*t.diagnostics);
    out.push_back(std::move(pooled));
  }
  return out;
}

std::string formatDiagnostics(const std::vector<TrialDiagnostics>& conditions,
                              const std::vector<TrialDiagnostics>& trials) {
  size_t nameWidth = 11;
  for (const auto& c : conditions) nameWidth = std::max(nameWidth, c.condition.size() + 2);
  std::ostringstream out;

  out << "Random candidate: share of selections drawn from it by time in the trial (s), (selections)\n";
  out << pad("condition", nameWidth);
  for (size_t b = 0; b < kDiagnosticsBins; ++b) out << pad(binLabel(b), 15);
  out << "all\n";
  for (const auto& c : conditions) {
    out << pad(c.condition, nameWidth);
    for (size_t b = 0; b < kDiagnosticsBins; ++b) {
      const auto s = c.randomShare(b);
      out << pad((s ? fmt("%.3f", *s) : "-") + " (" + std::to_string(c.binSelections[b]) + ")", 15);
    }
    const auto all = share(c.randomSelections, c.selections);
    out << (all ? fmt("%.3f", *all) : "-") << " (" << c.selections << ")\n";
  }

  out << "\nActions: % of selections / % of frames executing\n";
  out << pad("action", 16);
  for (const auto& c : conditions) out << pad(c.condition, 17);
  out << "\n";
  for (int a = 0; a < eiha::core::kActionCount; ++a) {
    out << pad(actionName(a), 16);
    for (const auto& c : conditions)
      out << pad(percent(c.chosen[static_cast<size_t>(a)], c.selections) + " / " +
                     percent(c.executing[static_cast<size_t>(a)], c.frames),
                 17);
    out << "\n";
  }

  out << "\nRobot turns, answered by the partner, answers overlapping the robot's next non-no-op action,\n"
         "trials learned, partner turns by reason and retirements\n";
  out << pad("condition", nameWidth) << pad("game", 10) << pad("turns", 7) << pad("answered", 10)
      << pad("overlapping", 17) << pad("learned", 9) << pad("mean time (s)", 15) << pad("answers", 9)
      << pad("offers", 8) << "retires\n";
  for (const auto& c : conditions) {
    for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
      const auto& g = c.games[static_cast<size_t>(gameIndex(b))];
      out << pad(c.condition, nameWidth) << pad(std::string(ActionRepertoire::behaviourName(b)), 10)
          << pad(std::to_string(g.robotTurns), 7) << pad(std::to_string(g.answeredTurns), 10)
          << pad(std::to_string(g.answersOverlapping) + " (" + percent(g.answersOverlapping, g.answeredTurns) + ")", 17)
          << pad(std::to_string(g.learned) + "/" + std::to_string(c.trials), 9)
          << pad(g.learned ? fmt("%.1f", g.learningTimeSum_s / g.learned) : "-", 15)
          << pad(std::to_string(g.partnerAnswers), 9) << pad(std::to_string(g.partnerOffers), 8) << g.partnerRetires
          << "\n";
    }
  }

  out << "\nHide reward: frames with hide score > 0 by source (partner hide in the STM window / else a face loss\n"
         "while the gaze was away in the window / other)\n";
  out << pad("condition", nameWidth) << pad("frames", 9) << pad("partner hide", 20) << pad("look-away", 20)
      << "other\n";
  for (const auto& c : conditions) {
    out << pad(c.condition, nameWidth) << pad(std::to_string(c.hideFrames), 9)
        << pad(percent(c.hideFromPartner, c.hideFrames) + " (" + std::to_string(c.hideFromPartner) + ")", 20)
        << pad(percent(c.hideFromLookAway, c.hideFrames) + " (" + std::to_string(c.hideFromLookAway) + ")", 20)
        << percent(c.hideOther, c.hideFrames) << " (" << c.hideOther << ")\n";
  }

  out << "\nExperiences alive: mean over frames, largest, mean at the end of a trial\n";
  out << pad("condition", nameWidth) << pad("mean", 9) << pad("max", 7) << "at end\n";
  for (const auto& c : conditions) {
    const auto m = c.experiencesMean();
    out << pad(c.condition, nameWidth) << pad(m ? fmt("%.1f", *m) : "-", 9) << pad(std::to_string(c.experiencesMax), 7)
        << fmt("%.1f", c.experiencesAtEnd()) << "\n";
  }

  out << "\nDrumming: selections of start-drum and drum-hit, frames with drum score > 0, beats, and the next\n"
         "non-no-op choice after start-drum\n";
  out << pad("condition", nameWidth) << pad("start-drum", 12) << pad("drum-hit", 10) << pad("drum>0", 8)
      << pad("beats partner/robot", 21) << "after start-drum\n";
  for (const auto& c : conditions) {
    int64_t total = 0;
    std::vector<std::pair<int64_t, int>> next;
    for (int a = 0; a < eiha::core::kActionCount; ++a) {
      total += c.afterStartDrum[static_cast<size_t>(a)];
      if (c.afterStartDrum[static_cast<size_t>(a)] > 0) next.emplace_back(c.afterStartDrum[static_cast<size_t>(a)], a);
    }
    std::stable_sort(next.begin(), next.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    std::string after;
    for (const auto& [n, a] : next) after += (after.empty() ? "" : ", ") + actionName(a) + " " + percent(n, total);
    out << pad(c.condition, nameWidth) << pad(std::to_string(c.chosen[static_cast<size_t>(ActionId::StartDrum)]), 12)
        << pad(std::to_string(c.chosen[static_cast<size_t>(ActionId::DrumHit)]), 10)
        << pad(std::to_string(c.drumFrames), 8)
        << pad(std::to_string(c.partnerBeats) + "/" + std::to_string(c.robotBeats), 21) << (after.empty() ? "-" : after)
        << "\n";
  }

  if (!trials.empty()) {
    out << "\nPer trial: random share of all selections; peek-a-boo and drumming turns answered/made (overlapping);\n"
           "hide-reward frames partner/look-away/other; experiences at the end; start-drum and drum-hit chosen\n";
    out << pad("condition", nameWidth) << pad("trial", 7) << pad("random", 8) << pad("peekaboo", 14)
        << pad("drumming", 14) << pad("hide reward", 18) << pad("exp", 6) << "start-drum/drum-hit\n";
    for (const auto& t : trials) {
      const auto all = share(t.randomSelections, t.selections);
      const auto& p = t.games[0];
      const auto& q = t.games[1];
      out << pad(t.condition, nameWidth) << pad(std::to_string(t.trial), 7) << pad(all ? fmt("%.3f", *all) : "-", 8)
          << pad(std::to_string(p.answeredTurns) + "/" + std::to_string(p.robotTurns) + " (" +
                     std::to_string(p.answersOverlapping) + ")",
                 14)
          << pad(std::to_string(q.answeredTurns) + "/" + std::to_string(q.robotTurns) + " (" +
                     std::to_string(q.answersOverlapping) + ")",
                 14)
          << pad(std::to_string(t.hideFromPartner) + "/" + std::to_string(t.hideFromLookAway) + "/" +
                     std::to_string(t.hideOther),
                 18)
          << pad(fmt("%.0f", t.experiencesAtEnd()), 6) << t.chosen[static_cast<size_t>(ActionId::StartDrum)] << "/"
          << t.chosen[static_cast<size_t>(ActionId::DrumHit)] << "\n";
    }
  }
  return out.str();
}

std::string diagnosticsCsv(const std::vector<TrialDiagnostics>& rows) {
  std::ostringstream out;
  out << "condition,trial,seed,trials,frames,selections,random_selections,random_share";
  for (size_t b = 0; b < kDiagnosticsBins; ++b) {
    std::string label = binLabel(b);
    std::replace(label.begin(), label.end(), '-', '_');
    out << ",selections_" << label << "s,random_" << label << "s,random_share_" << label << "s";
  }
  for (int a = 0; a < eiha::core::kActionCount; ++a)
    out << ",chosen_" << columnName(a) << ",selection_share_" << columnName(a) << ",time_share_" << columnName(a);
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    const std::string g(ActionRepertoire::behaviourName(b));
    out << "," << g << "_robot_turns," << g << "_answered," << g << "_answers_overlapping_next," << g << "_learned,"
        << g << "_mean_learning_time_s," << g << "_partner_answers," << g << "_partner_offers," << g
        << "_partner_retires";
  }
  out << ",hide_frames,hide_partner_hide,hide_look_away,hide_other,hide_partner_hide_share,hide_look_away_share,"
         "hide_other_share,drum_frames,experiences_mean,experiences_max,experiences_end,start_drum_chosen,"
         "drum_hit_chosen";
  for (int a = 0; a < eiha::core::kActionCount; ++a) out << ",after_start_drum_" << columnName(a);
  out << ",partner_beats,robot_beats\n";

  for (const TrialDiagnostics& r : rows) {
    out << r.condition << "," << (r.trial < 0 ? std::string("all") : std::to_string(r.trial)) << "," << r.seed << ","
        << r.trials << "," << r.frames << "," << r.selections << "," << r.randomSelections << ","
        << csvShare(r.randomSelections, r.selections);
    for (size_t b = 0; b < kDiagnosticsBins; ++b)
      out << "," << r.binSelections[b] << "," << r.binRandom[b] << "," << csvShare(r.binRandom[b], r.binSelections[b]);
    for (size_t a = 0; a < r.chosen.size(); ++a)
      out << "," << r.chosen[a] << "," << csvShare(r.chosen[a], r.selections) << ","
          << csvShare(r.executing[a], r.frames);
    for (const auto& g : r.games)
      out << "," << g.robotTurns << "," << g.answeredTurns << "," << g.answersOverlapping << "," << g.learned << ","
          << (g.learned ? fmt("%.3f", g.learningTimeSum_s / g.learned) : "") << "," << g.partnerAnswers << ","
          << g.partnerOffers << "," << g.partnerRetires;
    const auto m = r.experiencesMean();
    out << "," << r.hideFrames << "," << r.hideFromPartner << "," << r.hideFromLookAway << "," << r.hideOther << ","
        << csvShare(r.hideFromPartner, r.hideFrames) << "," << csvShare(r.hideFromLookAway, r.hideFrames) << ","
        << csvShare(r.hideOther, r.hideFrames) << "," << r.drumFrames << "," << (m ? fmt("%.3f", *m) : "") << ","
        << r.experiencesMax << "," << fmt("%.3f", r.experiencesAtEnd()) << ","
        << r.chosen[static_cast<size_t>(ActionId::StartDrum)] << ","
        << r.chosen[static_cast<size_t>(ActionId::DrumHit)];
    for (int64_t n : r.afterStartDrum) out << "," << n;
    out << "," << r.partnerBeats << "," << r.robotBeats << "\n";
  }
  return out.str();
}

void writeDiagnosticsFiles(const ExperimentResults& results, const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw std::runtime_error("cannot create directory " + dir + ": " + error.message());
  const std::vector<TrialDiagnostics> trials = trialDiagnostics(results);
  const std::vector<TrialDiagnostics> conditions = poolByCondition(results);
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::ofstream file(path);
    if (!file) throw std::runtime_error("cannot write " + path);
    file << text;
    if (!file) throw std::runtime_error("cannot write " + path);
  };
  write("diagnostics_trials.csv", diagnosticsCsv(trials));
  write("diagnostics_conditions.csv", diagnosticsCsv(conditions));
  write("diagnostics.txt", formatDiagnostics(conditions, trials));
}

}  // namespace eiha::app
