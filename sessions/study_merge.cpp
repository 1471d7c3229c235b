#include "sessions/study_merge.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>
#include <stdexcept>

#include "sessions/database.h"
#include "sessions/schema_manager.h"
#include "sessions/sql_util.h"

namespace eiha::sessions {
namespace {

/// A statement on `db` with its values bound in order; throws naming `what`.
QSqlQuery run(QSqlDatabase& db, const QString& sql, const QVariantList& values, const char* what) {
  QSqlQuery q(db);
  if (!q.prepare(sql)) throw std::runtime_error(std::string(what) + ": " + q.lastError().text().toStdString());
  for (const QVariant& v : values) q.addBindValue(v);
  execOrThrow(q, what);
  return q;
}

/// Child tables keyed by trial whose rows are copied as they are with the new trial id.
struct ChildTable {
  const char* name;
  const char* columns;  ///< every column but trial_id
};
constexpr ChildTable kPlainChildren[] = {
    {"sensor", "idx, name, group_name, lo, hi, bins"},
    {"frame",
     "step, t_ms, raw, quantised, action, reward, attention, hide_score, drum_score, experience_id, "
     "current_experience_id, chosen_action, temperature"},
    {"neighbour", "step, rank, experience_id, distance, value, mass"},
    {"experience",
     "id, created_step, value, value_step, mass, action_counts, merged_into, merged_at_step, forgotten_at_step"},
    {"event", "t_ms, kind, value, detail"},
    {"video_link", "path, offset_ms, label"},
};

class StudyMerger {
 public:
  StudyMerger(Database& out, const std::string& inputPath) : out_(out), db_(out.connection()) {
    report_.input = inputPath;
    inputFolder_ = QFileInfo(QString::fromStdString(inputPath)).absolutePath();
    outFolder_ = QFileInfo(QString::fromStdString(out.path())).absolutePath();
  }

  MergeReport merge() {
    WriteTransaction transaction(db_);
    run(db_,
        "INSERT INTO coder(name, created_at) SELECT name, created_at FROM src.coder s "
        "WHERE NOT EXISTS (SELECT 1 FROM coder c WHERE c.name = s.name)",
        {}, "merging the coders");
    run(db_,
        "INSERT INTO coding_code(study, key, name, colour, kind, position) "
        "SELECT study, key, name, colour, kind, position FROM src.coding_code s WHERE NOT EXISTS "
        "(SELECT 1 FROM coding_code c WHERE c.study = s.study AND (c.name = s.name OR (s.key <> '' AND c.key = s.key)))",
        {}, "merging the coding scheme");
    QSqlQuery trials = run(db_, "SELECT id, recorder_token, started_at, seed, condition FROM src.trial ORDER BY id", {},
                           "reading the trials");
    std::vector<QVariantList> rows;
    while (trials.next())
      rows.push_back({trials.value(0), trials.value(1), trials.value(2), trials.value(3), trials.value(4)});
    for (const QVariantList& t : rows) {
      if (alreadyThere(t)) {
        ++report_.skipped;
        continue;
      }
      copyTrial(t[0].toLongLong());
      ++report_.copied;
    }
    transaction.commit();
    return report_;
  }

 private:
  bool alreadyThere(const QVariantList& t) {
    QSqlQuery q = t[1].isNull() ? run(db_,
                                      "SELECT 1 FROM trial WHERE recorder_token IS NULL AND started_at = ? AND "
                                      "seed = ? AND condition = ?",
                                      {t[2], t[3], t[4]}, "looking the trial up")
                                : run(db_, "SELECT 1 FROM trial WHERE recorder_token = ?", {t[1]},
                                      "looking the trial up");
    return q.next();
  }

  void copyTrial(int64_t from) {
    const QVariant source = qlonglong(from);
    const int64_t to =
        run(db_,
            "INSERT INTO trial(study, participant, condition, parameters, seed, sources, started_at, ended_at, "
            "status, outcome, notes, recorder_token, failure) SELECT study, participant, condition, parameters, seed, "
            "sources, started_at, ended_at, status, outcome, notes, recorder_token, failure FROM src.trial WHERE id = ?",
            {source}, "copying the trial")
            .lastInsertId()
            .toLongLong();
    const QVariant target = qlonglong(to);
    for (const ChildTable& table : kPlainChildren) {
      const QString columns = QString::fromLatin1(table.columns);
      run(db_,
          QStringLiteral("INSERT INTO %1(trial_id, %2) SELECT ?, %2 FROM src.%1 WHERE trial_id = ? ORDER BY rowid")
              .arg(QString::fromLatin1(table.name), columns),
          {target, source}, "copying the trial's rows");
    }
    run(db_,
        "UPDATE video_link SET path = ? || '/' || path WHERE trial_id = ? AND substr(path, 1, 1) <> '/' AND ? <> ?",
        {inputFolder_, target, inputFolder_, outFolder_}, "keeping the video links' paths");
    copyMedia(source, target);
    copyAnnotations(source, target);
  }

