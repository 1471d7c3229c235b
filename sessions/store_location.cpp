#include "sessions/store_location.h"

#include <QByteArray>
#include <QString>
#include <cctype>
#include <stdexcept>

namespace eiha::sessions {
namespace {

constexpr const char* kSchemes[] = {"postgresql://", "postgres://"};

[[noreturn]] void refuse(const std::string& url, const std::string& why) {
  throw std::invalid_argument("invalid database URL '" + url + "': " + why +
                              " (expected postgresql://user@host[:port]/dbname)");
}

std::string decoded(const std::string& url, const std::string& part) {
  for (size_t i = 0; i < part.size(); ++i)
    if (part[i] == '%' && (i + 2 >= part.size() || !std::isxdigit(static_cast<unsigned char>(part[i + 1])) ||
                           !std::isxdigit(static_cast<unsigned char>(part[i + 2]))))
      refuse(url, "bad percent escape in '" + part + "'");
  return QByteArray::fromPercentEncoding(QByteArray::fromStdString(part)).toStdString();
}

}  // namespace

bool StoreLocation::looksLikeUrl(const std::string& text) {
  for (const char* scheme : kSchemes)
    if (text.rfind(scheme, 0) == 0) return true;
  return false;
}

StoreLocation StoreLocation::parse(const std::string& text) {
  StoreLocation location;
  location.text = text;
  if (!looksLikeUrl(text)) {
    if (text.empty()) throw std::invalid_argument("no study database given (a file path or a postgresql:// URL)");
    if (text.find("://") != std::string::npos)
      throw std::invalid_argument("unknown kind of database URL '" + text +
                                  "' (a file path, or postgresql://user@host[:port]/dbname)");
    return location;
  }
  location.backend = StoreBackend::Postgresql;
  std::string rest = text.substr(text.find("://") + 3);
  std::string query;
  if (const size_t q = rest.find('?'); q != std::string::npos) {
    query = rest.substr(q + 1);
    rest.resize(q);
  }
  const size_t slash = rest.find('/');
  if (slash == std::string::npos) refuse(text, "no database name");
  std::string authority = rest.substr(0, slash);
  location.database = decoded(text, rest.substr(slash + 1));
  if (location.database.empty()) refuse(text, "no database name");
  if (location.database.find('/') != std::string::npos) refuse(text, "the database name contains '/'");
  if (const size_t at = authority.rfind('@'); at != std::string::npos) {
    const std::string userInfo = authority.substr(0, at);
    if (userInfo.find(':') != std::string::npos)
      refuse(text,
             "a password does not belong in the URL (it would be seen in the process list and kept in shell "
             "history); put it in ~/.pgpass or PGPASSWORD");
    location.user = decoded(text, userInfo);
    if (location.user.empty()) refuse(text, "empty user name before '@'");
    authority = authority.substr(at + 1);
  }
  const size_t bracket = authority.find(']');
  const size_t colon = authority.rfind(':');
  if (colon != std::string::npos && (bracket == std::string::npos ? authority.find(':') == colon : colon > bracket)) {
    const std::string port = authority.substr(colon + 1);
    bool ok = !port.empty() && port.size() <= 5 && port.find_first_not_of("0123456789") == std::string::npos;
    const int number = ok ? std::stoi(port) : 0;
    if (!ok || number < 1 || number > 65535) refuse(text, "the port '" + port + "' is not a number from 1 to 65535");
    location.port = number;
    authority.resize(colon);
  }
  location.host = decoded(text, authority);
  if (location.host.size() >= 2 && location.host.front() == '[' && location.host.back() == ']')
    location.host = location.host.substr(1, location.host.size() - 2);
  if (location.host.empty()) refuse(text, "no host");
  while (!query.empty()) {
    const size_t amp = query.find('&');
    const std::string pair = query.substr(0, amp);
    query = amp == std::string::npos ? "" : query.substr(amp + 1);
    const size_t eq = pair.find('=');
    const std::string key = pair.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : decoded(text, pair.substr(eq + 1));
    if (key == "password") refuse(text, "a password does not belong in the URL; put it in ~/.pgpass or PGPASSWORD");
    if (key != "sslmode") refuse(text, "unknown parameter '" + key + "' (only sslmode is accepted)");
    static const char* modes[] = {"disable", "allow", "prefer", "require", "verify-ca", "verify-full"};
    bool known = false;
    for (const char* mode : modes) known = known || value == mode;
    if (!known) refuse(text, "unknown sslmode '" + value + "'");
    location.sslmode = value;
  }
  return location;
}

std::string StoreLocation::describe() const {
  if (!isPostgresql()) return text;
  auto enc = [&](const std::string& s, const QByteArray& safe = {}) {
    return QByteArray::fromStdString(s).toPercentEncoding(safe).toStdString();
  };
  std::string url = "postgresql://";
  if (!user.empty()) url += enc(user) + "@";
  url += (host.find(':') != std::string::npos ? "[" + host + "]" : enc(host)) + ":" + std::to_string(port) + "/" +
         enc(database);
  if (!sslmode.empty()) url += "?sslmode=" + sslmode;
  return url;
}

}  // namespace eiha::sessions
