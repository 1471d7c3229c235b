#include "app/workbench/code_interchange.h"

#include <QApplication>
#include <QFileInfo>
#include <QProgressDialog>

#include "sessions/boris_export.h"
#include "sessions/boris_import.h"
#include "sessions/database.h"
#include "sessions/eaf_file.h"
#include "sessions/interchange.h"
#include "sessions/trial_csv.h"

namespace eiha::app {

namespace {

/// A progress dialog fed by the sessions layer's callbacks (called on this thread).
class Progress {
 public:
  Progress(QWidget* parent, const QString& text) : dialog_(text, QString(), 0, 100, parent) {
    dialog_.setWindowModality(Qt::WindowModal);
    dialog_.setMinimumDuration(400);  // only long work shows it
    dialog_.setValue(0);
  }
  sessions::ProgressCallback callback() {
    return [this](int64_t done, int64_t total) {
      dialog_.setValue(total > 0 ? static_cast<int>(100 * done / total) : 0);
      QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
    };
  }
  ~Progress() { dialog_.setValue(100); }

 private:
  QProgressDialog dialog_;
};

void openStore(sessions::Database& db, const QString& databasePath) {
  sessions::StoreOptions options;
  options.recoverInterrupted = false;
  db.openOrThrow(databasePath.toStdString(), options);
}

}  // namespace

InterchangeOutcome exportTrialFile(QWidget* parent, const QString& databasePath, int64_t trialId,
                                   TrialExportFormat format, const QString& path, bool withMedia) {
  try {
    sessions::Database db;
    openStore(db, databasePath);
    Progress progress(parent, QObject::tr("Exporting trial %1 to %2...").arg(trialId).arg(QFileInfo(path).fileName()));
    const std::string out = path.toStdString();
    int64_t count = 0;
    QStringList notes;
    switch (format) {
      case TrialExportFormat::Eaf:
      case TrialExportFormat::Boris: {
        sessions::ExportOptions options;
        options.withMedia = withMedia;
        options.progress = progress.callback();
        const sessions::ExportResult result = format == TrialExportFormat::Eaf
                                                  ? sessions::EafFile(db).exportTrial(trialId, out, options)
                                                  : sessions::BorisExport(db).exportTrial(trialId, out, options);
        count = result.written;
        notes << QObject::tr("%n video(s) referenced", nullptr, static_cast<int>(result.mediaFiles.size()));
        for (const std::string& w : result.warnings) notes << QString::fromStdString(w);
        break;
      }
      case TrialExportFormat::AnnotationsCsv:
        count = sessions::TrialCsv(db).exportAnnotations(trialId, out);
        break;
      case TrialExportFormat::EventsCsv:
        count = sessions::TrialCsv(db).exportEvents(trialId, out);
        break;
      case TrialExportFormat::FramesCsv:
        count = sessions::TrialCsv(db).exportFrames(trialId, out);
        break;
    }
    QString message = QObject::tr("Trial %1 exported to %2 (%3 rows)").arg(trialId).arg(path).arg(count);
    if (!notes.isEmpty()) message += QStringLiteral("; ") + notes.join(QStringLiteral("; "));
    return {true, false, message};
  } catch (const std::exception& error) {
    return {false, false,
            QObject::tr("Export of trial %1 to %2 failed: %3").arg(trialId).arg(path, QString::fromUtf8(error.what()))};
  }
}

InterchangeOutcome importAnnotationFile(QWidget* parent, const QString& databasePath, int64_t trialId,
                                        const QString& path, const QString& coder, bool replace) {
  try {
    sessions::Database db;
    openStore(db, databasePath);
    Progress progress(parent,
                      QObject::tr("Importing %1 into trial %2...").arg(QFileInfo(path).fileName()).arg(trialId));
    sessions::ImportOptions options;
    options.replace = replace;
    options.coder = coder.toStdString();
    options.progress = progress.callback();
    const QString suffix = QFileInfo(path).suffix().toLower();
    const std::string file = path.toStdString();
    sessions::ImportResult result;
    if (suffix == QLatin1String("eaf"))
      result = sessions::EafFile(db).importInto(trialId, file, options);
    else if (suffix == QLatin1String("boris"))
      result = sessions::BorisImport(db).importInto(trialId, file, options);
    else if (suffix == QLatin1String("csv") || suffix == QLatin1String("tsv"))
      result = sessions::TrialCsv(db).importAnnotations(trialId, file, options);
    else
      return {false, false, QObject::tr("%1: not an ELAN (.eaf), BORIS (.boris) or CSV (.csv) file").arg(path)};
    QString message =
        QObject::tr("%n coded event(s) imported from %1 into trial %2", nullptr, static_cast<int>(result.imported))
            .arg(path)
            .arg(trialId);
    if (result.replaced > 0)
      message += QObject::tr(" (%n from its earlier import replaced)", nullptr, static_cast<int>(result.replaced));
    return {true, false, message};
  } catch (const sessions::DuplicateImportError& error) {
    return {false, true, QString::fromUtf8(error.what())};
  } catch (const std::exception& error) {
    // ImportError's message names the file and line; the others name the trial or the database.
    return {false, false, QString::fromUtf8(error.what())};
  }
}

}  // namespace eiha::app
