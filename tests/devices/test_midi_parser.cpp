// MIDI byte-stream parsing of e-drum hits.

#include <gtest/gtest.h>

#include "devices/midi_parser.h"

using eiha::devices::MidiNoteOn;
using eiha::devices::MidiParser;

namespace {
std::vector<MidiNoteOn> parse(MidiParser& parser, std::vector<uint8_t> bytes) {
  return parser.feed(bytes.data(), bytes.size());
}
}  // namespace

TEST(MidiParser, NoteOnOnChannel10IsAHit) {
  MidiParser parser;
  // 0x99 = note-on channel 10 (index 9), note 38 (snare), velocity 100.
  const auto notes = parse(parser, {0x99, 38, 100});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].channel, 9);
  EXPECT_EQ(notes[0].note, 38);
  EXPECT_EQ(notes[0].velocity, 100);
}

TEST(MidiParser, VelocityZeroAndNoteOffAreNotHits) {
  MidiParser parser;
  EXPECT_TRUE(parse(parser, {0x99, 38, 0}).empty());   // note-on velocity 0 = note-off
  EXPECT_TRUE(parse(parser, {0x89, 38, 64}).empty());  // note-off
  EXPECT_TRUE(parse(parser, {0xB9, 4, 90}).empty());   // control change (hi-hat pedal)
  EXPECT_TRUE(parse(parser, {0xA9, 38, 30}).empty());  // aftertouch (cymbal choke)
}

TEST(MidiParser, RunningStatusRealTimeBytesAndSplitMessages) {
  MidiParser parser;
  // Note-on, then two more under running status, with a clock byte (0xF8) and
  // active sensing (0xFE) in the middle of a message, and a velocity-0 release.
  const auto notes = parse(parser, {0x99, 36, 120, 38, 0xF8, 64, 36, 0, 45, 0xFE, 10});
  ASSERT_EQ(notes.size(), 3u);
  EXPECT_EQ(notes[0].note, 36);
  EXPECT_EQ(notes[1].note, 38);
  EXPECT_EQ(notes[1].velocity, 64);
  EXPECT_EQ(notes[2].note, 45);
  EXPECT_EQ(notes[2].velocity, 10);
  // A message split across two feeds.
  EXPECT_TRUE(parse(parser, {0x99, 48}).empty());
  const auto rest = parse(parser, {77});
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].note, 48);
  EXPECT_EQ(rest[0].velocity, 77);
}

TEST(MidiParser, SysexAndSystemCommonAreSkipped) {
  MidiParser parser;
  // SysEx with data bytes that would look like a note, then a song position
  // (F2 + 2 bytes, cancels running status), then data without status (stray).
  const auto notes = parse(parser, {0x99, 36, 100, 0xF0, 0x43, 38, 100, 0xF7, 38, 90, 0xF2, 1, 2, 40, 50});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].note, 36);
  EXPECT_EQ(parser.strayBytes(), 4u);  // 38, 90 after sysex end; 40, 50 after song position
  // A program change takes one data byte and sets running status.
  EXPECT_TRUE(parse(parser, {0xC9, 5, 6}).empty());
  const auto after = parse(parser, {0x90, 60, 1});
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0].channel, 0);
}
