#include "app/runtime/sweep.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "app/runtime/parameters_json.h"
#include "app/runtime/text_format.h"
#include "core/action_repertoire.h"
#include "core/analysis/statistics.h"
#include "sessions/database.h"
#include "sessions/trial_dao.h"

namespace eiha::app {

using eiha::core::Behaviour;
using eiha::core::EngineParameters;

namespace {

/// The value text as JSON: a literal (number, true/false, "string", null) or, when
/// it is none, the text itself as a string (so `frame` works for enum keys).
QJsonValue parseValue(const std::string& text) {
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString("[" + text + "]"), &error);
  if (error.error == QJsonParseError::NoError && doc.isArray() && doc.array().size() == 1) return doc.array().at(0);
  return QJsonValue(QString::fromStdString(text));
}

std::string knownKeys(const QJsonObject& json) {
  std::string list;
  for (auto it = json.begin(); it != json.end(); ++it) {
    if (it.value().isObject()) {
      const QJsonObject group = it.value().toObject();
      for (auto g = group.begin(); g != group.end(); ++g)
        list += (list.empty() ? "" : ", ") + (it.key() + QLatin1Char('.') + g.key()).toStdString();
    } else {
      list += (list.empty() ? "" : ", ") + it.key().toStdString();
    }
  }
  return list;
}

using text::fmt;
using text::pad;

double percentOf(int k, int n) { return n ? 100.0 * k / n : 0.0; }

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

/// Counts a trial's outcome into its value's point.
void addTrial(SweepPoint& point, const TrialResult& t) {
  ++point.trials;
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    const auto& o = t.outcomes[static_cast<size_t>(b)];
    if (!o.learned) continue;
    ++point.learned[static_cast<size_t>(b)];
    point.learningTimes_s[static_cast<size_t>(b)].push_back(o.learningTime_s.value_or(0.0));
  }
}

/// An empty point per value of the sweep.
std::vector<SweepPoint> emptyPoints(const SweepConfig& config) {
  std::vector<SweepPoint> points;
  for (const std::string& value : config.values) {
    SweepPoint point;
    point.value = value;
    const QJsonValue v = parseValue(point.value);
    if (v.isDouble()) point.number = v.toDouble();
    if (v.isBool()) point.number = v.toBool() ? 1.0 : 0.0;
    points.push_back(std::move(point));
  }
  return points;
}

/// The outcomes of the trial row's outcome JSON (core::outcomeJson: learned, learning_time_s);
/// the learning times are whole ms there, as in the trial.
std::array<eiha::core::BehaviourOutcome, eiha::core::kBehaviourCount> outcomesFromJson(const std::string& text) {
  const QJsonObject json = QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
  std::array<eiha::core::BehaviourOutcome, eiha::core::kBehaviourCount> outcomes{};
  for (Behaviour b : {Behaviour::Peekaboo, Behaviour::Drumming}) {
    const std::string_view name = eiha::core::ActionRepertoire::behaviourName(b);
    const QJsonObject o = json.value(QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()))).toObject();
    auto& outcome = outcomes[static_cast<size_t>(b)];
    outcome.learned = o.value(QStringLiteral("learned")).toBool();
    if (o.value(QStringLiteral("learning_time_s")).isDouble())
      outcome.learningTime_s = o.value(QStringLiteral("learning_time_s")).toDouble();
  }
  return outcomes;
}

/// What identifies a sweep in the notes of its trials (everything but the trial's own place).
std::string sweepIdentity(QJsonObject sweep) {
  for (const char* own : {"value", "value_index", "trial"}) sweep.remove(QLatin1String(own));
  return QJsonDocument(sweep).toJson(QJsonDocument::Compact).toStdString();
}

std::string describeSweep(const SweepConfig& c) {
  return c.parameter + " (base " + c.base + ", " + std::to_string(c.values.size()) + " values, " +
         std::to_string(c.trials) + " trials per value, seed " + std::to_string(c.seed) + ")";
}

}  // namespace

