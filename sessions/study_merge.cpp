#include "sessions/study_merge.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QSqlRecord>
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
  q.setForwardOnly(true);
  if (!q.prepare(sql)) throw std::runtime_error(std::string(what) + ": " + q.lastError().text().toStdString());
  for (const QVariant& v : values) q.addBindValue(v);
  execOrThrow(q, what);
  return q;
}

/// Every value of the current row of `q`.
QVariantList rowOf(const QSqlQuery& q) {
  QVariantList values;
  for (int i = 0; i < q.record().count(); ++i) values.push_back(q.value(i));
  return values;
}

/// Every row `sql` gives on `db`, read before the caller writes anything.
std::vector<QVariantList> rowsOf(QSqlDatabase& db, const QString& sql, const QVariantList& values, const char* what) {
  QSqlQuery q = run(db, sql, values, what);
  std::vector<QVariantList> rows;
  while (q.next()) rows.push_back(rowOf(q));
  return rows;
}

/// Child tables keyed by trial whose rows are copied as they are with the new trial id.
struct ChildTable {
  const char* name;
  const char* columns;  ///< every column but trial_id (and a renumbered id)
  const char* order;    ///< the order rows are copied in (their order of recording)
};
constexpr ChildTable kPlainChildren[] = {
    {"sensor", "idx, name, group_name, lo, hi, bins", "idx"},
    {"frame",
     "step, t_ms, raw, quantised, action, reward, attention, hide_score, drum_score, experience_id, "
     "current_experience_id, chosen_action, temperature",
     "step"},
    {"neighbour", "step, rank, experience_id, distance, value, mass", "step, rank"},
    {"experience",
     "id, created_step, value, value_step, mass, action_counts, merged_into, merged_at_step, forgotten_at_step", "id"},
    {"event", "t_ms, kind, value, detail", "id"},
    {"video_link", "path, offset_ms, label", "id"},
};
constexpr const char* kTrialColumns =
    "study, participant, condition, parameters, seed, sources, started_at, ended_at, status, outcome, notes, "
    "recorder_token, failure";
constexpr const char* kAnnotationColumns =
    "coder, tier, label, start_ms, end_ms, comment, source, created_at, modified_at";

/// Copies trials from one open study database into another, row by row over
/// two connections, so that any pair of back ends works.
class StudyMerger {
 public:
  StudyMerger(Database& from, Database& out, std::string input)
      : out_(out), src_(from.connection()), db_(out.connection()) {
    report_.input = std::move(input);
    inputFolder_ = QString::fromStdString(from.folder());
    outFolder_ = QString::fromStdString(out.folder());
  }

