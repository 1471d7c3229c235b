#include "devices/yarp/yarp_connection.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace eiha::devices::yarp {

namespace {

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

// Serves a few bytes already read before the rest of the stream.
class PrefixedInput : public ByteInput {
 public:
  PrefixedInput(std::string prefix, TcpStream& stream, int timeout_ms)
      : prefix_(std::move(prefix)), stream_(stream), deadline_(Clock::now() + std::chrono::milliseconds(timeout_ms)) {}
  void readExact(char* out, size_t count) override {
    const size_t fromPrefix = std::min(count, prefix_.size() - used_);
    std::memcpy(out, prefix_.data() + used_, fromPrefix);
    used_ += fromPrefix;
    if (count > fromPrefix)
      stream_.readExact(out + fromPrefix, count - fromPrefix, std::max(1, remaining_ms(deadline_)));
  }

 private:
  std::string prefix_;
  size_t used_ = 0;
  TcpStream& stream_;
  Clock::time_point deadline_;
};

bool isHeader(std::string_view bytes) {
  return bytes.size() == 8 && bytes[0] == 'Y' && bytes[1] == 'A' && bytes[6] == 'R' && bytes[7] == 'P';
}

int32_t int32At(std::string_view bytes, size_t offset) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[offset + i])) << (8 * i);
  return static_cast<int32_t>(v);
}

std::string hex(std::string_view bytes) {
  static const char* digits = "0123456789ABCDEF";
  std::string text;
  for (unsigned char c : bytes) {
    if (!text.empty()) text += ' ';
    text += digits[c >> 4];
    text += digits[c & 15];
  }
  return text;
}

// Reads one message (header, index, blocks) and returns its body; acks are skipped.
std::string readMessageBody(TcpStream& stream, int timeout_ms) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  std::string header(8, '\0');
  for (;;) {
    stream.readExact(header.data(), 8, std::max(1, remaining_ms(deadline)));
    if (!isHeader(header))
      throw YarpError(YarpError::Kind::Malformed, stream.what() + ": not a YARP message header (" + hex(header) + ")");
    if (int32At(header, 2) != 0) break;  // 0 = an ack
  }
  const int32_t indexLength = int32At(header, 2);
  if (indexLength < 2 || indexLength > 64)
    throw YarpError(YarpError::Kind::Malformed, stream.what() + ": index length " + std::to_string(indexLength));
  std::string index(static_cast<size_t>(indexLength), '\0');
  stream.readExact(index.data(), index.size(), std::max(1, remaining_ms(deadline)));
  const int blocks = static_cast<unsigned char>(index[0]);
  const int replies = static_cast<unsigned char>(index[1]);
  std::string lengths(static_cast<size_t>(4 * (blocks + replies)), '\0');
  stream.readExact(lengths.data(), lengths.size(), std::max(1, remaining_ms(deadline)));
  int64_t total = 0;
  for (int i = 0; i < blocks; ++i) {
    const int32_t length = int32At(lengths, 4 * static_cast<size_t>(i));
    if (length < 0) throw YarpError(YarpError::Kind::Malformed, stream.what() + ": negative block length");
    total += length;
  }
  if (total > (256 << 20))
    throw YarpError(YarpError::Kind::Malformed, stream.what() + ": message of " + std::to_string(total) + " bytes");
  std::string body(static_cast<size_t>(total), '\0');
  stream.readExact(body.data(), body.size(), std::max(1, remaining_ms(deadline)));
  return body;
}

}  // namespace

TcpStream::TcpStream(const std::string& host, int port, int timeout_ms, const std::string& what) : what_(what) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string address = host + ":" + std::to_string(port);
  const std::string where = what.find(address) == std::string::npos ? what + " at " + address : what;
  if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 || !found)
    throw YarpError(YarpError::Kind::Unreachable, where + ": unknown host");
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    freeaddrinfo(found);
    throw YarpError(YarpError::Kind::Unreachable, where + ": " + std::strerror(errno));
  }
  const int flags = fcntl(fd_, F_GETFL, 0);
  fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
  int rc = ::connect(fd_, found->ai_addr, found->ai_addrlen);
  freeaddrinfo(found);
  if (rc != 0 && errno == EINPROGRESS) {
    pollfd p{fd_, POLLOUT, 0};
    rc = ::poll(&p, 1, timeout_ms);
    int error = 0;
    socklen_t size = sizeof error;
    getsockopt(fd_, SOL_SOCKET, SO_ERROR, &error, &size);
    if (rc == 1 && error == 0)
      rc = 0;
    else {
      errno = rc == 0 ? ETIMEDOUT : error;
      rc = -1;
    }
  }
  if (rc != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw YarpError(YarpError::Kind::Unreachable, where + " unreachable: " + reason);
  }
  const int one = 1;
  setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  what_ = where;
}