EngineParameters withParameter(const EngineParameters& base, const std::string& key, const std::string& valueText) {
  QJsonObject json = parametersToJson(base);
  const QString dotted = QString::fromStdString(key);
  const qsizetype dot = dotted.indexOf(QLatin1Char('.'));
  const QString group = dot >= 0 ? dotted.left(dot) : QString();
  const QString name = dot >= 0 ? dotted.mid(dot + 1) : dotted;
  const bool known = group.isEmpty() ? json.contains(name) && !json.value(name).isObject()
                                     : json.value(group).isObject() && json.value(group).toObject().contains(name);
  if (key.empty() || !known)
    throw std::runtime_error("unknown parameter '" + key + "' (known: " + knownKeys(json) + ")");
  if (valueText.empty()) throw std::runtime_error("empty value for parameter " + key);

  const QJsonValue value = parseValue(valueText);
  if (group.isEmpty()) {
    json.insert(name, value);
  } else {
    QJsonObject object = json.value(group).toObject();
    object.insert(name, value);
    json.insert(group, object);
  }
  EngineParameters p;
  try {
    p = parametersFromJson(json, base);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("bad value '" + valueText + "' for " + key + ": " + e.what());
  }
  if (const auto problems = p.validate(); !problems.empty()) {
    std::string all;
    for (const auto& problem : problems) all += (all.empty() ? "" : "; ") + problem;
    throw std::runtime_error("bad value '" + valueText + "' for " + key + ": " + all);
  }
  return p;
}

std::string sweepCondition(const std::string& parameter, const std::string& value) { return parameter + "=" + value; }

std::string sweepTrialNotes(const SweepConfig& config, size_t valueIndex, int trial) {
  QJsonArray values;
  for (const std::string& v : config.values) values.append(QString::fromStdString(v));
  QJsonObject sweep;
  sweep["parameter"] = QString::fromStdString(config.parameter);
  sweep["values"] = values;
  sweep["value"] = QString::fromStdString(config.values.at(valueIndex));
  sweep["value_index"] = static_cast<qint64>(valueIndex);
  sweep["trial"] = trial;
  sweep["trials"] = config.trials;
  sweep["base"] = QString::fromStdString(config.base);
  sweep["minutes"] = config.minutes;
  sweep["seed"] = QString::number(config.seed);
  QJsonObject notes;
  notes["sweep"] = sweep;
  return QJsonDocument(notes).toJson(QJsonDocument::Compact).toStdString();
}

SweepResults runSweep(const SweepConfig& config) {
  if (config.values.empty()) throw std::runtime_error("sweep of " + config.parameter + ": no values");
  for (size_t k = 0; k < config.values.size(); ++k)
    if (std::find(config.values.begin(), config.values.begin() + static_cast<std::ptrdiff_t>(k), config.values[k]) !=
        config.values.begin() + static_cast<std::ptrdiff_t>(k))
      throw std::runtime_error("sweep of " + config.parameter + ": value '" + config.values[k] + "' given twice");
  const EngineParameters base = loadPreset(QString::fromStdString(config.base));
  std::vector<EngineParameters> parameters;
  for (const std::string& value : config.values) parameters.push_back(withParameter(base, config.parameter, value));

  QTemporaryDir dir;
  if (!dir.isValid())
    throw std::runtime_error("cannot create a temporary directory for the sweep: " + dir.errorString().toStdString());
  ExperimentConfig experiment;
  experiment.conditions.clear();
  for (size_t k = 0; k < parameters.size(); ++k) {
    const QString path = dir.filePath(QStringLiteral("value-%1.json").arg(k));
    saveParameters(parameters[k], path);
    experiment.conditions.push_back(path.toStdString());
    experiment.conditionLabels.push_back(sweepCondition(config.parameter, config.values[k]));
  }
  experiment.notes = [config](size_t value, int trial) { return sweepTrialNotes(config, value, trial); };
  experiment.dbPath = config.dbPath;
  experiment.shard = config.shard;
  experiment.trials = config.trials;
  experiment.minutes = config.minutes;
  experiment.seed = config.seed;
  experiment.jobs = config.jobs;
  experiment.partner = config.partner;
  experiment.robotProfile = config.robotProfile;
  experiment.progress = config.progress;

  SweepResults results;
  results.config = config;
  results.experiment = runExperiment(experiment);
  results.points = emptyPoints(config);
  for (size_t k = 0; k < config.values.size(); ++k)
    for (const TrialResult& t : results.experiment.trials)
      if (t.condition == experiment.conditionLabels[k]) addTrial(results.points[k], t);
  return results;
}

