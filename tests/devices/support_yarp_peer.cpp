// An in-test YARP peer on 127.0.0.1: name server, control boards, camera port. It builds
// its bytes with its own helpers from the protocol description (shared/reference/YARP.md),
// not with the client's encoder.

#include "tests/devices/support_yarp_peer.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace eiha::devices::testing {

namespace {

const std::string kAck("\x59\x41\x00\x00\x00\x00\x52\x50", 8);

bool readAll(int fd, char* out, size_t count) {
  size_t got = 0;
  while (got < count) {
    const ssize_t n = ::recv(fd, out + got, count - got, 0);
    if (n <= 0) return false;
    got += static_cast<size_t>(n);
  }
  return true;
}

bool writeAll(int fd, const std::string& bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<size_t>(n);
  }
  return true;
}

int32_t le32At(const std::string& bytes, size_t offset) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[offset + i])) << (8 * i);
  return static_cast<int32_t>(v);
}

// The peer's own decoder of the request Bottles the client sends.
struct PeerDecoder {
  const std::string& bytes;
  size_t at = 0;
  int32_t realTag;
  bool need(size_t n) const { return at + n <= bytes.size(); }
  int32_t int32() {
    if (!need(4)) throw std::runtime_error("short");
    const int32_t v = le32At(bytes, at);
    at += 4;
    return v;
  }
  PeerItem item(int32_t tag) {
    PeerItem out;
    if (tag & 256) {
      out.kind = PeerItem::Kind::List;
      out.list = list(tag);
    } else if (tag == 1) {
      out.integer = int32();
    } else if (tag == 9) {
      out.kind = PeerItem::Kind::Vocab;
      const int32_t code = int32();
      for (int i = 0; i < 4; ++i)
        if (const char c = static_cast<char>((code >> (8 * i)) & 0xFF)) out.text += c;
    } else if (tag == 4) {
      out.kind = PeerItem::Kind::Text;
      const int32_t n = int32();
      if (n < 0 || !need(static_cast<size_t>(n))) throw std::runtime_error("short");
      out.text = bytes.substr(at, static_cast<size_t>(n));
      at += static_cast<size_t>(n);
    } else if (tag == realTag) {
      out.kind = PeerItem::Kind::Real;
      if (!need(8)) throw std::runtime_error("short");
      std::memcpy(&out.real, bytes.data() + at, 8);
      at += 8;
    } else {
      throw std::runtime_error("tag");
    }
    return out;
  }
  std::vector<PeerItem> list(int32_t code) {
    const int32_t count = int32();
    std::vector<PeerItem> items;
    for (int32_t i = 0; i < count; ++i) items.push_back(item(code == 256 ? int32() : code - 256));
    return items;
  }
};

