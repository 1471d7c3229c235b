#pragma once

#include <cstdint>

#include <QString>

class QWidget;

namespace eiha::app {

/// The formats of Trial > Export.
enum class TrialExportFormat { Eaf, Boris, AnnotationsCsv, EventsCsv, FramesCsv };

/// What an export or import did, as a sentence for the status bar (or the error).
struct InterchangeOutcome {
  bool ok = false;
  bool duplicate = false;  ///< the file was imported into the trial before (nothing imported)
  QString message;
};

/// Trial > Export: writes the trial to `path` (ELAN and BORIS referencing the
/// trial's videos, copied beside the file when `withMedia`), with a progress
/// dialog over `parent` while it works. Opens its own connection. GUI thread.
InterchangeOutcome exportTrialFile(QWidget* parent, const QString& databasePath, int64_t trialId,
                                   TrialExportFormat format, const QString& path, bool withMedia);

/// Trial > Import annotations: reads coded events from an ELAN .eaf, a BORIS
/// .boris project or a CSV file (by its extension) into the trial, as `coder`'s
/// where the file names none; `replace` replaces an earlier import of the same
/// file. Errors name the file and line. Progress dialog as for exports.
InterchangeOutcome importAnnotationFile(QWidget* parent, const QString& databasePath, int64_t trialId,
                                        const QString& path, const QString& coder, bool replace = false);

}  // namespace eiha::app
