#include "devices/yarp/yarp_name_client.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace eiha::devices::yarp {

namespace {

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

std::optional<int> parsePort(const std::string& text) {
  if (text.empty() || text.size() > 5) return std::nullopt;
  for (char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
  const int port = std::stoi(text);
  if (port <= 0 || port > 65535) return std::nullopt;
  return port;
}

std::string readFirstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (in) std::getline(in, line);
  return line;
}

std::string envOr(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value && *value ? std::string(value) : fallback;
}

}  // namespace

YarpNameServerAddress parseNameServerAddress(const std::string& text) {
  std::string rest = text;
  if (rest.rfind("yarp://", 0) == 0) rest = rest.substr(7);
  YarpNameServerAddress address;
  const size_t colon = rest.rfind(':');
  address.host = rest.substr(0, colon);
  if (colon != std::string::npos) {
    const auto port = parsePort(rest.substr(colon + 1));
    if (!port) throw std::invalid_argument("YARP name server '" + text + "': the port must be 1..65535");
    address.port = *port;
  }
  if (address.host.empty()) throw std::invalid_argument("YARP name server '" + text + "': no host");
  for (char c : address.host)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-')
      throw std::invalid_argument("YARP name server '" + text + "': '" + address.host +
                                  "' is not a host name or IPv4 address");
  return address;
}

std::string yarpConfigDirectory() {
  if (const char* home = std::getenv("YARP_CONFIG_HOME"); home && *home) return home;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::string(xdg) + "/yarp";
  return envOr("HOME", ".") + "/.config/yarp";
}

std::optional<YarpNameServerAddress> nameServerFromConfig() {
  const std::string dir = yarpConfigDirectory();
  std::string space = envOr("YARP_NAMESPACE", "");
  if (space.empty()) {
    const auto fields = tokens(readFirstLine(dir + "/yarp_namespace.conf"));
    space = fields.empty() ? "/root" : fields[0];
  }
  std::string file = "yarp.conf";
  if (space != "/root") {
    file.clear();
    for (char c : space) file += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    file += ".conf";
  }
  const std::string path = dir + "/" + file;
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::string line;
  std::getline(in, line);
  const auto fields = tokens(line);
  const auto port = fields.size() >= 2 ? parsePort(fields[1]) : std::nullopt;
  if (!port) throw std::invalid_argument(path + ":1: expected 'HOST PORT [yarp]', got '" + line + "'");
  return YarpNameServerAddress{fields[0], *port};
}

std::optional<YarpContact> parseRegistrationLine(const std::string& line) {
  const auto t = tokens(line);
  if (t.size() < 9 || t[0] != "registration" || t[1] != "name" || t[3] != "ip" || t[5] != "port" || t[7] != "type")
    return std::nullopt;
  const auto port = parsePort(t[6]);
  if (!port) return std::nullopt;
  return YarpContact{t[2], t[4], *port, t[8]};
}

YarpNameClient::YarpNameClient(YarpNameServerAddress server, int timeout_ms)
    : server_(std::move(server)), timeout_ms_(timeout_ms) {}

std::string YarpNameClient::request(const std::string& command) {
  TcpStream stream(server_.host, server_.port, timeout_ms_, "YARP name server " + server_.text());
  stream.writeAll("NAME_SERVER " + command + "\n");
  std::string registration;
  for (int lines = 0; lines < 64; ++lines) {
    const std::string line = stream.readLine(timeout_ms_);
    if (line.rfind("*** end of message", 0) == 0) return registration;
    if (line.rfind("registration ", 0) == 0 && registration.empty()) registration = line;
  }
  throw YarpError(YarpError::Kind::Malformed, stream.what() + ": no end line after '" + command + "'");
}

YarpContact YarpNameClient::query(const std::string& portName) {
  const std::string line = request("query " + portName);
  if (line.empty())
    throw YarpError(YarpError::Kind::UnknownPort,
                    "YARP port " + portName + " is not registered on the name server " + server_.text());
  const auto contact = parseRegistrationLine(line);
  if (!contact)
    throw YarpError(YarpError::Kind::Malformed,
                    "name server " + server_.text() + ": bad registration line '" + line + "'");
  return *contact;
}

YarpContact YarpNameClient::registerPort(const std::string& portName, const std::string& host, int port) {
  const std::string line = request("register " + portName + " tcp " + (host.empty() ? "..." : host) + " " +
                                   (port > 0 ? std::to_string(port) : "..."));
  const auto contact = parseRegistrationLine(line);
  if (!contact)
    throw YarpError(YarpError::Kind::Malformed, "name server " + server_.text() + " did not register " + portName +
                                                    (line.empty() ? "" : ": '" + line + "'"));
  return *contact;
}

void YarpNameClient::unregisterPort(const std::string& portName) { request("unregister " + portName); }

}  // namespace eiha::devices::yarp