std::optional<std::vector<PeerItem>> decodeRequest(const std::string& payload, bool v4) {
  try {
    PeerDecoder d{payload, 0, v4 ? 20 : 10};
    const int32_t code = d.int32();
    if ((code & 256) == 0) return std::nullopt;
    auto items = d.list(code);
    if (d.at != payload.size()) return std::nullopt;
    return items;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// Heterogeneous list builder: code 256, count, then tag + value per item.
struct Het {
  std::string items;
  int count = 0;
  bool v4 = false;
  Het& vocab(const std::string& t) { return add(le32(9) + vocabBytes(t)); }
  Het& integer(int32_t v) { return add(le32(1) + le32(v)); }
  Het& real(double v) { return add(le32(v4 ? 20 : 10) + le64f(v)); }
  Het& raw(const std::string& tagged) { return add(tagged); }
  Het& add(const std::string& bytes) {
    items += bytes;
    ++count;
    return *this;
  }
  std::string bytes() const { return le32(256) + le32(count) + items; }
};

std::string okBytes() { return le32(256 + 9) + le32(1) + vocabBytes("ok"); }
std::string vocabOnly(const std::string& t) { return le32(256 + 9) + le32(1) + vocabBytes(t); }
std::string floatVector(const std::vector<double>& values, bool v4) {
  std::string out = le32(256 + (v4 ? 20 : 10)) + le32(static_cast<int32_t>(values.size()));
  for (double v : values) out += le64f(v);
  return out;
}

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string le32(int32_t v) {
  std::string out(4, '\0');
  const auto u = static_cast<uint32_t>(v);
  for (int i = 0; i < 4; ++i) out[i] = static_cast<char>((u >> (8 * i)) & 0xFF);
  return out;
}

std::string le64f(double v) {
  std::string out(8, '\0');
  std::memcpy(out.data(), &v, 8);  // x86-64 is little-endian
  return out;
}

std::string vocabBytes(const std::string& text) {
  std::string out(4, '\0');
  for (size_t i = 0; i < text.size() && i < 4; ++i) out[i] = text[i];
  return out;
}

std::string peerText(const std::vector<PeerItem>& items) {
  std::ostringstream out;
  bool first = true;
  for (const PeerItem& item : items) {
    if (!first) out << ' ';
    first = false;
    if (item.kind == PeerItem::Kind::List)
      out << '(' << peerText(item.list) << ')';
    else if (item.kind == PeerItem::Kind::Vocab || item.kind == PeerItem::Kind::Text)
      out << item.text;
    else
      out << item.number();
  }
  return out.str();
}

// --- PeerListener ---

PeerListener::PeerListener(Handler handler) : handler_(std::move(handler)) {
  listenFd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  const int one = 1;
  setsockopt(listenFd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // 127.0.0.1 only
  address.sin_port = 0;
  if (::bind(listenFd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(listenFd_, 16) != 0)
    throw std::runtime_error("peer: cannot listen on 127.0.0.1");
  socklen_t size = sizeof address;
  getsockname(listenFd_, reinterpret_cast<sockaddr*>(&address), &size);
  port_ = ntohs(address.sin_port);
  acceptThread_ = std::thread([this] { acceptLoop(); });
}

PeerListener::~PeerListener() { shutdown(); }

void PeerListener::acceptLoop() {
  while (!stop_.load()) {
    pollfd p{listenFd_, POLLIN, 0};
    if (::poll(&p, 1, 20) <= 0) continue;
    const int fd = ::accept(listenFd_, nullptr, nullptr);
    if (fd < 0) continue;
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // reply and ack go out at once
    std::lock_guard lock(mutex_);
    if (stop_.load()) {
      ::close(fd);
      break;
    }
    fds_.push_back(fd);
    threads_.emplace_back([this, fd] { handler_(fd); });
  }
}

void PeerListener::shutdown() {
  if (stop_.exchange(true)) return;
  acceptThread_.join();
  ::close(listenFd_);
  std::vector<std::thread> threads;
  {
    std::lock_guard lock(mutex_);
    for (int fd : fds_) ::shutdown(fd, SHUT_RDWR);
    threads.swap(threads_);
  }
  for (auto& t : threads) t.join();
  for (int fd : fds_) ::close(fd);
  fds_.clear();
}

// --- PeerNameServer ---

PeerNameServer::PeerNameServer() : listener_(std::make_unique<PeerListener>([this](int fd) { serve(fd); })) {}

void PeerNameServer::add(const std::string& name, int port) {
  std::lock_guard lock(mutex_);
  ports_[name] = port;
}

std::vector<std::string> PeerNameServer::registered() const {
  std::lock_guard lock(mutex_);
  return registered_;
}

std::vector<std::string> PeerNameServer::lines() const {
  std::lock_guard lock(mutex_);
  return lines_;
}

void PeerNameServer::serve(int fd) {
  std::string line;
  char c = 0;
  while (readAll(fd, &c, 1)) {
    if (c != '\n') {
      line += c;
      continue;
    }
    std::istringstream in(line);
    std::string word, command, name, carrier, ip, port;
    in >> word >> command >> name >> carrier >> ip >> port;
    std::string reply;
    {
      std::lock_guard lock(mutex_);
      lines_.push_back(line);
      auto registration = [&](const std::string& n, int p) {
        return "registration name " + n + " ip 127.0.0.1 port " + std::to_string(p) + " type tcp\r\n";
      };
      if (word == "NAME_SERVER" && command == "query" && ports_.count(name)) {
        reply = registration(name, ports_[name]);
      } else if (word == "NAME_SERVER" && command == "register") {
        const int p = port == "..." ? nextPort_++ : std::stoi(port);
        ports_[name] = p;
        registered_.push_back(name);
        reply = registration(name, p);
      } else if (word == "NAME_SERVER" && command == "unregister") {
        ports_.erase(name);
        std::erase(registered_, name);
      }
    }
    reply += "*** end of message\r\n";
    if (!writeAll(fd, reply)) break;
    line.clear();
  }
}

// --- PeerPort ---

PeerPort::PeerPort(Reply reply, Stream stream, int streamPeriod_ms)
    : reply_(std::move(reply)),
      stream_(std::move(stream)),
      streamPeriod_ms_(streamPeriod_ms),
      listener_(std::make_unique<PeerListener>([this](int fd) { serve(fd); })) {}

PeerPort::~PeerPort() { shutdown(); }

void PeerPort::shutdown() {
  stop_.store(true);
  listener_->shutdown();
}

std::vector<std::string> PeerPort::clientNames() const {
  std::lock_guard lock(mutex_);
  return clientNames_;
}

std::vector<std::string> PeerPort::dataReceived() const {
  std::lock_guard lock(mutex_);
  return data_;
}

void PeerPort::serve(int fd) {
  // Handshake: magic (8), name length + name with NUL, then our header reply.
  std::string magic(8, '\0'), length(4, '\0');
  if (!readAll(fd, magic.data(), 8) || magic[0] != 'Y' || magic[1] != 'A' || magic[6] != 'R' || magic[7] != 'P') return;
  if (!readAll(fd, length.data(), 4)) return;
  std::string name(static_cast<size_t>(le32At(length, 0)), '\0');
  if (!readAll(fd, name.data(), name.size())) return;
  {
    std::lock_guard lock(mutex_);
    clientNames_.push_back(name.substr(0, name.find('\0')));
  }
  if (!writeAll(fd, "YA" + le32(port()) + "RP")) return;
  while (!stop_.load()) {
    std::string header(8, '\0');
    if (!readAll(fd, header.data(), 8)) return;
    const int32_t indexLength = le32At(header, 2);
    if (indexLength == 0) continue;  // an ack
    std::string index(static_cast<size_t>(indexLength), '\0');
    if (!readAll(fd, index.data(), index.size())) return;
    const int blocks = static_cast<unsigned char>(index[0]), replies = static_cast<unsigned char>(index[1]);
    std::string lengths(static_cast<size_t>(4 * (blocks + replies)), '\0');
    if (!readAll(fd, lengths.data(), lengths.size())) return;
    size_t total = 0;
    for (int i = 0; i < blocks; ++i) total += static_cast<size_t>(le32At(lengths, 4 * static_cast<size_t>(i)));
    std::string body(total, '\0');
    if (!readAll(fd, body.data(), total) || total < 8) return;
    const char command = body[5];
    const size_t payloadAt = command == '\0' ? 8 + static_cast<size_t>(le32At(body, 0)) : 8;
    const std::string payload = body.substr(std::min(payloadAt, body.size()));
    if (command == 'q') return;
    if (command == 'd') {
      bool ack = true;
      const auto reply = reply_ ? reply_(payload, ack) : std::nullopt;
      if (reply && !writeAll(fd, *reply)) return;
      if (ack && !writeAll(fd, kAck)) return;
    } else if (command == 'r') {
      if (!writeAll(fd, kAck)) return;
      for (int seq = 0; !stop_.load() && stream_; ++seq) {
        char envelope[64];
        std::snprintf(envelope, sizeof envelope, "D %d %.5f", seq, nowSeconds());
        const std::string text(envelope);
        const std::string commandBlock =
            le32(static_cast<int32_t>(text.size() + 1)) + std::string("\x7E\x00\x00\x01", 4) + text + '\0';
        const std::string data = stream_();
        const std::string message = std::string("\x59\x41\x0A\x00\x00\x00\x52\x50\x02\x01", 10) +
                                    std::string(8, '\xFF') + le32(static_cast<int32_t>(commandBlock.size())) +
                                    le32(static_cast<int32_t>(data.size())) + le32(0) + commandBlock + data;
        if (!writeAll(fd, message)) return;
        char ack[64];
        while (::recv(fd, ack, sizeof ack, MSG_DONTWAIT) > 0) {
        }  // drain the client's acks
        std::this_thread::sleep_for(std::chrono::milliseconds(streamPeriod_ms_));
      }
      return;
    } else {
      {
        std::lock_guard lock(mutex_);
        data_.push_back(payload);
      }
      if (!writeAll(fd, kAck)) return;
    }
  }
}

// --- PeerControlBoard ---

struct PeerControlBoard::Part {
  std::string name;
  std::vector<double> positions;
  std::vector<double> speeds;
  int seq = 0;
  std::unique_ptr<PeerPort> rpc;
  std::unique_ptr<PeerPort> state;
};

PeerControlBoard::PeerControlBoard(PeerNameServer& names, bool v4, const std::string& prefix) : v4_(v4) {
  const std::vector<std::pair<std::string, int>> parts = {
      {"head", 6}, {"torso", 3}, {"left_arm", 16}, {"right_arm", 16}};
  for (const auto& [name, joints] : parts) {
    auto part = std::make_unique<Part>();
    Part* p = part.get();
    p->name = name;
    p->positions.assign(static_cast<size_t>(joints), 0.0);
    p->speeds.assign(static_cast<size_t>(joints), 10.0);
    p->rpc = std::make_unique<PeerPort>(
        [this, p](const std::string& payload, bool& ack) { return handle(*p, payload, ack); });
    p->state = std::make_unique<PeerPort>(nullptr, [this, p] { return encoderStream(*p); });
    names.add(prefix + "/" + name + (v4 ? "/nws/rpc:i" : "/rpc:i"), p->rpc->port());
    names.add(prefix + "/" + name + "/state:o", p->state->port());
    parts_.push_back(std::move(part));
  }
}

PeerControlBoard::~PeerControlBoard() { shutdown(); }

void PeerControlBoard::shutdown() {
  for (auto& part : parts_) {
    part->rpc->shutdown();
    part->state->shutdown();
  }
}

std::vector<std::string> PeerControlBoard::requests() const {
  std::lock_guard lock(mutex_);
  return requests_;
}

double PeerControlBoard::position(const std::string& part, int joint) const {
  std::lock_guard lock(mutex_);
  for (const auto& p : parts_)
    if (p->name == part) return p->positions.at(static_cast<size_t>(joint));
  return 0.0;
}

std::string PeerControlBoard::encoderStream(Part& part) {
  std::lock_guard lock(mutex_);
  return floatVector(part.positions, v4_);
}

std::optional<std::string> PeerControlBoard::handle(Part& part, const std::string& payload, bool& ack) {
  const BoardMode mode = mode_.load();
  if (mode == BoardMode::AckOnly) return std::nullopt;
  if (mode == BoardMode::Malformed) return le32(7) + le32(1) + le32(1);  // list code 7: not a list
  const auto request = decodeRequest(payload, v4_);
  if (!request) return std::nullopt;  // cannot parse: ack only
  std::lock_guard lock(mutex_);
  requests_.push_back(part.name + ": " + peerText(*request));
  const auto& r = *request;
  const int n = static_cast<int>(part.positions.size());
  const bool done = mode != BoardMode::NeverDone;
  std::string reply;
  auto validJoint = [&](size_t i) { return r.size() > i && r[i].number() >= 0 && r[i].number() < n; };
  auto joint = [&](size_t i) { return static_cast<size_t>(r[i].number()); };
  if (!v4_) {
    // 3.x: [set]/[get] vocab commands; tsta = seq and time.
    auto is = [&](const std::string& what) {
      Het h;
      h.vocab("is").vocab(what);
      return h;
    };
    auto finish = [&](Het h) { return h.vocab("tsta").integer(part.seq++).real(1797435785.5).vocab("ok").bytes(); };
    if (r.empty() || r[0].kind != PeerItem::Kind::Vocab || (r[0].text != "set" && r[0].text != "get")) {
      reply = vocabOnly("nak");
    } else if (r.size() < 2) {
      reply = vocabOnly("fail");
    } else if (r[0].text == "get" && r[1].text == "axes") {
      reply = finish(is("axes").integer(n));
    } else if (r[0].text == "get" && r[1].text == "don" && validJoint(2)) {
      reply = finish(is("don").integer(done ? 1 : 0));
    } else if (r[0].text == "get" && r[1].text == "encs") {
      Het h = is("encs");
      h.raw(floatVector(part.positions, false));
      reply = finish(h);
    } else if (r[0].text == "set" && r[1].text == "pos" && validJoint(2) && r.size() == 4) {
      part.positions[joint(2)] = r[3].number();
      reply = okBytes();
    } else if (r[0].text == "set" && r[1].text == "vel" && validJoint(2) && r.size() == 4) {
      part.speeds[joint(2)] = r[3].number();
      reply = okBytes();
    } else if (r[0].text == "set" && (r[1].text == "icmd" || r[1].text == "stos")) {
      reply = okBytes();
    } else {
      reply = vocabOnly("fail");
    }
  } else {
    // 4.x: Bottle(string method, args); status = list(1) holding vocab ok.
    const std::string status = le32(256) + le32(1) + le32(9) + vocabBytes("ok");
    auto getter = [&](const std::string& value) { return le32(256) + le32(2) + status + value; };
    const std::string method = !r.empty() && r[0].kind == PeerItem::Kind::Text ? r[0].text : "";
    if (method.empty()) return std::nullopt;  // old vocab commands get only an ack
    if (method == "getAxesRPC")
      reply = getter(le32(1) + le32(n));
    else if (method == "checkMotionDoneOneRPC" && validJoint(1))
      reply = getter(le32(9) + vocabBytes(done ? "ok" : "fail"));
    else if (method == "getEncoderAllRPC")
      reply = getter(floatVector(part.positions, true));
    else if (method == "positionMoveOneRPC" && validJoint(1) && r.size() == 3) {
      part.positions[joint(1)] = r[2].number();
      reply = status;
    } else if (method == "setTrajSpeedOneRPC" && validJoint(1) && r.size() == 3) {
      part.speeds[joint(1)] = r[2].number();
      reply = status;
    } else {
      reply = le32(256) + le32(1) + le32(9) + vocabBytes("err1");
    }
  }
  if (mode == BoardMode::Truncated) {
    ack = false;  // half a reply, then silence
    return reply.substr(0, reply.size() / 2);
  }
  return reply;
}

// --- PeerCamera ---

std::string PeerCamera::imageBytes(int width, int height, int quantum, bool v4) {
  (void)v4;  // the image layout has no float fields
  const int depth = 3;
  const int row = (width * depth + quantum - 1) / quantum * quantum;  // padded row bytes
  const int size = row * height;
  std::string out;
  out += le32(256) + le32(4);                             // 0: list of 4, tagged items
  out += le32(9) + vocabBytes("mat");                     // 8
  out += le32(9) + le32(0x626772);                        // 16: pixel code rgb
  out += le32(257) + le32(5);                             // 24: int32 list of 5
  out += le32(depth) + le32(size);                        // 32, 36
  out += le32((1 << 16) | quantum);                       // 40: quantum, 3.x top-is-low flag
  out += le32(width) + le32(height);                      // 44, 48
  out += le32(12) + le32(size);                           // 52: blob
  std::string pixels(static_cast<size_t>(size), '\xEE');  // padding bytes stay 0xEE
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      char* p = pixels.data() + y * row + x * depth;
      p[0] = static_cast<char>(x & 0xFF);        // R
      p[1] = static_cast<char>(y & 0xFF);        // G
      p[2] = static_cast<char>((x + y) & 0xFF);  // B
    }
  return out + pixels;
}

PeerCamera::PeerCamera(PeerNameServer& names, int width, int height, int quantum, bool v4, const std::string& name) {
  const std::string image = imageBytes(width, height, quantum, v4);
  port_ = std::make_unique<PeerPort>(
      nullptr, [image] { return image; }, 30);
  names.add(name, port_->port());
}

}  // namespace eiha::devices::testing