  MergeReport merge() {
    WriteTransaction transaction(db_);
    QSqlQuery coders = run(src_, "SELECT name, created_at FROM coder ORDER BY name", {}, "reading the coders");
    while (coders.next())
      run(db_, "INSERT INTO coder(name, created_at) VALUES (?, ?) ON CONFLICT DO NOTHING", rowOf(coders),
          "merging the coders");
    QSqlQuery codes = run(src_, "SELECT study, key, name, colour, kind, position FROM coding_code ORDER BY id", {},
                          "reading the coding scheme");
    while (codes.next()) {
      const QVariantList code = rowOf(codes);
      const bool taken = run(db_, "SELECT 1 FROM coding_code WHERE study = ? AND (name = ? OR (key <> '' AND key = ?))",
                             {code[0], code[2], code[1]}, "merging the coding scheme")
                             .next();
      if (!taken)
        run(db_, "INSERT INTO coding_code(study, key, name, colour, kind, position) VALUES (?, ?, ?, ?, ?, ?)", code,
            "merging the coding scheme");
    }
    for (const QVariantList& t :
         rowsOf(src_, "SELECT id, recorder_token, started_at, seed, condition FROM trial ORDER BY id", {},
                "reading the trials")) {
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
    QSqlQuery q = t[1].isNull()
                      ? run(db_,
                            "SELECT 1 FROM trial WHERE recorder_token IS NULL AND started_at = ? AND "
                            "seed = ? AND condition = ?",
                            {t[2], t[3], t[4]}, "looking the trial up")
                      : run(db_, "SELECT 1 FROM trial WHERE recorder_token = ?", {t[1]}, "looking the trial up");
    return q.next();
  }

  /// Copies the rows of `table` (columns, in `order`) where `where` holds in the
  /// input into the output, each preceded by `leading` (columns and their values).
  void copyRows(const QString& table, const QString& columns, const QString& where, const QVariantList& whereValues,
                const QString& order, const QString& leading, const QVariantList& leadingValues) {
    QSqlQuery rows =
        run(src_, QStringLiteral("SELECT %1 FROM %2 WHERE %3 ORDER BY %4").arg(columns, table, where, order),
            whereValues, "reading the trial's rows");
    const int count = rows.record().count();
    QStringList marks;
    for (int i = 0; i < leadingValues.size() + count; ++i) marks << "?";
    QSqlQuery insert(db_);
    const QString sql =
        QStringLiteral("INSERT INTO %1(%2, %3) VALUES (%4)").arg(table, leading, columns, marks.join(", "));
    if (!insert.prepare(sql))
      throw std::runtime_error("copying the trial's rows: " + insert.lastError().text().toStdString());
    while (rows.next()) {
      int i = 0;
      for (const QVariant& v : leadingValues) insert.bindValue(i++, v);
      for (int c = 0; c < count; ++c) insert.bindValue(i++, rows.value(c));
      execOrThrow(insert, "copying the trial's rows");
    }
  }

  void copyTrial(int64_t from) {
    const QVariant source = qlonglong(from);
    QSqlQuery trial = run(src_, QStringLiteral("SELECT %1 FROM trial WHERE id = ?").arg(kTrialColumns), {source},
                          "reading the trial");
    if (!trial.next()) throw std::runtime_error("trial " + std::to_string(from) + " vanished while copying");
    QStringList marks;
    for (int i = 0; i < trial.record().count(); ++i) marks << "?";
    const int64_t to =
        run(db_, QStringLiteral("INSERT INTO trial(%1) VALUES (%2)").arg(kTrialColumns, marks.join(", ")), rowOf(trial),
            "copying the trial")
            .lastInsertId()
            .toLongLong();
    const QVariant target = qlonglong(to);
    for (const ChildTable& table : kPlainChildren)
      copyRows(table.name, table.columns, "trial_id = ?", {source}, table.order, "trial_id", {target});
    // A linked video relative to the input's folder keeps pointing at the same file.
    if (!inputFolder_.isEmpty() && inputFolder_ != outFolder_)
      run(db_, "UPDATE video_link SET path = ? || '/' || path WHERE trial_id = ? AND substr(path, 1, 1) <> '/'",
          {inputFolder_, target}, "keeping the video links' paths");
    copyMedia(source, target);
    copyAnnotations(source, target);
  }

  void copyMedia(const QVariant& source, const QVariant& target) {
    const std::vector<QVariantList> files = rowsOf(
        src_, "SELECT id, kind, path, mime_type, width, height, nominal_fps FROM media WHERE trial_id = ? ORDER BY id",
        {source}, "reading the media");
    for (const QVariantList& m : files) {
      const QString path = storedMediaPath(m[2].toString(), target.toLongLong(), m[1].toString());
      const int64_t id = run(db_,
                             "INSERT INTO media(trial_id, kind, path, mime_type, width, height, nominal_fps) "
                             "VALUES (?, ?, ?, ?, ?, ?, ?)",
                             {target, m[1], path, m[3], m[4], m[5], m[6]}, "copying a media reference")
                             .lastInsertId()
                             .toLongLong();
      copyRows("media_frame", "idx, t_ms", "media_id = ?", {m[0]}, "idx", "media_id", {qlonglong(id)});
    }
  }

  /// A media file stored relative to the input's folder: copied into out's
  /// media folder (path relative to out's folder) when out is a file, referenced
  /// by its absolute path when out has no folder (PostgreSQL). Absolute
  /// references, and relative ones of an input without a folder, stay.
  QString storedMediaPath(const QString& stored, int64_t trialId, const QString& kind) {
    if (QDir::isAbsolutePath(stored) || inputFolder_.isEmpty()) return stored;
    const QString file = inputFolder_ + "/" + stored;
    if (!QFileInfo::exists(file)) {
      report_.warnings.push_back("media file " + file.toStdString() + " not found; its reference is kept");
      return file;
    }
    if (outFolder_.isEmpty()) return file;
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
    const std::vector<QVariantList> found = rowsOf(src_,
                                                   "SELECT id, format, source_path, content_sha256, imported_at, "
                                                   "annotations FROM annotation_import WHERE trial_id = ? ORDER BY id",
                                                   {source}, "reading the imports");
    std::vector<std::pair<QVariant, QVariant>> importIds;  // input id, output id
    for (const QVariantList& i : found) {
      const QVariant id = run(db_,
                              "INSERT INTO annotation_import(trial_id, format, source_path, content_sha256, "
                              "imported_at, annotations) VALUES (?, ?, ?, ?, ?, ?)",
                              {target, i[1], i[2], i[3], i[4], i[5]}, "copying an import")
                              .lastInsertId();
      importIds.emplace_back(i[0], id);
    }
    copyRows("annotation", kAnnotationColumns, "trial_id = ? AND import_id IS NULL", {source}, "id", "trial_id",
             {target});
    for (const auto& [from, to] : importIds)
      copyRows("annotation", kAnnotationColumns, "import_id = ?", {from}, "id", "trial_id, import_id", {target, to});
  }

  Database& out_;
  QSqlDatabase& src_;
  QSqlDatabase& db_;
  QString inputFolder_, outFolder_;
  MergeReport report_;
};

/// Opens a study database to copy from: never migrated, crash recovery left to its owner.
void openInput(Database& input, const std::string& location) {
  StoreOptions options;
  options.upgradeSchema = false;
  options.recoverInterrupted = false;
  const OpenResult opened = input.open(location, options);
  if (!opened.ok()) throw std::runtime_error(opened.message);
}

}  // namespace

