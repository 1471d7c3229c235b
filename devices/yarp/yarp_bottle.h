#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace eiha::devices::yarp {

/// The two YARP wire dialects: 3.x (float64 tag 10, vocab control-board RPC; what iCubs run)
/// and 4.x (float64 tag 20, the nws RPC method names). docs/devices.md, shared reference YARP.md.
enum class YarpDialect { V3, V4 };

/// "3" or "4".
const char* dialectName(YarpDialect dialect);
/// Parses "3" / "3.x" / "4" / "4.x"; std::invalid_argument naming `text` otherwise.
YarpDialect parseDialect(const std::string& text);

/// What went wrong talking YARP; the message names the port or address.
class YarpError : public std::runtime_error {
 public:
  enum class Kind {
    Unreachable,   ///< TCP connect failed (name server or port down)
    UnknownPort,   ///< the name server does not know the port
    Timeout,       ///< no (complete) answer within the timeout
    Closed,        ///< the peer closed the connection
    Malformed,     ///< bytes that are not the protocol (bad magic, bad Bottle, truncated)
    WrongDialect,  ///< a command acknowledged but never answered: the other YARP version
    Refused,       ///< the device answered [fail] / [nak] / an error status
  };
  YarpError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

/// Packs up to 4 characters little-endian into a vocab ("pos" -> 0x00736F70).
uint32_t vocab(std::string_view text);
/// The characters of a vocab code (trailing NULs dropped).
std::string vocabText(uint32_t code);

/// One Bottle item: int32, int64, float64, vocab, string, blob or a nested list.
/// int8/int16 decode as Int32, float32 as Float64. Plain value type.
struct BottleValue {
  enum class Type { Int32, Int64, Float64, Vocab, String, Blob, List };
  Type type = Type::Int32;
  int64_t integer = 0;            ///< Int32, Int64, and the vocab code
  double real = 0.0;              ///< Float64
  std::string bytes;              ///< String and Blob
  std::vector<BottleValue> list;  ///< List

  static BottleValue int32(int32_t v);
  static BottleValue int64(int64_t v);
  static BottleValue float64(double v);
  static BottleValue makeVocab(std::string_view text);
  static BottleValue string(std::string text);
  static BottleValue blob(std::string data);
  static BottleValue makeList(std::vector<BottleValue> items);

  bool isNumber() const { return type == Type::Int32 || type == Type::Int64 || type == Type::Float64; }
  /// Int or float as a double (YARP treats them as interchangeable); Malformed otherwise.
  double asDouble() const;
  bool isVocab(std::string_view text) const { return type == Type::Vocab && integer == vocab(text); }
  /// Text form for messages: [pos] 3 20.0 "text" (1 2).
  std::string toText() const;
};

using Bottle = std::vector<BottleValue>;

/// Text form of a whole Bottle.
std::string bottleText(const Bottle& bottle);

/// Sequential reader of bytes; throws YarpError when bytes run out (Malformed "truncated" for
/// buffers; Timeout / Closed for sockets).
class ByteInput {
 public:
  virtual ~ByteInput() = default;
  virtual void readExact(char* out, size_t count) = 0;
  int32_t readInt32();
  int64_t readInt64();
  double readFloat64();
};

/// Reads from a byte buffer held by the caller.
class BufferInput : public ByteInput {
 public:
  BufferInput(std::string_view data, std::string what) : data_(data), what_(std::move(what)) {}
  void readExact(char* out, size_t count) override;
  size_t remaining() const { return data_.size() - used_; }

 private:
  std::string_view data_;
  std::string what_;  // names the data in errors
  size_t used_ = 0;
};

/// Appends little-endian numbers to a byte string.
void appendInt32(std::string& out, int32_t v);
void appendInt64(std::string& out, int64_t v);
void appendFloat64(std::string& out, double v);

/// The Bottle binary encoding (tags, homogeneous lists) in `dialect`.
std::string encodeBottle(const Bottle& bottle, YarpDialect dialect);
/// Decodes one Bottle from `input` (reads exactly its bytes). Malformed for an unknown tag,
/// a negative or oversized count or length, a dict.
Bottle decodeBottle(ByteInput& input, YarpDialect dialect);
/// Decodes a whole buffer; Malformed when bytes are left over or missing. `what` names it in errors.
Bottle decodeBottle(std::string_view data, YarpDialect dialect, const std::string& what);

}  // namespace eiha::devices::yarp
