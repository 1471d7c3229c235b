// Bottle and tcp-carrier message encoding against byte sequences worked out by hand from
// the protocol description (shared/reference/YARP.md §3-4): little-endian int32 / float64,
// tags int32 1, vocab 9, string 4, list 256 (+T when homogeneous), float64 10 (3.x) / 20 (4.x).

#include <gtest/gtest.h>

#include "devices/yarp/yarp_bottle.h"
#include "devices/yarp/yarp_connection.h"

using namespace eiha::devices::yarp;

namespace {

std::string bytes(std::initializer_list<int> values) {
  std::string out;
  for (int v : values) out += static_cast<char>(v);
  return out;
}

// Example A of the reference: [set] [pos] 3 20.0 in 3.x, 44 bytes.
const std::string kSetPos3 = bytes({
    0x00, 0x01, 0x00, 0x00, 0x04, 0x00, 0x00, 0x00,  // code 256 (mixed tags), 4 items
    0x09, 0x00, 0x00, 0x00, 0x73, 0x65, 0x74, 0x00,  // tag 9 vocab, 's' 'e' 't' packed LE
    0x09, 0x00, 0x00, 0x00, 0x70, 0x6F, 0x73, 0x00,  // tag 9 vocab, 'p' 'o' 's'
    0x01, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00,  // tag 1 int32, 3
    0x0A, 0x00, 0x00, 0x00,                          // tag 10 float64 (3.x)
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x34, 0x40,  // 20.0 = 0x4034000000000000
});

Bottle setPos3() {
  return {BottleValue::makeVocab("set"), BottleValue::makeVocab("pos"), BottleValue::int32(3),
          BottleValue::float64(20.0)};
}

}  // namespace

TEST(YarpBottle, VocabPacksUpToFourCharactersLittleEndian) {
  EXPECT_EQ(vocab("pos"), 0x00736F70u);  // 'p' = 0x70 in the low byte
  EXPECT_EQ(vocab("encs"), 0x73636E65u);
  EXPECT_EQ(vocabText(0x00736F70u), "pos");
}

TEST(YarpBottle, EncodesSetPosLikeTheReferenceExampleIn3x) {
  EXPECT_EQ(encodeBottle(setPos3(), YarpDialect::V3), kSetPos3);
  EXPECT_EQ(kSetPos3.size(), 44u);
}

TEST(YarpBottle, The4xDialectTagsFloat64With20) {
  std::string expected = kSetPos3;
  expected[32] = 0x14;  // the float's tag: 20 instead of 10
  EXPECT_EQ(encodeBottle(setPos3(), YarpDialect::V4), expected);
}

TEST(YarpBottle, AHomogeneousListCarriesOneCodeAndUntaggedItems) {
  // [ok]: code 256 + 9, 1 item, 'o' 'k' 00 00.
  const std::string ok = bytes({0x09, 0x01, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x6F, 0x6B, 0x00, 0x00});
  EXPECT_EQ(encodeBottle({BottleValue::makeVocab("ok")}, YarpDialect::V3), ok);
  const Bottle decoded = decodeBottle(ok, YarpDialect::V3, "[ok]");
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_TRUE(decoded[0].isVocab("ok"));
}

TEST(YarpBottle, StringsCarryTheirLengthAndNoNul) {
  // ("getAxesRPC"): code 256 + 4, 1 item, length 10, the characters.
  const std::string expected =
      bytes({0x04, 0x01, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x0A, 0x00, 0x00, 0x00}) + "getAxesRPC";
  EXPECT_EQ(encodeBottle({BottleValue::string("getAxesRPC")}, YarpDialect::V4), expected);
  // positionMoveOneRPC 2 -5.5 (4.x): mixed, each item tagged.
  const std::string move = bytes({0x00, 0x01, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00,     // list of 3
                                  0x04, 0x00, 0x00, 0x00, 0x12, 0x00, 0x00, 0x00}) +  // string, 18 characters
                           "positionMoveOneRPC" +
                           bytes({0x01, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00,    // int32 2
                                  0x14, 0x00, 0x00, 0x00,                            // float64 (4.x tag 20)
                                  0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x16, 0xC0});  // -5.5 = 0xC016000000000000
  EXPECT_EQ(encodeBottle({BottleValue::string("positionMoveOneRPC"), BottleValue::int32(2), BottleValue::float64(-5.5)},
                         YarpDialect::V4),
            move);
}