TcpStream::~TcpStream() {
  if (fd_ >= 0) ::close(fd_);
}

void TcpStream::writeAll(std::string_view bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 5000) <= 0) throw YarpError(YarpError::Kind::Timeout, what_ + ": cannot send");
    } else {
      throw YarpError(YarpError::Kind::Closed,
                      what_ + ": connection lost while sending (" + std::strerror(errno) + ")");
    }
  }
}

void TcpStream::readExact(char* out, size_t count, int timeout_ms) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  size_t got = 0;
  while (got < count) {
    if (aborted_.load()) throw YarpError(YarpError::Kind::Closed, what_ + ": connection closed");
    const ssize_t n = ::recv(fd_, out + got, count - got, 0);
    if (n > 0) {
      got += static_cast<size_t>(n);
      continue;
    }
    if (n == 0) throw YarpError(YarpError::Kind::Closed, what_ + ": the peer closed the connection");
    if (errno != EAGAIN && errno != EINTR)
      throw YarpError(YarpError::Kind::Closed, what_ + ": connection lost (" + std::strerror(errno) + ")");
    const int wait_ms = remaining_ms(deadline);
    pollfd p{fd_, POLLIN, 0};
    if (wait_ms == 0 || ::poll(&p, 1, std::min(wait_ms, 100)) < 0 ||
        (remaining_ms(deadline) == 0 && !(p.revents & POLLIN)))
      throw YarpError(YarpError::Kind::Timeout,
                      what_ + ": no answer within " + std::to_string(timeout_ms) + " ms" +
                          (got ? " (" + std::to_string(got) + " of " + std::to_string(count) + " bytes)" : ""));
  }
}

