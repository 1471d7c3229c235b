#include "app/runtime/results_tables.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "app/runtime/text_format.h"

namespace eiha::app {

using core::Behaviour;
using text::pad;

namespace {

const auto& fmt = text::fmt;
constexpr Behaviour kBehaviours[] = {Behaviour::Peekaboo, Behaviour::Drumming};

std::string behaviourName(Behaviour b) { return std::string(core::ActionRepertoire::behaviourName(b)); }

std::string optionalNumber(const std::optional<double>& v, const char* format = "%.1f") {
  return v ? fmt(format, *v) : "--";
}

std::string csvNumber(const std::optional<double>& v) { return v ? sessions::CsvTable::number(*v) : ""; }

std::string kappaText(const core::KappaResult& k) { return k.kappa ? fmt("%.3f", *k.kappa) : "undefined"; }

}  // namespace

std::string formatP(const std::optional<double>& p) { return optionalNumber(p, "%.3f"); }

std::string formatShare(double share) {
  for (int decimals = 4; decimals <= 9; ++decimals) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, share);
    if (share >= 1.0 || std::strtod(buffer, nullptr) < 1.0) return buffer;
  }
  return "0.999999999";  // closer to 1 than 9 decimals show, and still not 1
}

std::string formatStudyReport(const StudyReport& report) {
  const core::StudyResults& r = report.results;
  const std::string& ref = r.options.reference;
  // The condition column fits the longest name (a sweep's are "KEY=VALUE"), 12 at least.
  size_t cw = 12;
  for (const auto& t : r.trials) cw = std::max(cw, t.condition.size() + 2);
  for (const auto& e : report.excluded) cw = std::max(cw, e.condition.size() + 2);
  std::ostringstream out;
  out << "Results of " << report.databasePath << " from " << report.request.source.text() << ": "
      << report.request.source.description(report.request.consensusTolerance_ms) << "\n";
  out << r.trials.size() << " trials analysed, " << report.excluded.size() << " excluded; reference condition "
      << ref << "\n\n";

  out << "Learning success (3 consecutive robot-human turns). Fisher's exact test against " << ref
      << ": one-sided (H1: " << ref << " learns more often) and two-sided p\n";
  out << pad("behaviour", 10) << pad("condition", cw) << pad("learned", 9) << pad("percent", 9)
      << pad("Fisher p one-sided", 20) << "Fisher p two-sided\n";
  for (Behaviour b : kBehaviours)
    for (const auto& s : r.summaries[static_cast<size_t>(b)]) {
      out << pad(behaviourName(b), 10) << pad(s.condition, cw)
          << pad(std::to_string(s.successes) + "/" + std::to_string(s.trials), 9) << pad(fmt("%.0f%%", s.percent), 9);
      if (s.fisher)
        out << pad(formatP(s.fisher->greater), 20) << formatP(s.fisher->twoSided) << "\n";
      else
        out << pad("(reference)", 20) << "\n";
    }

  out << "\nLearning time (s), first robot characteristic action / turn to the end of the third consecutive turn;"
         " randomised permutation test of the difference of means against "
      << ref << " (two-sided, " << r.options.permutationSamples << " samples, seed " << r.options.seed << ")\n";
  out << pad("behaviour", 10) << pad("condition", cw) << pad("mean", 8) << pad("SD", 8) << pad("diff", 9)
      << pad("perm. p", 9) << "per trial (X = not learned)\n";
  for (Behaviour b : kBehaviours)
    for (const auto& s : r.summaries[static_cast<size_t>(b)]) {
      out << pad(behaviourName(b), 10) << pad(s.condition, cw) << pad(optionalNumber(s.meanTime_s), 8)
          << pad(optionalNumber(s.sdTime_s), 8);
      if (s.condition == ref)
        out << pad("", 9) << pad("", 9);
      else if (s.permutation)
        out << pad(fmt("%+.1f", s.permutation->meanDifference), 9) << pad(formatP(s.permutation->pTwoSided), 9);
      else
        out << pad("--", 9) << pad("--", 9);
      std::string times;
      for (const auto& t : s.times_s) {
        if (!times.empty()) times += ' ';
        times += t ? fmt("%.1f", *t) : std::string("X");
      }
      out << times << "\n";
    }

  out << "\nPer trial\n"
      << pad("trial", 7) << pad("condition", cw) << pad("human turns", 13) << pad("peekaboo", 24) << "drumming\n";
  for (const auto& t : r.trials) {
    out << pad(std::to_string(t.trialId), 7) << pad(t.condition, cw) << pad(std::to_string(t.humanTurns), 13);
    for (Behaviour b : kBehaviours) {
      const auto& o = t.behaviours[static_cast<size_t>(b)];
      const std::string cell = (o.learned ? fmt("%.1f s", *o.learningTime_s) : std::string("X")) + " (" +
                               std::to_string(o.answeredTurns) + "/" + std::to_string(o.robotTurns) + " answered)";
      out << (b == Behaviour::Peekaboo ? pad(cell, 24) : cell);
    }
    out << "\n";
  }
  if (!report.excluded.empty()) {
    out << "\nExcluded\n";
    for (const auto& e : report.excluded)
      out << pad(std::to_string(e.trialId), 7) << pad(e.condition, cw) << e.reason << "\n";
  }
  return out.str();
}

