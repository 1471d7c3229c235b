#include "tests/sessions/support_store.h"

#include <sys/stat.h>

#include <QSqlError>
#include <QSqlQuery>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace eiha::testing {

QVariant scalar(sessions::Database& db, const std::string& sql) {
  QSqlQuery q(db.connection());
  if (!q.exec(QString::fromStdString(sql))) throw std::runtime_error(q.lastError().text().toStdString() + ": " + sql);
  if (!q.next()) return QVariant();
  return q.value(0);
}

std::string readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void writeFileBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

unsigned permissions(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return 0;
  return info.st_mode & 0777;
}

}  // namespace eiha::testing
