#include "tests/app/support_code_trial.h"

#include <QDir>
#include <QFileInfo>
#include <stdexcept>

#include "app/runtime/trial_runner.h"
#include "app/runtime/trial_recording.h"
#include "sessions/database.h"
#include "sessions/media_dao.h"

namespace eiha::app::testing {

int64_t recordCodeTrial(const QString& databasePath, int steps, uint64_t seed) {
  TrialRunnerConfig config;
  config.seed = seed;
  config.study = "code-study";
  config.participant = "P03";
  config.timeLimit_s = steps / 10.0;
  config.stopWhenBothLearned = false;
  TrialRunner trial(config);
  auto recorder = makeTrialRecorder(databasePath.toStdString(), /*waitForVideo=*/true);  // every frame, for frame-exact checks
  auto* recording = dynamic_cast<TrialRecording*>(recorder.get());
  trial.addObserver(recorder.get());
  trial.setRenderImages(true);
  trial.runToEnd();
  if (!recording->flush()) throw std::runtime_error("the test trial was not recorded");
  const int64_t id = *recording->trialId();
  recorder.reset();
  return id;
}

QString recordedVideoPath(const QString& databasePath, int64_t trialId, const std::string& kind) {
  sessions::Database database;
  sessions::StoreOptions options;
  options.recoverInterrupted = false;
  database.openOrThrow(databasePath.toStdString(), options);
  for (const sessions::MediaRow& media : sessions::MediaDao(database.connection()).media(trialId))
    if (media.kind == kind) {
      const QString path = QString::fromStdString(media.path);
      return QFileInfo(path).isRelative() ? QFileInfo(databasePath).absoluteDir().filePath(path) : path;
    }
  return {};
}

}  // namespace eiha::app::testing