MergeReport copyStudy(Database& from, Database& to) {
  if (from.location().describe() == to.location().describe() ||
      (!from.folder().empty() && QFileInfo(QString::fromStdString(from.path())).canonicalFilePath() ==
                                     QFileInfo(QString::fromStdString(to.path())).canonicalFilePath()))
    throw std::runtime_error(from.path() + " is the output database itself");
  try {
    return StudyMerger(from, to, from.path()).merge();
  } catch (const std::exception& e) {
    throw std::runtime_error("copying " + from.path() + " into " + to.path() + ": " + e.what());
  }
}

MergeReport mergeStudy(Database& out, const std::string& inputPath) {
  const QFileInfo input(QString::fromStdString(inputPath));
  if (!input.isFile()) throw std::runtime_error(inputPath + ": no such file");
  if (input.canonicalFilePath() == QFileInfo(QString::fromStdString(out.path())).canonicalFilePath())
    throw std::runtime_error(inputPath + " is the output database itself");
  Database from;
  try {
    openInput(from, inputPath);
  } catch (const std::exception& e) {
    throw std::runtime_error(inputPath + " is not a study database of this version: " + e.what());
  }
  try {
    return StudyMerger(from, out, inputPath).merge();
  } catch (const std::exception& e) {
    throw std::runtime_error("merging " + inputPath + ": " + e.what());
  }
}

MergeReport copyStudy(const std::string& from, Database& to) {
  if (!StoreLocation::parse(from).isPostgresql() && !QFileInfo(QString::fromStdString(from)).isFile())
    throw std::runtime_error(from + ": no such file");
  Database input;
  openInput(input, from);
  return copyStudy(input, to);
}

}  // namespace eiha::sessions