SweepResults sweepFromDatabase(const std::string& dbPath, const std::optional<std::string>& parameter) {
  if (!QFileInfo(QString::fromStdString(dbPath)).isFile()) throw std::runtime_error(dbPath + ": no such file");
  eiha::sessions::Database db;
  db.openOrThrow(dbPath);
  struct Recorded {
    SweepConfig config;
    std::map<std::pair<size_t, int>, TrialResult> trials;  // by (value index, trial)
  };
  std::map<std::string, Recorded> sweeps;  // by identity
  for (const eiha::sessions::TrialSummary& summary : eiha::sessions::TrialDao(db.connection()).summaries()) {
    const eiha::sessions::TrialRow& row = summary.trial;
    const QJsonObject sweep =
        QJsonDocument::fromJson(QByteArray::fromStdString(row.notes)).object()["sweep"].toObject();
    if (sweep.isEmpty() || !row.outcomeJson) continue;  // not a sweep's, or not ended
    SweepConfig c;
    c.parameter = sweep["parameter"].toString().toStdString();
    if (parameter && c.parameter != *parameter) continue;
    for (const QJsonValue v : sweep["values"].toArray()) c.values.push_back(v.toString().toStdString());
    c.trials = sweep["trials"].toInt();
    c.base = sweep["base"].toString().toStdString();
    c.minutes = sweep["minutes"].toDouble();
    c.seed = sweep["seed"].toString().toULongLong();
    const size_t value = static_cast<size_t>(sweep["value_index"].toInteger(-1));
    const int trial = sweep["trial"].toInt(-1);
    if (value >= c.values.size() || trial < 0 || trial >= c.trials)
      throw std::runtime_error(dbPath + ": trial " + std::to_string(row.id) +
                               " has malformed sweep notes: " + row.notes);
    Recorded& recorded = sweeps[sweepIdentity(sweep)];
    recorded.config = c;
    TrialResult t;
    t.condition = row.condition;
    t.trial = trial;
    t.seed = row.seed;
    t.status = row.status;
    t.outcomeJson = *row.outcomeJson;
    t.outcomes = outcomesFromJson(t.outcomeJson);
    t.steps = summary.steps;
    t.duration_s = static_cast<double>(summary.duration_ms.value_or(0)) / 1000.0;
    t.trialId = row.id;
    t.parametersJson = row.parametersJson;
    const auto [at, inserted] = recorded.trials.emplace(std::make_pair(value, trial), t);
    if (!inserted)
      throw std::runtime_error(dbPath + ": trial " + std::to_string(trial) + " of value " + c.values[value] + " of " +
                               c.parameter + " is there twice (trials " + std::to_string(*at->second.trialId) +
                               " and " + std::to_string(row.id) + "); record each sweep into its own database");
  }
  if (sweeps.empty())
    throw std::runtime_error(dbPath + " holds no ended sweep trials" +
                             (parameter ? " of " + *parameter : std::string()) + " (recorded by eiha sweep --db)");
  if (sweeps.size() > 1) {
    std::string list;
    for (const auto& [identity, recorded] : sweeps) list += "\n  " + describeSweep(recorded.config);
    throw std::runtime_error(dbPath + " holds " + std::to_string(sweeps.size()) + " sweeps" +
                             (parameter ? std::string() : " (choose one with --parameter)") + ":" + list);
  }
  Recorded& recorded = sweeps.begin()->second;
  SweepResults results;
  results.config = recorded.config;
  results.experiment.config.trials = recorded.config.trials;
  results.experiment.config.minutes = recorded.config.minutes;
  results.experiment.config.seed = recorded.config.seed;
  results.experiment.config.dbPath = dbPath;
  results.points = emptyPoints(recorded.config);
  for (auto& [key, trial] : recorded.trials) {  // value-major, then trial
    addTrial(results.points[key.first], trial);
    results.experiment.trials.push_back(std::move(trial));
  }
  return results;
}

std::string missingSweepTrials(const SweepResults& results) {
  std::string lines;
  for (const SweepPoint& p : results.points)
    if (p.trials < results.config.trials)
      lines += "value " + p.value + ": " + std::to_string(p.trials) + " of " + std::to_string(results.config.trials) +
               " trials recorded\n";
  return lines;
}

std::string formatSweepTable(const SweepResults& results) {
  const SweepConfig& c = results.config;
  size_t valueWidth = 8;
  for (const SweepPoint& p : results.points) valueWidth = std::max(valueWidth, p.value.size() + 2);
  std::ostringstream out;
  out << "Sweep of " << c.parameter << " (base " << c.base << "): " << c.trials << " trials per value, "
      << fmt("%g", c.minutes) << " min, seed " << c.seed << (c.shard.whole() ? "" : ", shard " + c.shard.text())
      << "\n";
  out << pad("value", valueWidth) << pad("peekaboo", 10) << pad("%", 6) << pad("drumming", 10) << pad("%", 6)
      << pad("peekaboo time (s) mean (SD)", 30) << "drumming time (s) mean (SD)\n";
  auto time = [](const std::vector<double>& v) {
    const auto m = eiha::core::mean(v);
    if (!m) return std::string("-");
    const auto sd = eiha::core::sampleStandardDeviation(v);
    return fmt("%.1f", *m) + " (" + (sd ? fmt("%.1f", *sd) : std::string("-")) + ")";
  };
  for (const SweepPoint& p : results.points) {
    const std::string n = std::to_string(p.trials);
    out << pad(p.value, valueWidth) << pad(std::to_string(p.learned[0]) + "/" + n, 10)
        << pad(fmt("%.0f%%", percentOf(p.learned[0], p.trials)), 6) << pad(std::to_string(p.learned[1]) + "/" + n, 10)
        << pad(fmt("%.0f%%", percentOf(p.learned[1], p.trials)), 6) << pad(time(p.learningTimes_s[0]), 30)
        << time(p.learningTimes_s[1]) << "\n";
  }
  return out.str();
}

