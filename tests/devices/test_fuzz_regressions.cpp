// Inputs the fuzz targets (fuzz/, docs/reliability.md) found crashing or
// exhausting the device parsers, kept in tests/data/fuzz/, each through the
// same calls as its target: refused with a reason, no crash.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "devices/pupil_messages.h"

using namespace eiha::devices;

namespace {

std::string fuzzInput(const std::string& name) {
  std::ifstream file(std::string(EIHA_TEST_DATA_DIR) + "/fuzz/" + name, std::ios::binary);
  EXPECT_TRUE(file.good()) << name;
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

/// The frames of a fuzz_pupil_messages input (split at "\0MSGPART\0").
std::vector<std::string> pupilParts(const std::string& input) {
  const std::string separator("\0MSGPART\0", 9);
  std::vector<std::string> parts;
  size_t at = 0;
  for (size_t next; (next = input.find(separator, at)) != std::string::npos; at = next + separator.size())
    parts.push_back(input.substr(at, next - at));
  parts.push_back(input.substr(at));
  return parts;
}

}  // namespace

// A scene frame header whose map holds an array32 header claiming 1,758,265,346
// elements in a 78-byte payload: msgpack allocated the count up front (24 bytes
// each, 39 GiB) before finding the bytes missing. It must be refused by the
// element limit, not by running out of memory.
TEST(FuzzRegressions, PupilHeaderClaimingAHugeArrayIsRefusedWithoutAllocatingIt) {
  const auto parts = pupilParts(fuzzInput("pupil_messages-frame-header-array-of-1758265346"));
  ASSERT_EQ(parts.size(), 2u);
  ASSERT_EQ(parts[0], "frame.world");
  const auto header = decodeSceneFrameDatum(parts[1].data(), parts[1].size());
  EXPECT_FALSE(header.value);
  EXPECT_EQ(header.error, PupilMessageError::Truncated);
  EXPECT_EQ(header.reason, "msgpack: array size overflow");
}

// The same claim in a gaze datum, built by hand: {"norm_pos": array32 of 2^28}.
TEST(FuzzRegressions, GazeDatumClaimingAHugeArrayIsRefused) {
  std::string payload = "\x81\xa8norm_pos";
  payload += std::string("\xdd\x10\x00\x00\x00", 5);
  const auto gaze = decodeGazeDatum("gaze.3d.01.", payload.data(), payload.size());
  EXPECT_FALSE(gaze.value);
  EXPECT_EQ(gaze.reason, "msgpack: array size overflow");
}

// A well-formed datum still decodes under the limit (an array of exactly as many
// elements as it has bytes left is the largest a payload can hold).
TEST(FuzzRegressions, PayloadLimitKeepsWellFormedMessages) {
  const GazeDatum sent{"gaze.3d.01.", 0.5, 0.25, 0.9, 42.0};
  const std::string bytes = encodeGazeDatum(sent);
  const auto gaze = decodeGazeDatum(sent.topic, bytes.data(), bytes.size());
  ASSERT_TRUE(gaze.value) << gaze.reason;
  EXPECT_DOUBLE_EQ(gaze.value->confidence, 0.9);
}
