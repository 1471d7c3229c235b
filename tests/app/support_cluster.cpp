#include "tests/app/support_cluster.h"

#include <QProcess>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QVariant>
#include <stdexcept>

#include "sessions/database.h"

namespace eiha::testing {

QString eihaBinary() { return QStringLiteral(EIHA_BINARY_DIR "/app/eiha"); }

EihaRun runEiha(const QStringList& args, int timeout_ms) {
  QProcess process;
  process.start(eihaBinary(), args);
  EihaRun run;
  if (!process.waitForFinished(timeout_ms)) {
    process.kill();
    process.waitForFinished();
    run.err = "eiha " + args.join(' ').toStdString() + " did not finish";
    return run;
  }
  run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
  run.out = process.readAllStandardOutput().toStdString();
  run.err = process.readAllStandardError().toStdString();
  return run;
}

namespace {

/// All rows of `sql` (one bound trial id), each column as text, rows on their own lines.
std::string rowsOf(QSqlDatabase& db, const QString& sql, qlonglong trialId) {
  QSqlQuery q(db);
  q.prepare(sql);
  q.addBindValue(trialId);
  if (!q.exec()) throw std::runtime_error("query failed: " + sql.toStdString());
  std::string text;
  while (q.next()) {
    for (int c = 0; c < q.record().count(); ++c) {
      const QVariant v = q.value(c);
      text += (v.isNull() ? std::string("NULL")
                          : v.typeId() == QMetaType::QByteArray ? v.toByteArray().toHex().toStdString()
                                                                 : v.toString().toStdString()) +
              "|";
    }
    text += "\n";
  }
  return text;
}

}  // namespace

std::vector<std::string> trialDumps(const std::string& path) {
  sessions::Database database;
  database.openOrThrow(path);
  QSqlDatabase& db = database.connection();
  std::vector<qlonglong> ids;
  QSqlQuery q(db);
  if (!q.exec("SELECT id FROM trial ORDER BY id")) throw std::runtime_error("cannot read the trials of " + path);
  while (q.next()) ids.push_back(q.value(0).toLongLong());
  std::vector<std::string> dumps;
  for (qlonglong id : ids) {
    std::string dump = rowsOf(db,
                              "SELECT study, participant, condition, parameters, seed, sources, status, outcome, "
                              "notes, failure FROM trial WHERE id = ?",
                              id);
    dump += "sensor\n" + rowsOf(db, "SELECT idx, name, group_name, lo, hi, bins FROM sensor WHERE trial_id = ? "
                                    "ORDER BY idx", id);
    dump += "frame\n" + rowsOf(db,
                               "SELECT step, t_ms, raw, quantised, action, reward, attention, hide_score, drum_score, "
                               "experience_id, current_experience_id, chosen_action, temperature FROM frame "
                               "WHERE trial_id = ? ORDER BY step",
                               id);
    dump += "neighbour\n" + rowsOf(db,
                                   "SELECT step, rank, experience_id, distance, value, mass FROM neighbour "
                                   "WHERE trial_id = ? ORDER BY step, rank",
                                   id);
    dump += "experience\n" + rowsOf(db,
                                    "SELECT id, created_step, value, value_step, mass, action_counts, merged_into, "
                                    "merged_at_step, forgotten_at_step FROM experience WHERE trial_id = ? ORDER BY id",
                                    id);
    dump += "event\n" + rowsOf(db, "SELECT t_ms, kind, value, detail FROM event WHERE trial_id = ? ORDER BY id", id);
    dumps.push_back(std::move(dump));
  }
  return dumps;
}

std::string withoutFirstLine(const std::string& text) {
  const size_t newline = text.find('\n');
  return newline == std::string::npos ? std::string() : text.substr(newline + 1);
}

}  // namespace eiha::testing
