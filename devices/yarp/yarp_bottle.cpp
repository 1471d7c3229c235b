#include "devices/yarp/yarp_bottle.h"

#include <cstring>
#include <sstream>

namespace eiha::devices::yarp {

namespace {

constexpr int32_t kTagInt32 = 1;
constexpr int32_t kTagInt64 = 17;
constexpr int32_t kTagInt8 = 32;
constexpr int32_t kTagInt16 = 64;
constexpr int32_t kTagVocab = 9;
constexpr int32_t kTagString = 4;
constexpr int32_t kTagBlob = 12;
constexpr int32_t kTagList = 256;
constexpr int32_t kTagDict = 512;
constexpr int32_t kMaxCount = 1 << 24;           // items in one list
constexpr int32_t kMaxBytes = 64 * 1024 * 1024;  // one string or blob

int32_t float64Tag(YarpDialect d) { return d == YarpDialect::V3 ? 10 : 20; }
int32_t float32Tag(YarpDialect d) { return d == YarpDialect::V3 ? 128 : 10; }

int32_t tagOf(const BottleValue& v, YarpDialect d) {
  switch (v.type) {
    case BottleValue::Type::Int32:
      return kTagInt32;
    case BottleValue::Type::Int64:
      return kTagInt64;
    case BottleValue::Type::Float64:
      return float64Tag(d);
    case BottleValue::Type::Vocab:
      return kTagVocab;
    case BottleValue::Type::String:
      return kTagString;
    case BottleValue::Type::Blob:
      return kTagBlob;
    case BottleValue::Type::List:
      return kTagList;
  }
  return kTagList;
}

void encodeList(std::string& out, const std::vector<BottleValue>& items, YarpDialect d);

void encodeItem(std::string& out, const BottleValue& v, YarpDialect d) {
  switch (v.type) {
    case BottleValue::Type::Int32:
    case BottleValue::Type::Vocab:
      appendInt32(out, static_cast<int32_t>(v.integer));
      break;
    case BottleValue::Type::Int64:
      appendInt64(out, v.integer);
      break;
    case BottleValue::Type::Float64:
      appendFloat64(out, v.real);
      break;
    case BottleValue::Type::String:
    case BottleValue::Type::Blob:
      appendInt32(out, static_cast<int32_t>(v.bytes.size()));
      out += v.bytes;
      break;
    case BottleValue::Type::List:
      encodeList(out, v.list, d);
      break;
  }
}

// A list: its code (256, or 256 + T when every item has the same non-list tag T), count, items.
void encodeList(std::string& out, const std::vector<BottleValue>& items, YarpDialect d) {
  int32_t common = items.empty() ? 0 : tagOf(items.front(), d);
  for (const BottleValue& v : items)
    if (tagOf(v, d) != common) common = 0;
  if (common == kTagList) common = 0;
  appendInt32(out, kTagList + common);
  appendInt32(out, static_cast<int32_t>(items.size()));
  for (const BottleValue& v : items) {
    // A nested list's tag is its own code, which encodeList writes.
    if (common == 0 && v.type != BottleValue::Type::List) appendInt32(out, tagOf(v, d));
    encodeItem(out, v, d);
  }
}

std::vector<BottleValue> decodeList(ByteInput& in, int32_t code, YarpDialect d);

BottleValue decodeItem(ByteInput& in, int32_t tag, YarpDialect d) {
  if (tag & kTagList) return BottleValue::makeList(decodeList(in, tag, d));
  if (tag == kTagInt32) return BottleValue::int32(in.readInt32());
  if (tag == kTagInt64) return BottleValue::int64(in.readInt64());
  if (tag == float64Tag(d)) return BottleValue::float64(in.readFloat64());
  if (tag == float32Tag(d)) {
    float f = 0.0f;
    char raw[4];
    in.readExact(raw, 4);
    std::memcpy(&f, raw, 4);
    return BottleValue::float64(f);
  }
  if (tag == kTagInt8) {
    char raw[1];
    in.readExact(raw, 1);
    return BottleValue::int32(static_cast<int8_t>(raw[0]));
  }
  if (tag == kTagInt16) {
    char raw[2];
    in.readExact(raw, 2);
    int16_t v = 0;
    std::memcpy(&v, raw, 2);
    return BottleValue::int32(v);
  }
  if (tag == kTagVocab) {
    BottleValue v;
    v.type = BottleValue::Type::Vocab;
    v.integer = static_cast<uint32_t>(in.readInt32());
    return v;
  }
  if (tag == kTagString || tag == kTagBlob) {
    const int32_t length = in.readInt32();
    if (length < 0 || length > kMaxBytes)
      throw YarpError(YarpError::Kind::Malformed,
                      "Bottle string/blob length " + std::to_string(length) + " out of range");
    std::string bytes(static_cast<size_t>(length), '\0');
    in.readExact(bytes.data(), bytes.size());
    if (tag == kTagString && !bytes.empty() && bytes.back() == '\0') bytes.pop_back();  // older writers add a NUL
    return tag == kTagString ? BottleValue::string(std::move(bytes)) : BottleValue::blob(std::move(bytes));
  }
  if (tag == kTagDict) throw YarpError(YarpError::Kind::Malformed, "Bottle dictionaries (tag 512) are not supported");
  throw YarpError(YarpError::Kind::Malformed,
                  "unknown Bottle tag " + std::to_string(tag) + " (YARP " + dialectName(d) + ".x dialect)");
}

std::vector<BottleValue> decodeList(ByteInput& in, int32_t code, YarpDialect d) {
  if ((code & kTagList) == 0 || code < kTagList || code >= kTagDict)
    throw YarpError(YarpError::Kind::Malformed, "Bottle list code " + std::to_string(code) + " is not a list");
  const int32_t common = code - kTagList;
  const int32_t count = in.readInt32();
  if (count < 0 || count > kMaxCount)
    throw YarpError(YarpError::Kind::Malformed, "Bottle item count " + std::to_string(count) + " out of range");
  std::vector<BottleValue> items;
  items.reserve(static_cast<size_t>(std::min(count, 4096)));
  for (int32_t i = 0; i < count; ++i) items.push_back(decodeItem(in, common != 0 ? common : in.readInt32(), d));
  return items;
}

std::string formatReal(double v) {
  std::ostringstream s;
  s << v;
  std::string text = s.str();
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

}  // namespace

const char* dialectName(YarpDialect dialect) { return dialect == YarpDialect::V3 ? "3" : "4"; }

YarpDialect parseDialect(const std::string& text) {
  if (text == "3" || text == "3.x") return YarpDialect::V3;
  if (text == "4" || text == "4.x") return YarpDialect::V4;
  throw std::invalid_argument("YARP dialect '" + text + "': expected 3 or 4");
}

uint32_t vocab(std::string_view text) {
  uint32_t code = 0;
  for (size_t i = 0; i < text.size() && i < 4; ++i)
    code |= static_cast<uint32_t>(static_cast<unsigned char>(text[i])) << (8 * i);
  return code;
}

std::string vocabText(uint32_t code) {
  std::string text;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((code >> (8 * i)) & 0xFF);
    if (c == '\0') break;
    text += c;
  }
  return text;
}

BottleValue BottleValue::int32(int32_t v) {
  BottleValue b;
  b.integer = v;
  return b;
}
BottleValue BottleValue::int64(int64_t v) {
  BottleValue b;
  b.type = Type::Int64;
  b.integer = v;
  return b;
}
BottleValue BottleValue::float64(double v) {
  BottleValue b;
  b.type = Type::Float64;
  b.real = v;
  return b;
}
BottleValue BottleValue::makeVocab(std::string_view text) {
  BottleValue b;
  b.type = Type::Vocab;
  b.integer = vocab(text);
  return b;
}
BottleValue BottleValue::string(std::string text) {
  BottleValue b;
  b.type = Type::String;
  b.bytes = std::move(text);
  return b;
}
BottleValue BottleValue::blob(std::string data) {
  BottleValue b;
  b.type = Type::Blob;
  b.bytes = std::move(data);
  return b;
}
BottleValue BottleValue::makeList(std::vector<BottleValue> items) {
  BottleValue b;
  b.type = Type::List;
  b.list = std::move(items);
  return b;
}

double BottleValue::asDouble() const {
  if (type == Type::Float64) return real;
  if (type == Type::Int32 || type == Type::Int64) return static_cast<double>(integer);
  throw YarpError(YarpError::Kind::Malformed, "expected a number, got " + toText());
}

std::string BottleValue::toText() const {
  switch (type) {
    case Type::Int32:
    case Type::Int64:
      return std::to_string(integer);
    case Type::Float64:
      return formatReal(real);
    case Type::Vocab:
      return std::string(1, '[').append(vocabText(static_cast<uint32_t>(integer))).append(1, ']');
    case Type::String:
      return std::string(1, '"').append(bytes).append(1, '"');
    case Type::Blob:
      return "{blob " + std::to_string(bytes.size()) + " bytes}";
    case Type::List:
      return std::string(1, '(').append(bottleText(list)).append(1, ')');
  }
  return {};
}

std::string bottleText(const Bottle& bottle) {
  std::string text;
  for (const BottleValue& v : bottle) {
    if (!text.empty()) text += ' ';
    text += v.toText();
  }
  return text;
}

int32_t ByteInput::readInt32() {
  char raw[4];
  readExact(raw, 4);
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<unsigned char>(raw[i])) << (8 * i);
  return static_cast<int32_t>(v);
}

