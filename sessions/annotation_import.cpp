#include "sessions/annotation_import.h"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QSqlQuery>
#include <stdexcept>

#include "sessions/annotation_dao.h"
#include "sessions/sql_util.h"
#include "sessions/trial_dao.h"

namespace eiha::sessions {

ImportError::ImportError(std::string file, int line, const std::string& message)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message),
      file_(std::move(file)),
      line_(line) {}

std::string AnnotationImportLedger::contentHash(const std::string& path) {
  QFile file(qs(path));
  if (!file.open(QIODevice::ReadOnly))
    throw std::runtime_error("cannot read " + path + ": " + file.errorString().toStdString());
  QCryptographicHash hash(QCryptographicHash::Sha256);
  if (!hash.addData(&file)) throw std::runtime_error("cannot read " + path);
  return hash.result().toHex().toStdString();
}

int64_t AnnotationImportLedger::begin(int64_t trialId, const std::string& format, const std::string& path,
                                      const ImportOptions& options, int64_t& replaced) {
  const std::string absolute = QFileInfo(qs(path)).absoluteFilePath().toStdString();
  const std::string hash = contentHash(path);
  QSqlQuery earlier(db_.connection());
  earlier.prepare(
      "SELECT id, source_path, imported_at, (SELECT count(*) FROM annotation WHERE import_id = annotation_import.id), "
      "content_sha256 = ? FROM annotation_import WHERE trial_id = ? AND (content_sha256 = ? OR source_path = ?) "
      "ORDER BY id");
  earlier.addBindValue(qs(hash));
  earlier.addBindValue(qlonglong(trialId));
  earlier.addBindValue(qs(hash));
  earlier.addBindValue(qs(absolute));
  execOrThrow(earlier, "looking up earlier imports");
  std::vector<int64_t> previous;
  while (earlier.next()) {
    const int64_t count = earlier.value(3).toLongLong();
    if (!options.replace) {
      const bool sameContent = earlier.value(4).toBool();
      throw DuplicateImportError(path + " was already imported into trial " + std::to_string(trialId) + " on " +
                                 earlier.value(2).toString().toStdString() + " (" + std::to_string(count) +
                                 " annotations, from " + earlier.value(1).toString().toStdString() +
                                 (sameContent ? ", same content" : ", content changed since") +
                                 "); nothing imported. Import with replace (--replace) to replace those annotations");
    }
    previous.push_back(earlier.value(0).toLongLong());
    replaced += count;
  }
  for (int64_t id : previous) {
    QSqlQuery remove(db_.connection());
    remove.prepare("DELETE FROM annotation_import WHERE id = ?");  // its annotations go with it (ON DELETE CASCADE)
    remove.addBindValue(qlonglong(id));
    execOrThrow(remove, "removing an earlier import");
  }
  QSqlQuery insert(db_.connection());
  insert.prepare(
      "INSERT INTO annotation_import(trial_id, format, source_path, content_sha256, imported_at) VALUES (?, ?, ?, ?, "
      "?)");
  insert.addBindValue(qlonglong(trialId));
  insert.addBindValue(qs(format));
  insert.addBindValue(qs(absolute));
  insert.addBindValue(qs(hash));
  insert.addBindValue(qs(nowIso()));
  execOrThrow(insert, "recording an import");
  return insert.lastInsertId().toLongLong();
}

void AnnotationImportLedger::finish(int64_t importId, int64_t annotations) {
  QSqlQuery q(db_.connection());
  q.prepare("UPDATE annotation_import SET annotations = ? WHERE id = ?");
  q.addBindValue(qlonglong(annotations));
  q.addBindValue(qlonglong(importId));
  execOrThrow(q, "recording an import");
}

ImportResult storeImportedAnnotations(Database& db, int64_t trialId, const std::string& format, const std::string& path,
                                      std::vector<AnnotationRow> rows, const ImportOptions& options) {
  TrialDao(db.connection()).get(trialId);
  ImportResult result;
  const int64_t total = static_cast<int64_t>(rows.size());
  if (options.progress) options.progress(0, total);
  WriteTransaction transaction(db.connection());
  AnnotationImportLedger ledger(db);
  result.importId = ledger.begin(trialId, format, path, options, result.replaced);
  AnnotationDao dao(db.connection());
  for (AnnotationRow& a : rows) {
    a.trialId = trialId;
    a.start_ms += options.shift_ms;
    a.end_ms += options.shift_ms;
    if (a.start_ms < 0)
      throw ImportError(path, 0,
                        "annotation '" + a.label + "' starts before the trial (" + std::to_string(a.start_ms) + " ms)");
    if (a.coder.empty()) a.coder = options.coder;
    if (a.source != "proposed") a.source = "imported";
    a.importId = result.importId;
    dao.insert(a);
    if (options.progress && (++result.imported % 256 == 0)) options.progress(result.imported, total);
  }
  result.imported = total;
  ledger.finish(result.importId, total);
  transaction.commit();
  if (options.progress) options.progress(total, total);
  return result;
}

}  // namespace eiha::sessions