TEST(YarpBottle, ANestedHomogeneousListIsItsOwnTag) {
  // [set] [poss] (1.0 2.0): the nested list's tag is its code 256 + 10.
  const std::string expected = bytes({
      0x00, 0x01, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00,  // list of 3, mixed
      0x09, 0x00, 0x00, 0x00, 0x73, 0x65, 0x74, 0x00,  // [set]
      0x09, 0x00, 0x00, 0x00, 0x70, 0x6F, 0x73, 0x73,  // [poss]
      0x0A, 0x01, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00,  // float64 list (3.x), 2 items
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F,  // 1.0
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40,  // 2.0
  });
  const Bottle poss = {BottleValue::makeVocab("set"), BottleValue::makeVocab("poss"),
                       BottleValue::makeList({BottleValue::float64(1.0), BottleValue::float64(2.0)})};
  EXPECT_EQ(encodeBottle(poss, YarpDialect::V3), expected);
  const Bottle back = decodeBottle(expected, YarpDialect::V3, "poss");
  ASSERT_EQ(back.size(), 3u);
  ASSERT_EQ(back[2].type, BottleValue::Type::List);
  EXPECT_EQ(back[2].list[1].real, 2.0);
}

TEST(YarpBottle, DecodesTheEncodersReplyOfExampleB) {
  // [is] [encs] (0 1.5 -2 10 90 -0.25) [tsta] 42 1024.0 [ok], 3.x.
  const std::string reply = bytes({
      0x00, 0x01, 0x00, 0x00, 0x07, 0x00, 0x00, 0x00,  // list of 7, mixed
      0x09, 0x00, 0x00, 0x00, 0x69, 0x73, 0x00, 0x00,  // [is]
      0x09, 0x00, 0x00, 0x00, 0x65, 0x6E, 0x63, 0x73,  // [encs]
      0x0A, 0x01, 0x00, 0x00, 0x06, 0x00, 0x00, 0x00,  // Vector: float64 list of 6
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // 0.0
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF8, 0x3F,  // 1.5 = 0x3FF8...
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xC0,  // -2.0 = 0xC000...
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x24, 0x40,  // 10.0 = 0x4024...
      0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x56, 0x40,  // 90.0 = 0x40568...
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xD0, 0xBF,  // -0.25 = 0xBFD0...
      0x09, 0x00, 0x00, 0x00, 0x74, 0x73, 0x74, 0x61,  // [tsta]
      0x01, 0x00, 0x00, 0x00, 0x2A, 0x00, 0x00, 0x00,  // seq 42
      0x0A, 0x00, 0x00, 0x00,                          // float64
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x90, 0x40,  // 1024.0 = 2^10: exponent 0x409
      0x09, 0x00, 0x00, 0x00, 0x6F, 0x6B, 0x00, 0x00,  // [ok]
  });
  const Bottle b = decodeBottle(reply, YarpDialect::V3, "encs reply");
  ASSERT_EQ(b.size(), 7u);
  EXPECT_TRUE(b[0].isVocab("is"));
  EXPECT_TRUE(b[1].isVocab("encs"));
  ASSERT_EQ(b[2].list.size(), 6u);
  const double expected[6] = {0.0, 1.5, -2.0, 10.0, 90.0, -0.25};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(b[2].list[static_cast<size_t>(i)].real, expected[i]) << i;
  EXPECT_EQ(b[4].integer, 42);
  EXPECT_EQ(b[5].real, 1024.0);
  EXPECT_TRUE(b[6].isVocab("ok"));
}

