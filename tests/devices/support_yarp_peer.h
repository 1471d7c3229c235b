#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace eiha::devices::testing {

/// Little-endian byte builders for the peer's own replies (written independently of the
/// code under test, from the protocol description in shared/reference/YARP.md).
std::string le32(int32_t v);
std::string le64f(double v);
std::string vocabBytes(const std::string& text);  ///< 4 bytes, packed LE, NUL padded

/// A request Bottle as the peer decodes it (its own minimal decoder).
struct PeerItem {
  enum class Kind { Int, Real, Vocab, Text, List } kind = Kind::Int;
  int64_t integer = 0;
  double real = 0.0;
  std::string text;  ///< vocab characters or string bytes
  std::vector<PeerItem> list;
  double number() const { return kind == Kind::Real ? real : static_cast<double>(integer); }
};
/// "set pos 3 20.5" (vocabs and strings bare, numbers with %g, lists in parentheses).
std::string peerText(const std::vector<PeerItem>& items);

/// A listening TCP socket on 127.0.0.1 (ephemeral port) with one thread per connection.
class PeerListener {
 public:
  using Handler = std::function<void(int fd)>;
  explicit PeerListener(Handler handler);
  ~PeerListener();
  int port() const { return port_; }
  /// Closes the listen socket and every connection, and joins the threads.
  void shutdown();

 private:
  void acceptLoop();
  Handler handler_;
  int listenFd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread acceptThread_;
  std::mutex mutex_;
  std::vector<int> fds_;
  std::vector<std::thread> threads_;
};

/// The name server's text protocol: NAME_SERVER query / register / unregister, several
/// lines per connection, replies ending CRLF and "*** end of message".
class PeerNameServer {
 public:
  PeerNameServer();
  int port() const { return listener_->port(); }
  void add(const std::string& name, int port);  ///< a port at 127.0.0.1:port, carrier tcp
  /// Names registered by clients (register minus unregister), and every command line received.
  std::vector<std::string> registered() const;
  std::vector<std::string> lines() const;
  void shutdown() { listener_->shutdown(); }

 private:
  void serve(int fd);
  mutable std::mutex mutex_;
  std::map<std::string, int> ports_;
  std::vector<std::string> registered_;
  std::vector<std::string> lines_;
  int nextPort_ = 20000;
  std::unique_ptr<PeerListener> listener_;
};

/// One YARP port speaking the tcp carrier (handshake, header reply, indexed messages,
/// d / D / r / q, acks). `reply` answers a 'd' payload with raw reply bytes (nullopt =
/// cannot parse: ack only; setting `ack` false sends no ack); `stream` makes each streamed
/// payload (after 'r', every period).
class PeerPort {
 public:
  using Reply = std::function<std::optional<std::string>(const std::string& payload, bool& ack)>;
  using Stream = std::function<std::string()>;
  PeerPort(Reply reply, Stream stream = {}, int streamPeriod_ms = 20);
  ~PeerPort();
  int port() const { return listener_->port(); }
  /// Connection names clients gave in the handshake, and 'D' payloads received.
  std::vector<std::string> clientNames() const;
  std::vector<std::string> dataReceived() const;
  void shutdown();

 private:
  void serve(int fd);
  Reply reply_;
  Stream stream_;
  int streamPeriod_ms_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::vector<std::string> clientNames_;
  std::vector<std::string> data_;
  std::unique_ptr<PeerListener> listener_;
};

/// How the peer control board answers (for failure tests).
enum class BoardMode {
  Normal,     ///< motion done as soon as the encoders reach the target (they jump there)
  NeverDone,  ///< motion done always 0 (YARP's fakeMotionControl)
  AckOnly,    ///< every request gets only the ack (the wrong dialect's symptom)
  Malformed,  ///< replies start with a bad list code
  Truncated,  ///< replies stop half way (the connection stays open)
};

/// The iCub's control boards for head (6), torso (3), left_arm (16), right_arm (16) under
/// `prefix`: <part>/rpc:i (3.x vocabs) or <part>/nws/rpc:i (4.x methods) and <part>/state:o
/// (the encoders every 20 ms, envelope "D seq time"), registered on `names`.
/// Float64 tag 10 (3.x) or 20 (4.x).
class PeerControlBoard {
 public:
  PeerControlBoard(PeerNameServer& names, bool v4 = false, const std::string& prefix = "/icub");
  ~PeerControlBoard();
  void setMode(BoardMode mode) { mode_.store(mode); }
  /// Every RPC request received, as text with the part: "head: set pos 2 10".
  std::vector<std::string> requests() const;
  /// The commanded position of a part's joint (degrees).
  double position(const std::string& part, int joint) const;
  /// Closes every port of every part (the robot vanishes).
  void shutdown();

 private:
  struct Part;
  std::optional<std::string> handle(Part& part, const std::string& payload, bool& ack);
  std::string encoderStream(Part& part);
  const bool v4_;
  std::atomic<BoardMode> mode_{BoardMode::Normal};
  mutable std::mutex mutex_;  // guards the parts' joints and requests_
  std::vector<std::unique_ptr<Part>> parts_;
  std::vector<std::string> requests_;
};

/// The eye camera's port (/icub/cam/left): streams an RGB image with rows padded to
/// `quantum` bytes; pixel (x, y) = (x, y, x + y) mod 256 except a painted face region (none).
class PeerCamera {
 public:
  PeerCamera(PeerNameServer& names, int width, int height, int quantum, bool v4 = false,
             const std::string& name = "/icub/cam/left");
  /// The Image payload bytes, laid out by hand from the protocol's table.
  static std::string imageBytes(int width, int height, int quantum, bool v4);
  void shutdown() { port_->shutdown(); }

 private:
  std::unique_ptr<PeerPort> port_;
};

}  // namespace eiha::devices::testing
