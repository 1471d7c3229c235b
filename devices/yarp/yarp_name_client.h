#pragma once

#include <optional>
#include <string>

#include "devices/yarp/yarp_connection.h"

namespace eiha::devices::yarp {

/// Where the YARP name server listens.
struct YarpNameServerAddress {
  std::string host;
  int port = 10000;
  std::string text() const { return "yarp://" + host + ":" + std::to_string(port); }
};

/// Parses "HOST[:PORT]" (port 10000 by default); std::invalid_argument naming `text` when malformed.
YarpNameServerAddress parseNameServerAddress(const std::string& text);

/// The name server from YARP's configuration file: yarp.conf (or the namespace's file,
/// `/icub` -> _icub.conf, from $YARP_NAMESPACE or yarp_namespace.conf) in $YARP_CONFIG_HOME,
/// else $XDG_CONFIG_HOME/yarp, else ~/.config/yarp. The file holds "HOST PORT [yarp]".
/// nullopt when there is no such file; std::invalid_argument naming the file when it is malformed.
std::optional<YarpNameServerAddress> nameServerFromConfig();
/// The configuration directory nameServerFromConfig() reads.
std::string yarpConfigDirectory();

/// The name server's text protocol ("NAME_SERVER query|register|unregister ...", lines
/// ending CRLF, "*** end of message"), over one TCP connection per request.
/// Not thread safe; each device thread keeps its own.
class YarpNameClient {
 public:
  explicit YarpNameClient(YarpNameServerAddress server, int timeout_ms = 2000);

  /// Where `portName` listens; YarpError UnknownPort naming it, Unreachable when the server is down.
  YarpContact query(const std::string& portName);
  /// Registers `portName` with carrier tcp; empty host / port 0 let the server choose ("...").
  /// Returns the registration the server made.
  YarpContact registerPort(const std::string& portName, const std::string& host = {}, int port = 0);
  /// Removes the registration of `portName`.
  void unregisterPort(const std::string& portName);

  const YarpNameServerAddress& server() const { return server_; }

 private:
  /// Sends one command line; returns the registration line (empty when only the end line came).
  std::string request(const std::string& command);

  YarpNameServerAddress server_;
  int timeout_ms_;
};

/// Parses "registration name /x ip 10.0.0.2 port 10002 type tcp"; nullopt when it is not one.
std::optional<YarpContact> parseRegistrationLine(const std::string& line);

}  // namespace eiha::devices::yarp
