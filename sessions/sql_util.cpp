#include "sessions/sql_util.h"

#include "sessions/sql_dialect.h"

#include <QSqlError>
#include <stdexcept>

namespace eiha::sessions {

void execOrThrow(QSqlDatabase& db, const std::string& sql) {
  QSqlQuery query(db);
  if (!query.exec(QString::fromStdString(sql)))
    throw std::runtime_error(query.lastError().text().toStdString() + " (in: " + sql + ")");
}

void execOrThrow(QSqlQuery& query, const char* what) {
  if (!query.exec()) throw std::runtime_error(std::string(what) + ": " + query.lastError().text().toStdString());
}

bool isDiskFull(const QSqlQuery& query) { return SqlDialect::of(query).isDiskFull(query.lastError()); }

WriteTransaction::WriteTransaction(QSqlDatabase& db) : db_(db) {
  execOrThrow(db_, SqlDialect::of(db_).beginWrite());
  open_ = true;
}

WriteTransaction::~WriteTransaction() {
  if (open_) {
    QSqlQuery query(db_);
    query.exec("ROLLBACK");
  }
}

void WriteTransaction::commit() {
  QSqlQuery query(db_);
  if (!query.exec("COMMIT")) {
    const std::string message = query.lastError().text().toStdString();
    QSqlQuery rollback(db_);
    rollback.exec("ROLLBACK");
    open_ = false;
    throw std::runtime_error("commit failed: " + message);
  }
  open_ = false;
}

}  // namespace eiha::sessions