  void copyMedia(const QVariant& source, const QVariant& target) {
    QSqlQuery media = run(db_, "SELECT id, kind, path FROM src.media WHERE trial_id = ? ORDER BY id", {source},
                          "reading the media");
    while (media.next()) {
      const QString path = storedMediaPath(media.value(2).toString(), target.toLongLong(), media.value(1).toString());
      const int64_t id = run(db_,
                             "INSERT INTO media(trial_id, kind, path, mime_type, width, height, nominal_fps) "
                             "SELECT ?, kind, ?, mime_type, width, height, nominal_fps FROM src.media WHERE id = ?",
                             {target, path, media.value(0)}, "copying a media reference")
                             .lastInsertId()
                             .toLongLong();
      run(db_, "INSERT INTO media_frame(media_id, idx, t_ms) SELECT ?, idx, t_ms FROM src.media_frame WHERE media_id = ?",
          {qlonglong(id), media.value(0)}, "copying the media frame times");
    }
  }

  /// Copies a media file stored beside the input into out's media folder and
  /// returns its path relative to out's folder; absolute references stay.
  QString storedMediaPath(const QString& stored, int64_t trialId, const QString& kind) {
    if (QDir::isAbsolutePath(stored)) return stored;
    const QString file = inputFolder_ + "/" + stored;
    if (!QFileInfo::exists(file)) {
      report_.warnings.push_back("media file " + file.toStdString() + " not found; its reference is kept");
      return file;
    }
    const QString dir = QString::fromStdString(out_.mediaDirectory());
    if (!QDir().mkpath(dir)) throw std::runtime_error("cannot create " + dir.toStdString());
    QString name = QStringLiteral("trial-%1-%2").arg(trialId).arg(kind);
    if (const QString suffix = QFileInfo(file).suffix(); !suffix.isEmpty()) name += "." + suffix;
    const QString copy = dir + "/" + name;
    QFile::remove(copy);
    if (!QFile::copy(file, copy))
      throw std::runtime_error("cannot copy " + file.toStdString() + " to " + copy.toStdString());
    return QDir(outFolder_).relativeFilePath(copy);
  }

  void copyAnnotations(const QVariant& source, const QVariant& target) {
    QSqlQuery imports = run(db_, "SELECT id FROM src.annotation_import WHERE trial_id = ? ORDER BY id", {source},
                            "reading the imports");
    std::vector<std::pair<QVariant, QVariant>> importIds;  // input id, output id
    while (imports.next()) {
      const QVariant id =
          run(db_,
              "INSERT INTO annotation_import(trial_id, format, source_path, content_sha256, imported_at, annotations) "
              "SELECT ?, format, source_path, content_sha256, imported_at, annotations FROM src.annotation_import "
              "WHERE id = ?",
              {target, imports.value(0)}, "copying an import")
              .lastInsertId();
      importIds.emplace_back(imports.value(0), id);
    }
    const char* columns = "coder, tier, label, start_ms, end_ms, comment, source, created_at, modified_at";
    run(db_,
        QStringLiteral("INSERT INTO annotation(trial_id, import_id, %1) SELECT ?, NULL, %1 FROM src.annotation "
                       "WHERE trial_id = ? AND import_id IS NULL ORDER BY id")
            .arg(columns),
        {target, source}, "copying the annotations");
    for (const auto& [from, to] : importIds)
      run(db_,
          QStringLiteral("INSERT INTO annotation(trial_id, import_id, %1) SELECT ?, ?, %1 FROM src.annotation "
                         "WHERE import_id = ? ORDER BY id")
              .arg(columns),
          {target, to, from}, "copying the imported annotations");
  }

  Database& out_;
  QSqlDatabase& db_;
  QString inputFolder_, outFolder_;
  MergeReport report_;
};

}  // namespace

MergeReport mergeStudy(Database& out, const std::string& inputPath) {
  const QFileInfo input(QString::fromStdString(inputPath));
  if (!input.isFile()) throw std::runtime_error(inputPath + ": no such file");
  if (input.canonicalFilePath() == QFileInfo(QString::fromStdString(out.path())).canonicalFilePath())
    throw std::runtime_error(inputPath + " is the output database itself");
  QSqlDatabase& db = out.connection();
  try {
    run(db, "ATTACH DATABASE ? AS src", {input.absoluteFilePath()}, "opening the input");
  } catch (const std::exception& e) {
    throw std::runtime_error(inputPath + ": " + e.what());
  }
  struct Detach {
    QSqlDatabase& db;
    ~Detach() { QSqlQuery(db).exec("DETACH DATABASE src"); }
  } detach{db};
  QSqlQuery version(db);
  if (!version.exec("PRAGMA src.user_version") || !version.next())
    throw std::runtime_error(inputPath + " is not a study database: " + version.lastError().text().toStdString());
  const int v = version.value(0).toInt();
  version.finish();
  if (v != kSchemaVersion)
    throw std::runtime_error(inputPath + " has schema version " + std::to_string(v) + ", not " +
                             std::to_string(kSchemaVersion) + " (open it once with this version of eiha to migrate it)");
  try {
    return StudyMerger(out, inputPath).merge();
  } catch (const std::exception& e) {
    throw std::runtime_error("merging " + inputPath + ": " + e.what());
  }
}

}  // namespace eiha::sessions
