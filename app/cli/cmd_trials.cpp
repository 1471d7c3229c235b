// eiha trials: lists the trials of a study database.

#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/runtime/trial_recording.h"
#include "sessions/database.h"
#include "sessions/trial_dao.h"

namespace eiha::cli {
namespace {

const char* kUsage = "Usage: eiha trials [--db FILE] [--study NAME] [--json]";

/// "peekaboo 12.3 s, drumming -" from the outcome JSON (learning times; '-' = not learned).
std::string outcomeText(const std::optional<std::string>& json) {
  if (!json || json->empty()) return "";
  const QJsonObject outcome = QJsonDocument::fromJson(QByteArray::fromStdString(*json)).object();
  std::string text;
  for (const char* game : {"peekaboo", "drumming"}) {
    if (!outcome.contains(game)) continue;
    const QJsonObject g = outcome.value(game).toObject();
    char buffer[64];
    if (g.value("learned").toBool() && g.value("learning_time_s").isDouble())
      std::snprintf(buffer, sizeof buffer, "%s %.1f s", game, g.value("learning_time_s").toDouble());
    else
      std::snprintf(buffer, sizeof buffer, "%s -", game);
    text += (text.empty() ? "" : ", ") + std::string(buffer);
  }
  return text;
}

std::string durationText(const std::optional<int64_t>& ms) {
  if (!ms) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%lld:%02lld", static_cast<long long>(*ms / 60000),
                static_cast<long long>((*ms / 1000) % 60));
  return buffer;
}

int trialsCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("db", std::string(kDatabaseHelp) + " (default ~/.local/share/eiha-workbench/sessions.sqlite)")
      .value("study", "only trials of this study")
      .flag("json", "one JSON object per line instead of a table");
  if (!options.parse(args, kUsage)) return 0;
  const std::string dbPath = databaseOption(options, app::defaultDatabasePath());
  sessions::Database db;
  const sessions::OpenResult opened = db.openOrThrow(dbPath);
  if (opened.recoveredTrials > 0)
    std::cerr << "eiha trials: " << opened.recoveredTrials
              << " trial(s) whose recording stopped in a crash marked interrupted\n";
  const auto study = options.optional("study");
  std::vector<sessions::TrialSummary> trials;
  for (auto& t : sessions::TrialDao(db.connection()).summaries())
    if (!study || t.trial.study == *study) trials.push_back(std::move(t));
  if (options.has("json")) {
    for (const auto& t : trials) {
      QJsonObject row{
          {"id", static_cast<qint64>(t.trial.id)},
          {"study", QString::fromStdString(t.trial.study)},
          {"participant", QString::fromStdString(t.trial.participant)},
          {"condition", QString::fromStdString(t.trial.condition)},
          {"status", QString::fromStdString(t.trial.status)},
          {"duration_ms", t.duration_ms ? QJsonValue(static_cast<qint64>(*t.duration_ms)) : QJsonValue()},
          {"steps", static_cast<qint64>(t.steps)},
          {"outcome",
           t.trial.outcomeJson
               ? QJsonValue(QJsonDocument::fromJson(QByteArray::fromStdString(*t.trial.outcomeJson)).object())
               : QJsonValue()}};
      std::cout << QJsonDocument(row).toJson(QJsonDocument::Compact).toStdString() << "\n";
    }
    return 0;
  }
  std::printf("%-5s %-16s %-18s %-10s %-12s %8s %7s  %s\n", "id", "study", "participant", "condition", "status",
              "duration", "steps", "outcome");
  for (const auto& t : trials)
    std::printf("%-5lld %-16s %-18s %-10s %-12s %8s %7lld  %s\n", static_cast<long long>(t.trial.id),
                t.trial.study.c_str(), t.trial.participant.c_str(), t.trial.condition.c_str(), t.trial.status.c_str(),
                durationText(t.duration_ms).c_str(), static_cast<long long>(t.steps),
                outcomeText(t.trial.outcomeJson).c_str());
  if (trials.empty()) std::printf("(no trials in %s)\n", dbPath.c_str());
  return 0;
}

const CommandRegistration kRegistration{
    {"trials", "list the trials of a study database (status, duration, steps, outcome)", trialsCommand}};

}  // namespace
}  // namespace eiha::cli
