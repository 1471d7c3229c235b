#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <string_view>

#include "devices/yarp/yarp_bottle.h"

namespace eiha::devices::yarp {

/// Where a port listens, as the name server reports it.
struct YarpContact {
  std::string name;  ///< the port name, e.g. /icub/head/rpc:i
  std::string host;  ///< IPv4 address or host name
  int port = 0;      ///< TCP port
  std::string carrier = "tcp";
  std::string address() const { return host + ":" + std::to_string(port); }
};

/// A blocking IPv4 TCP socket whose reads and writes wait at most a timeout (poll).
/// One thread uses it; abort() may be called from another to unblock it.
class TcpStream {
 public:
  /// Connects within `timeout_ms`; YarpError Unreachable naming `what` and the address.
  TcpStream(const std::string& host, int port, int timeout_ms, const std::string& what);
  TcpStream(const TcpStream&) = delete;
  TcpStream& operator=(const TcpStream&) = delete;
  ~TcpStream();

  void writeAll(std::string_view bytes);
  /// Reads exactly `count` bytes within `timeout_ms` (total); Timeout or Closed otherwise.
  void readExact(char* out, size_t count, int timeout_ms);
  /// Reads up to and without the next '\n' (and a '\r' before it).
  std::string readLine(int timeout_ms);
  /// True when bytes can be read within `timeout_ms` (or the peer closed: the read then says so).
  bool readable(int timeout_ms) const;
  /// Shuts the socket down so a blocked read returns (Closed). Thread safe.
  void abort();
  const std::string& what() const { return what_; }

 private:
  int fd_ = -1;
  std::string what_;  // names the peer in errors
  std::atomic<bool> aborted_{false};
};

/// The 8-byte tcp-carrier magic (with acks): 59 41 E4 1E 00 00 52 50.
std::string tcpCarrierMagic();
/// The ack a receiver sends after each message: 59 41 00 00 00 00 52 50.
std::string yarpAck();
/// A one-character port command block: 00 00 00 00 7E CH 00 01 ('d', 'D', 'r', 'q').
std::string portCommand(char command);
/// A text port command block: int32 strlen+1, 7E 00 00 01, the text, NUL ("D 3 1.5", "/peer").
std::string portTextCommand(const std::string& text);
/// A whole message: header 59 41 0A 00 00 00 52 50, the index (block count, 01, FF x 8,
/// each block's int32 length, int32 0) and the blocks (`payload` omitted when empty).
std::string yarpMessage(const std::string& command, const std::string& payload);

/// One message read from a connection: the port command and the payload after it.
struct YarpMessage {
  char command = 0;        ///< 'd', 'D', 'r', 'q', or 0 for a text command
  std::string text;        ///< a text command ("D <seq> <time>", "/peer"), without the NUL
  std::string payload;     ///< the bytes after the command block
  std::optional<int> seq;  ///< envelope of "D <seq> <time>"
  std::optional<double> time_s;
};

/// Splits a message body (all blocks joined) into command and payload; Malformed naming `what`.
YarpMessage parseMessageBody(std::string_view body, const std::string& what);

/// One tcp-carrier connection from this process to a YARP port (the sender side): the
/// handshake (magic, our unique connection name, the port's header reply), then
/// request/reply ('d'), data ('D') or a reversed stream ('r'). Acks are on.
/// Used by one thread; abort() may be called from another.
class YarpConnection {
 public:
  /// Connects and handshakes within `timeout_ms`. `ownName` must be unique ("/eiha/123/head/rpc").
  YarpConnection(const YarpContact& target, std::string ownName, YarpDialect dialect, int timeout_ms);
  ~YarpConnection();

  /// Sends `request` with 'd' and reads the raw reply Bottle and the ack (within the timeout).
  /// WrongDialect when only the ack comes (the port did not understand the request).
  Bottle rpc(const Bottle& request);
  /// Sends `data` with 'D' and an optional envelope "D <seq> <time>", then waits for the ack.
  void send(const Bottle& data, std::optional<int> seq = std::nullopt, double time_s = 0.0);
  /// Asks the port to write its output to this connection ('r'); reads the ack.
  void reverse();
  /// Reads the next streamed message (after reverse()) within `timeout_ms`, and acks it.
  YarpMessage readStreamed(int timeout_ms);
  /// True when a streamed message (or the close) is waiting.
  bool hasData(int timeout_ms = 0) const { return stream_.readable(timeout_ms); }
  /// Says goodbye ('q') and closes. Safe to call twice.
  void close();
  /// Unblocks a read from another thread (the reader gets Closed). Thread safe.
  void abort() { stream_.abort(); }

  const YarpContact& target() const { return target_; }
  YarpDialect dialect() const { return dialect_; }
  void setTimeout_ms(int timeout_ms) { timeout_ms_ = timeout_ms; }

 private:
  void readAck(const std::string& after);

  YarpContact target_;
  std::string ownName_;
  YarpDialect dialect_;
  int timeout_ms_;
  TcpStream stream_;
  bool closed_ = false;
};

}  // namespace eiha::devices::yarp