TEST(YarpBottle, TruncatedBytesAreMalformedAndSaySo) {
  try {
    decodeBottle(std::string_view(kSetPos3).substr(0, 43), YarpDialect::V3, "reply from /icub/head/rpc:i");
    FAIL() << "no error";
  } catch (const YarpError& error) {
    EXPECT_EQ(error.kind(), YarpError::Kind::Malformed);
    EXPECT_NE(std::string(error.what()).find("truncated"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("/icub/head/rpc:i"), std::string::npos) << error.what();
  }
}

TEST(YarpBottle, AnUnknownTagOrADictIsMalformed) {
  const std::string unknown =
      bytes({0x00, 0x01, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x63, 0x00, 0x00, 0x00, 0, 0, 0, 0});
  EXPECT_THROW(decodeBottle(unknown, YarpDialect::V3, "x"), YarpError);
  const std::string notList = bytes({0x07, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00});
  EXPECT_THROW(decodeBottle(notList, YarpDialect::V3, "x"), YarpError);
}

TEST(YarpBottle, A3xReplyReadAs4xDoesNotDecodeToWrongNumbers) {
  // In 4.x tag 10 is float32 (4 bytes): the last 4 bytes of the float64 are left over.
  EXPECT_THROW(decodeBottle(kSetPos3, YarpDialect::V4, "reply"), YarpError);
}

TEST(YarpMessage, FramesADataCommandLikeTheReference) {
  const std::string expected =
      bytes({
          0x59, 0x41, 0x0A, 0x00, 0x00, 0x00, 0x52, 0x50,  // 'Y' 'A', int32 10 (index length), 'R' 'P'
          0x02, 0x01,                                      // 2 blocks, 1 reply length
          0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,  // 8 x FF
          0x08, 0x00, 0x00, 0x00,                          // block 1: the 8-byte port command
          0x2C, 0x00, 0x00, 0x00,                          // block 2: the 44-byte Bottle
          0x00, 0x00, 0x00, 0x00,                          // reply length 0
          0x00, 0x00, 0x00, 0x00, 0x7E, 0x64, 0x00, 0x01,  // port command '~' 'd': data, reply wanted
      }) +
      kSetPos3;
  EXPECT_EQ(yarpMessage(portCommand('d'), encodeBottle(setPos3(), YarpDialect::V3)), expected);
}

TEST(YarpMessage, TheHandshakeMagicAndTheAck) {
  EXPECT_EQ(tcpCarrierMagic(), bytes({0x59, 0x41, 0xE4, 0x1E, 0x00, 0x00, 0x52, 0x50}));
  EXPECT_EQ(yarpAck(), bytes({0x59, 0x41, 0x00, 0x00, 0x00, 0x00, 0x52, 0x50}));
}

TEST(YarpMessage, ParsesAStreamEnvelope) {
  // "D 3507 1797435785.12926" is 23 characters: the block starts 18 00 00 00 7E 00 00 01 (24 = strlen + 1).
  const std::string body = bytes({0x18, 0x00, 0x00, 0x00, 0x7E, 0x00, 0x00, 0x01}) + "D 3507 1797435785.12926" + '\0' +
                           bytes({0x0A, 0x01, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0, 0, 0, 0, 0, 0, 0xF0, 0x3F});
  EXPECT_EQ(portTextCommand("D 3507 1797435785.12926").substr(0, 8), body.substr(0, 8));
  const YarpMessage m = parseMessageBody(body, "state:o");
  EXPECT_EQ(m.command, '\0');
  ASSERT_TRUE(m.seq.has_value());
  EXPECT_EQ(*m.seq, 3507);
  EXPECT_NEAR(*m.time_s, 1797435785.12926, 1e-5);
  const Bottle v = decodeBottle(m.payload, YarpDialect::V3, "state:o");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].real, 1.0);
}

TEST(YarpMessage, ABodyWithoutAPortCommandIsMalformed) {
  EXPECT_THROW(parseMessageBody(bytes({1, 2, 3, 4, 5, 6, 7, 8}), "x"), YarpError);
  EXPECT_THROW(parseMessageBody(bytes({0x40, 0, 0, 0, 0x7E, 0, 0, 1, 'D'}), "x"),
               YarpError);  // text longer than the body
}
