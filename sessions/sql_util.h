#pragma once

#include <string>

#include <QSqlDatabase>
#include <QSqlQuery>

namespace eiha::sessions {

/// Runs one statement; throws std::runtime_error with SQLite's message and the statement.
void execOrThrow(QSqlDatabase& db, const std::string& sql);
/// Executes a prepared query; throws std::runtime_error naming `what` and SQLite's message.
void execOrThrow(QSqlQuery& query, const char* what);
/// True when the last error of `query` means the disk (or the size limit) is full.
bool isDiskFull(const QSqlQuery& query);

/// A write transaction (SqlDialect::beginWrite: on SQLite BEGIN IMMEDIATE takes the
/// write lock at once, so a concurrent writer waits in the busy timeout instead of failing later).
/// Rolls back unless commit() was called. Connection's thread only.
class WriteTransaction {
 public:
  explicit WriteTransaction(QSqlDatabase& db);
  ~WriteTransaction();
  WriteTransaction(const WriteTransaction&) = delete;
  WriteTransaction& operator=(const WriteTransaction&) = delete;
  void commit();  ///< throws std::runtime_error (then the transaction is rolled back)

 private:
  QSqlDatabase& db_;
  bool open_ = false;
};

}  // namespace eiha::sessions

#include <QVariant>
#include <optional>

namespace eiha::sessions {

/// An optional as a bindable value (NULL when empty).
template <typename T>
QVariant toVariant(const std::optional<T>& value) {
  if (!value) return QVariant();
  if constexpr (std::is_same_v<T, std::string>)
    return QString::fromStdString(*value);
  else
    return QVariant::fromValue(*value);
}
inline std::optional<int64_t> optionalInt(const QVariant& v) {
  return v.isNull() ? std::nullopt : std::optional<int64_t>(v.toLongLong());
}
inline std::optional<double> optionalDouble(const QVariant& v) {
  return v.isNull() ? std::nullopt : std::optional<double>(v.toDouble());
}
inline std::optional<std::string> optionalString(const QVariant& v) {
  return v.isNull() ? std::nullopt : std::optional<std::string>(v.toString().toStdString());
}
inline QString qs(const std::string& s) { return QString::fromStdString(s); }

}  // namespace eiha::sessions