int64_t ByteInput::readInt64() {
  char raw[8];
  readExact(raw, 8);
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(static_cast<unsigned char>(raw[i])) << (8 * i);
  return static_cast<int64_t>(v);
}

double ByteInput::readFloat64() {
  const int64_t bits = readInt64();
  double v = 0.0;
  std::memcpy(&v, &bits, 8);
  return v;
}

void BufferInput::readExact(char* out, size_t count) {
  if (count > remaining())
    throw YarpError(YarpError::Kind::Malformed, what_ + ": truncated (needs " + std::to_string(count) +
                                                    " more bytes at offset " + std::to_string(used_) + ", has " +
                                                    std::to_string(remaining()) + ")");
  std::memcpy(out, data_.data() + used_, count);
  used_ += count;
}

void appendInt32(std::string& out, int32_t v) {
  const auto u = static_cast<uint32_t>(v);
  for (int i = 0; i < 4; ++i) out += static_cast<char>((u >> (8 * i)) & 0xFF);
}

void appendInt64(std::string& out, int64_t v) {
  const auto u = static_cast<uint64_t>(v);
  for (int i = 0; i < 8; ++i) out += static_cast<char>((u >> (8 * i)) & 0xFF);
}

void appendFloat64(std::string& out, double v) {
  int64_t bits = 0;
  std::memcpy(&bits, &v, 8);
  appendInt64(out, bits);
}

std::string encodeBottle(const Bottle& bottle, YarpDialect dialect) {
  std::string out;
  encodeList(out, bottle, dialect);
  return out;
}

Bottle decodeBottle(ByteInput& input, YarpDialect dialect) { return decodeList(input, input.readInt32(), dialect); }

Bottle decodeBottle(std::string_view data, YarpDialect dialect, const std::string& what) {
  BufferInput input(data, what);
  Bottle bottle;
  try {
    bottle = decodeBottle(input, dialect);
  } catch (const YarpError& error) {
    const std::string message = error.what();
    if (error.kind() != YarpError::Kind::Malformed || message.rfind(what, 0) == 0) throw;
    throw YarpError(YarpError::Kind::Malformed, what + ": " + message);
  }
  if (input.remaining() != 0)
    throw YarpError(YarpError::Kind::Malformed,
                    what + ": " + std::to_string(input.remaining()) + " bytes after the Bottle");
  return bottle;
}

}  // namespace eiha::devices::yarp