std::string TcpStream::readLine(int timeout_ms) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  std::string line;
  char c = 0;
  for (;;) {
    readExact(&c, 1, std::max(1, remaining_ms(deadline)));
    if (c == '\n') break;
    line += c;
    if (line.size() > 65536) throw YarpError(YarpError::Kind::Malformed, what_ + ": line too long");
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

bool TcpStream::readable(int timeout_ms) const {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0;
}

void TcpStream::abort() {
  aborted_.store(true);
  if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
}

std::string tcpCarrierMagic() { return std::string("\x59\x41\xE4\x1E\x00\x00\x52\x50", 8); }

std::string yarpAck() { return std::string("\x59\x41\x00\x00\x00\x00\x52\x50", 8); }

std::string portCommand(char command) {
  std::string block("\x00\x00\x00\x00\x7E", 5);
  block += command;
  block += std::string("\x00\x01", 2);
  return block;
}

std::string portTextCommand(const std::string& text) {
  std::string block;
  appendInt32(block, static_cast<int32_t>(text.size() + 1));
  block += std::string("\x7E\x00\x00\x01", 4);
  block += text;
  block += '\0';
  return block;
}

std::string yarpMessage(const std::string& command, const std::string& payload) {
  const int blocks = payload.empty() ? 1 : 2;
  std::string out("\x59\x41\x0A\x00\x00\x00\x52\x50", 8);
  out += static_cast<char>(blocks);
  out += '\x01';
  out += std::string(8, '\xFF');
  appendInt32(out, static_cast<int32_t>(command.size()));
  if (!payload.empty()) appendInt32(out, static_cast<int32_t>(payload.size()));
  appendInt32(out, 0);
  out += command;
  out += payload;
  return out;
}

YarpMessage parseMessageBody(std::string_view body, const std::string& what) {
  if (body.size() < 8 || body[4] != '\x7E')
    throw YarpError(YarpError::Kind::Malformed,
                    what + ": message without a port command (" + hex(body.substr(0, 8)) + ")");
  YarpMessage message;
  message.command = body[5];
  size_t used = 8;
  if (message.command == '\0') {
    const int32_t length = int32At(body, 0);
    if (length < 1 || static_cast<size_t>(length) > body.size() - 8)
      throw YarpError(YarpError::Kind::Malformed, what + ": text command length " + std::to_string(length));
    message.text.assign(body.substr(8, static_cast<size_t>(length) - 1));
    used += static_cast<size_t>(length);
    if (message.text.size() > 2 && message.text[0] == 'D' && message.text[1] == ' ') {
      char* end = nullptr;
      const long seq = std::strtol(message.text.c_str() + 2, &end, 10);
      if (end && *end == ' ') {
        message.seq = static_cast<int>(seq);
        message.time_s = std::strtod(end + 1, nullptr);
      }
    }
  }
  message.payload.assign(body.substr(used));
  return message;
}

YarpConnection::YarpConnection(const YarpContact& target, std::string ownName, YarpDialect dialect, int timeout_ms)
    : target_(target),
      ownName_(std::move(ownName)),
      dialect_(dialect),
      timeout_ms_(timeout_ms),
      stream_(target.host, target.port, timeout_ms, "YARP port " + target.name) {
  std::string hello = tcpCarrierMagic();
  appendInt32(hello, static_cast<int32_t>(ownName_.size() + 1));
  hello += ownName_;
  hello += '\0';
  stream_.writeAll(hello);
  std::string reply(8, '\0');
  stream_.readExact(reply.data(), 8, timeout_ms_);
  if (reply[0] != 'Y' || reply[1] != 'A' || reply[6] != 'R' || reply[7] != 'P')
    throw YarpError(YarpError::Kind::Malformed,
                    stream_.what() + ": bad header reply to the tcp handshake (" + hex(reply) + ")");
}

YarpConnection::~YarpConnection() {
  try {
    close();
  } catch (const YarpError&) {
    // the peer is gone already
  }
}

void YarpConnection::readAck(const std::string& after) {
  std::string ack(8, '\0');
  stream_.readExact(ack.data(), 8, timeout_ms_);
  if (ack != yarpAck())
    throw YarpError(YarpError::Kind::Malformed,
                    stream_.what() + ": expected an ack after " + after + ", got " + hex(ack));
}

Bottle YarpConnection::rpc(const Bottle& request) {
  stream_.writeAll(yarpMessage(portCommand('d'), encodeBottle(request, dialect_)));
  std::string first(4, '\0');
  stream_.readExact(first.data(), 4, timeout_ms_);
  if (first == std::string("\x59\x41\x00\x00", 4)) {
    std::string rest(4, '\0');
    stream_.readExact(rest.data(), 4, timeout_ms_);
    if (first + rest == yarpAck())
      throw YarpError(YarpError::Kind::WrongDialect, stream_.what() + " acknowledged " + bottleText(request) +
                                                         " but never answered: it does not speak the YARP " +
                                                         dialectName(dialect_) +
                                                         ".x dialect (try the other one: --yarp-dialect " +
                                                         (dialect_ == YarpDialect::V3 ? "4" : "3") + ")");
    throw YarpError(YarpError::Kind::Malformed, stream_.what() + ": bad reply " + hex(first + rest));
  }
  PrefixedInput input(first, stream_, timeout_ms_);
  Bottle reply;
  try {
    reply = decodeBottle(input, dialect_);
  } catch (const YarpError& error) {
    if (error.kind() == YarpError::Kind::Timeout)
      throw YarpError(YarpError::Kind::Malformed,
                      stream_.what() + ": truncated reply to " + bottleText(request) + " (" + error.what() + ")");
    if (error.kind() == YarpError::Kind::Malformed)
      throw YarpError(YarpError::Kind::Malformed,
                      stream_.what() + ": malformed reply to " + bottleText(request) + ": " + error.what());
    throw;
  }
  readAck("the reply to " + bottleText(request));
  return reply;
}

void YarpConnection::send(const Bottle& data, std::optional<int> seq, double time_s) {
  std::string command = portCommand('D');
  if (seq) {
    char envelope[64];
    std::snprintf(envelope, sizeof envelope, "D %d %.6f", *seq, time_s);
    command = portTextCommand(envelope);
  }
  stream_.writeAll(yarpMessage(command, encodeBottle(data, dialect_)));
  readAck(bottleText(data));
}

void YarpConnection::reverse() {
  stream_.writeAll(yarpMessage(portCommand('r'), {}));
  readAck("the reverse command");
}

YarpMessage YarpConnection::readStreamed(int timeout_ms) {
  const std::string body = readMessageBody(stream_, timeout_ms);
  stream_.writeAll(yarpAck());
  return parseMessageBody(body, stream_.what());
}

void YarpConnection::close() {
  if (closed_) return;
  closed_ = true;
  stream_.writeAll(yarpMessage(portCommand('q'), {}));
}

}  // namespace eiha::devices::yarp
