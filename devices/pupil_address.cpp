#include "devices/pupil_address.h"

#include <stdexcept>

namespace eiha::devices {

namespace {

constexpr const char* kScheme = "pupil://";
constexpr const char* kForm = "(pupil://HOST[:PORT])";

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

bool isLetterOrDigit(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

/// Why `host` is not a DNS name or IPv4 address, or empty when it is one.
std::string hostProblem(const std::string& host) {
  if (host.size() > 253) return "host name longer than 253 characters";
  size_t labelStart = 0;
  for (size_t i = 0; i <= host.size(); ++i) {
    if (i == host.size() || host[i] == '.') {
      const size_t length = i - labelStart;
      if (length == 0) return "empty label in host " + quoted(host);
      if (length > 63) return "label longer than 63 characters in host " + quoted(host);
      if (host[labelStart] == '-' || host[i - 1] == '-')
        return "a label of host " + quoted(host) + " starts or ends with '-'";
      labelStart = i + 1;
      continue;
    }
    const char c = host[i];
    if (isLetterOrDigit(c) || c == '-' || c == '_') continue;
    const std::string shown = c == ' ' ? std::string("a space") : "'" + std::string(1, c) + "'";
    return "host " + quoted(host) + " contains " + shown + " (a host name or IPv4 address only)";
  }
  return {};
}

}  // namespace

PupilConfig parsePupilAddress(const std::string& address) {
  const std::string scheme = kScheme;
  if (address.rfind(scheme, 0) != 0)
    throw std::invalid_argument(quoted(address) + " is not an eye-tracker address " + kForm);
  std::string rest = address.substr(scheme.size());
  if (!rest.empty() && rest.back() == '/') rest.pop_back();
  PupilConfig config;
  const auto colon = rest.rfind(':');
  if (colon != std::string::npos) {
    const std::string port = rest.substr(colon + 1);
    bool digits = !port.empty() && port.size() <= 5;
    for (char c : port) digits = digits && c >= '0' && c <= '9';
    const int number = digits ? std::stoi(port) : 0;
    if (number < 1 || number > 65535)
      throw std::invalid_argument("bad port " + quoted(port) + " in " + quoted(address) + " (1..65535)");
    config.remotePort = number;
    rest = rest.substr(0, colon);
  }
  if (rest.empty()) throw std::invalid_argument("no host in " + quoted(address) + " " + kForm);
  if (const std::string problem = hostProblem(rest); !problem.empty())
    throw std::invalid_argument(problem + " in " + quoted(address));
  config.host = rest;
  return config;
}

}  // namespace eiha::devices