std::string sweepCsv(const SweepResults& results) {
  std::ostringstream out;
  out << "parameter,value,trials";
  for (const char* g : {"peekaboo", "drumming"})
    out << "," << g << "_learned," << g << "_percent," << g << "_mean_learning_time_s," << g << "_sd_learning_time_s";
  out << "\n";
  for (const SweepPoint& p : results.points) {
    out << csvField(results.config.parameter) << "," << csvField(p.value) << "," << p.trials;
    for (size_t g = 0; g < p.learned.size(); ++g) {
      const auto m = eiha::core::mean(p.learningTimes_s[g]);
      const auto sd = eiha::core::sampleStandardDeviation(p.learningTimes_s[g]);
      out << "," << p.learned[g] << "," << fmt("%.1f", percentOf(p.learned[g], p.trials)) << ","
          << (m ? fmt("%.3f", *m) : "") << "," << (sd ? fmt("%.3f", *sd) : "");
    }
    out << "\n";
  }
  return out.str();
}

void saveSweepPlot(const SweepResults& results, const QString& path, int width_px, int height_px) {
  if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
    throw std::runtime_error("plotting " + path.toStdString() + " needs a QApplication");
  bool numeric = !results.points.empty();
  for (const SweepPoint& p : results.points) numeric = numeric && p.number.has_value();

  QCustomPlot plot;
  QVector<double> x, peekaboo, drumming;
  for (size_t k = 0; k < results.points.size(); ++k) {
    const SweepPoint& p = results.points[k];
    x << (numeric ? *p.number : static_cast<double>(k));
    peekaboo << percentOf(p.learned[0], p.trials);
    drumming << percentOf(p.learned[1], p.trials);
  }
  auto addGraph = [&](const QString& name, const QVector<double>& y, const QColor& colour) {
    QCPGraph* graph = plot.addGraph();
    graph->setName(name);
    graph->setPen(QPen(colour, 2.0));
    graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, colour, 8));
    graph->setData(x, y, !numeric);
  };
  // The palette's game colours (widgets/action_palette.cpp): drum-hit orange, hide-face red.
  addGraph(QStringLiteral("drumming"), drumming, QColor(0xff, 0x7f, 0x0e));
  addGraph(QStringLiteral("peek-a-boo"), peekaboo, QColor(0xd6, 0x27, 0x28));

  if (!numeric) {
    auto ticker = QSharedPointer<QCPAxisTickerText>::create();
    for (size_t k = 0; k < results.points.size(); ++k)
      ticker->addTick(static_cast<double>(k), QString::fromStdString(results.points[k].value));
    plot.xAxis->setTicker(ticker);
  }
  double lo = x.isEmpty() ? 0.0 : *std::min_element(x.begin(), x.end());
  double hi = x.isEmpty() ? 1.0 : *std::max_element(x.begin(), x.end());
  const double margin = hi > lo ? 0.05 * (hi - lo) : 0.5;
  plot.xAxis->setRange(lo - margin, hi + margin);
  plot.yAxis->setRange(-5, 105);
  plot.xAxis->setLabel(QString::fromStdString(results.config.parameter));
  plot.yAxis->setLabel(QStringLiteral("trials learned (%)"));
  plot.legend->setVisible(true);
  plot.axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignVCenter | Qt::AlignRight);  // rates sit near 0 and 100 %
  plot.plotLayout()->insertRow(0);
  const SweepConfig& c = results.config;
  plot.plotLayout()->addElement(
      0, 0,
      new QCPTextElement(&plot, QStringLiteral("%1 (base %2, %3 trials per value, %4 min)")
                                    .arg(QString::fromStdString(c.parameter), QString::fromStdString(c.base))
                                    .arg(c.trials)
                                    .arg(c.minutes)));
  if (!plot.savePng(path, width_px, height_px)) throw std::runtime_error("cannot write PNG " + path.toStdString());
}

}  // namespace eiha::app