sessions::CsvTable studySummaryCsv(const core::StudyResults& results) {
  sessions::CsvTable table;
  table.header = {"behaviour",   "condition",   "successes",
                  "trials",      "percent",     "mean_time_s",
                  "sd_time_s",   "fisher_p_one_sided_reference_more", "fisher_p_two_sided",
                  "mean_diff_s", "permutation_p_two_sided", "permutation_samples"};
  for (Behaviour b : kBehaviours)
    for (const auto& s : results.summaries[static_cast<size_t>(b)]) {
      table.rows.push_back({behaviourName(b), s.condition, std::to_string(s.successes), std::to_string(s.trials),
                            sessions::CsvTable::number(s.percent), csvNumber(s.meanTime_s), csvNumber(s.sdTime_s),
                            s.fisher ? sessions::CsvTable::number(s.fisher->greater) : "",
                            s.fisher ? sessions::CsvTable::number(s.fisher->twoSided) : "",
                            s.permutation ? sessions::CsvTable::number(s.permutation->meanDifference) : "",
                            s.permutation ? sessions::CsvTable::number(s.permutation->pTwoSided) : "",
                            s.permutation ? std::to_string(s.permutation->samples) : ""});
    }
  return table;
}

sessions::CsvTable studyTrialsCsv(const core::StudyResults& results) {
  sessions::CsvTable table;
  table.header = {"trial", "condition", "human_turns"};
  for (Behaviour b : kBehaviours)
    for (const char* column : {"_learned", "_learning_time_s", "_robot_turns", "_answered_turns", "_longest_run"})
      table.header.push_back(behaviourName(b) + column);
  for (const auto& t : results.trials) {
    std::vector<std::string> row = {std::to_string(t.trialId), t.condition, std::to_string(t.humanTurns)};
    for (Behaviour b : kBehaviours) {
      const auto& o = t.behaviours[static_cast<size_t>(b)];
      row.insert(row.end(), {o.learned ? "true" : "false", o.learned ? csvNumber(o.learningTime_s) : "",
                             std::to_string(o.robotTurns), std::to_string(o.answeredTurns),
                             std::to_string(o.longestRun)});
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string trialsCsvPathFor(const std::string& summaryPath) {
  const size_t slash = summaryPath.find_last_of('/');
  const size_t dot = summaryPath.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return summaryPath + "-trials";
  return summaryPath.substr(0, dot) + "-trials" + summaryPath.substr(dot);
}

std::string formatAgreement(const TrialAgreement& a) {
  const std::string grid = " (" + std::to_string(a.grid.grid_ms) + " ms grid)";
  std::ostringstream out;
  out << "Agreement of " << a.coderA << " (A) and " << a.coderB << " (B) on trial " << a.trialId << ", "
      << fmt("%.1f", a.grid.span_ms / 1000.0) << " s in " << a.grid.overall.cells << " cells of " << a.grid.grid_ms
      << " ms\n";
  out << "Cohen's kappa overall " << kappaText(a.grid.overall) << grid << ", observed agreement "
      << formatShare(a.grid.overall.observedAgreement) << ", chance " << formatShare(a.grid.overall.chanceAgreement)
      << "\n\nConfusion matrix (cells; rows A, columns B)\n";
  size_t width = 8;
  for (const auto& c : a.grid.categories) width = std::max(width, c.size() + 2);
  out << pad("", width);
  for (size_t j = 0; j < a.grid.categories.size(); ++j) out << 'B' << pad(std::to_string(j + 1), 7);
  out << "\n";
  for (size_t i = 0; i < a.grid.categories.size(); ++i) {
    out << pad(a.grid.categories[i], width);
    for (int64_t n : a.grid.confusion[i]) out << pad(std::to_string(n), 8);
    out << "\n";
  }
  out << "(B1..B" << a.grid.categories.size() << " are the categories in row order)\n";
  out << "\nPer label: kappa" << grid << "; events matched one-to-one when start and end are both within "
      << a.events.tolerance_ms << " ms; precision = matched / B's events, recall = matched / A's events\n";
  out << pad("label", 26) << pad("kappa", 11) << pad("A", 5) << pad("B", 5) << pad("matched", 9) << pad("precision", 11)
      << pad("recall", 8) << "F1\n";
  for (const auto& e : a.events.labels) {
    out << pad(e.label, 26) << pad(kappaText(a.grid.kappaOf(e.label)), 11) << pad(std::to_string(e.eventsA), 5) << pad(std::to_string(e.eventsB), 5)
        << pad(std::to_string(e.matched), 9) << pad(formatP(e.precision), 11) << pad(formatP(e.recall), 8)
        << formatP(e.f1) << "\n";
  }
  const auto& o = a.events.overall;
  out << pad(o.label, 26) << pad(kappaText(a.grid.overall), 11) << pad(std::to_string(o.eventsA), 5)
      << pad(std::to_string(o.eventsB), 5) << pad(std::to_string(o.matched), 9) << pad(formatP(o.precision), 11)
      << pad(formatP(o.recall), 8) << formatP(o.f1) << "\n";
  return out.str();
}

sessions::CsvTable agreementCsv(const TrialAgreement& a) {
  sessions::CsvTable table;
  table.header = {"label", "kappa", "grid_ms", "events_a", "events_b", "matched", "precision", "recall", "f1",
                  "tolerance_ms"};
  auto row = [&](const core::LabelEventAgreement& e, const core::KappaResult& k) {
    table.rows.push_back({e.label, csvNumber(k.kappa), std::to_string(a.grid.grid_ms), std::to_string(e.eventsA),
                          std::to_string(e.eventsB), std::to_string(e.matched), csvNumber(e.precision),
                          csvNumber(e.recall), csvNumber(e.f1), std::to_string(a.events.tolerance_ms)});
  };
  for (const auto& e : a.events.labels) row(e, a.grid.kappaOf(e.label));
  row(a.events.overall, a.grid.overall);
  return table;
}

}  // namespace eiha::app
