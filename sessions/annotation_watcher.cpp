#include "sessions/annotation_watcher.h"

#include <QSqlDriver>
#include <QSqlQuery>
#include <QVariant>

#include "sessions/database.h"
#include "sessions/logging.h"

namespace eiha::sessions {
namespace {
constexpr const char* kChannel = "eiha_annotation";
}

AnnotationWatcher::AnnotationWatcher(Database& db, std::chrono::milliseconds pollInterval, QObject* parent)
    : QObject(parent), db_(db) {
  QSqlDriver* driver = db_.connection().driver();
  if (db_.backend() == StoreBackend::Postgresql && driver && driver->hasFeature(QSqlDriver::EventNotifications)) {
    connect(driver, &QSqlDriver::notification, this,
            [this](const QString& name, QSqlDriver::NotificationSource source, const QVariant& payload) {
              if (name != QLatin1String(kChannel) || source == QSqlDriver::SelfSource) return;
              bool ok = false;
              const qint64 trial = payload.toString().toLongLong(&ok);
              emit annotationsChanged(ok ? trial : -1);
            });
    notified_ = driver->subscribeToNotification(QString::fromLatin1(kChannel));
    if (!notified_)
      qCWarning(lc_sessions) << "cannot LISTEN" << kChannel << "on" << QString::fromStdString(db_.path())
                             << "- polling instead";
  }
  if (notified_) return;
  poll();
  timer_.setInterval(pollInterval);
  connect(&timer_, &QTimer::timeout, this, &AnnotationWatcher::poll);
  timer_.start();
}

AnnotationWatcher::~AnnotationWatcher() {
  if (notified_ && db_.isOpen() && db_.connection().driver())
    db_.connection().driver()->unsubscribeFromNotification(QString::fromLatin1(kChannel));
}

void AnnotationWatcher::poll() {
  if (!db_.isOpen()) return;
  QSqlQuery q(db_.connection());
  if (!q.exec(db_.dialect().changeCounter()) || !q.next()) return;
  const QString version = q.value(0).toString();
  if (!lastVersion_.isNull() && version != lastVersion_) emit annotationsChanged(-1);
  lastVersion_ = version;
}

}  // namespace eiha::sessions
