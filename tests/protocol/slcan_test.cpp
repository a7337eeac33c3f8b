// The SLCAN line codec: byte-exact lines, round trips, every error at a stated input, overflow recovery, the
// line ends other tools use, the adapter commands, and seeded random streams.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/slcan.hpp"
#include "tests/protocol/frame_helpers.hpp"

namespace vertebra::protocol::slcan {

// Lets GoogleTest name the kinds in failure messages.
inline void PrintTo(EventKind kind, std::ostream* os) { *os << to_string(kind); }
inline void PrintTo(CommandKind kind, std::ostream* os) { *os << to_string(kind); }

namespace {

using protocol::testing::make_frame;
using protocol::testing::same_frame;

std::string encoded(const CanFrame& frame) {
  char line[kMaxLineBytes] = {};
  const std::size_t n = encode(frame, line, sizeof line);
  return {line, n};
}

// Every event but kNone that `text` gives a fresh decoder.
std::vector<Event> events_of(std::string_view text) {
  LineDecoder decoder;
  std::vector<Event> out;
  for (char c : text) {
    const Event e = decoder.push(c);
    if (e.kind != EventKind::kNone) out.push_back(e);
  }
  return out;
}

// The one event of a text that holds exactly one line.
Event only_event(std::string_view text) {
  const std::vector<Event> events = events_of(text);
  EXPECT_EQ(events.size(), 1u) << "input \"" << std::string(text) << "\"";
  return events.empty() ? Event{} : events.front();
}

bool same_event(const Event& a, const Event& b) {
  if (a.kind != b.kind || a.extended != b.extended) return false;
  if (a.kind == EventKind::kCommand) {
    return a.command.kind == b.command.kind && a.command.letter == b.command.letter &&
           a.command.argument == b.command.argument;
  }
  return same_frame(a.frame, b.frame);
}

TEST(Slcan, Constants) {
  EXPECT_EQ(kMaxLineBytes, 27u);
  EXPECT_EQ(LineDecoder::kLineCapacity, 26u);
  EXPECT_EQ(line_length(0), 6u);
  EXPECT_EQ(line_length(8), 22u);
  EXPECT_EQ(kMaxStandardLineBytes, 22u);
  EXPECT_STREQ(reply_ok(), "\r");
  EXPECT_STREQ(reply_error(), "\a");
  EXPECT_EQ(kReplyOk, '\r');
  EXPECT_EQ(kReplyError, '\a');
  EXPECT_EQ(kBitrates[0], 10000u);
  EXPECT_EQ(kBitrates[6], 500000u);
  EXPECT_EQ(kBitrates[8], 1000000u);
}

TEST(Slcan, EncodeIsByteExactUpperCase) {
  EXPECT_EQ(encoded(make_frame(0x123, {0xDE, 0xAD})), "t1232DEAD\r");
  EXPECT_EQ(encoded(make_frame(0x000, {})), "t0000\r");
  EXPECT_EQ(encoded(make_frame(0x7FF, {0x01, 0x23, 0x45, 0x67, 0x89, 0xAB, 0xCD, 0xEF})), "t7FF80123456789ABCDEF\r");
  EXPECT_EQ(encoded(make_frame(0x0AB, {0xab, 0x0c})), "t0AB2AB0C\r");
  EXPECT_EQ(encoded(make_frame(0x07E, {0x00})), "t07E100\r");
}

TEST(Slcan, EncodeIgnoresBytesBeyondTheLength) {
  CanFrame frame = make_frame(0x141, {0x11});
  frame.data[1] = 0x22;  // beyond the DLC
  EXPECT_EQ(encoded(frame), "t141111\r");
}

TEST(Slcan, EncodeRefusesMalformedFramesAndShortBuffersWritingNothing) {
  char line[kMaxLineBytes];
  std::memset(line, '#', sizeof line);
  const std::string untouched(sizeof line, '#');
  CanFrame bad_id = make_frame(0x800, {1});
  EXPECT_EQ(encode(bad_id, line, sizeof line), 0u);
  CanFrame bad_length = make_frame(0x100, {});
  bad_length.length = 9;
  EXPECT_EQ(encode(bad_length, line, sizeof line), 0u);
  const CanFrame good = make_frame(0x123, {0xDE, 0xAD});
  EXPECT_EQ(encode(good, line, line_length(2) - 1), 0u);
  EXPECT_EQ(encode(good, line, 0), 0u);
  EXPECT_EQ(encode(good, nullptr, sizeof line), 0u);
  EXPECT_EQ(std::string(line, sizeof line), untouched);
  // Exactly the line's size is enough, and nothing after it is written.
  EXPECT_EQ(encode(good, line, line_length(2)), line_length(2));
  EXPECT_EQ(std::string(line, sizeof line), "t1232DEAD\r" + untouched.substr(10));
}

TEST(Slcan, RoundTripEveryLengthAtTheIdentifierBounds) {
  for (std::uint32_t id : {0x000u, 0x7FFu, 0x123u}) {
    for (std::uint8_t length = 0; length <= kMaxDataLength; ++length) {
      CanFrame frame;
      frame.id = id;
      frame.length = length;
      for (std::uint8_t i = 0; i < length; ++i) frame.data[i] = static_cast<std::uint8_t>(0xF7 - 37 * i);
      const std::string line = encoded(frame);
      ASSERT_EQ(line.size(), line_length(length));
      const Event e = only_event(line);
      ASSERT_EQ(e.kind, EventKind::kFrame) << line;
      EXPECT_TRUE(same_frame(e.frame, frame)) << line;
      EXPECT_TRUE(is_well_formed(e.frame));
      for (std::uint8_t i = length; i < kMaxDataLength; ++i) EXPECT_EQ(e.frame.data[i], 0u);
    }
  }
}

TEST(Slcan, DecodeLineTakesWholeLinesWithoutTerminator) {
  const Event frame = decode_line("t1232DEAD", 9);
  ASSERT_EQ(frame.kind, EventKind::kFrame);
  EXPECT_TRUE(same_frame(frame.frame, make_frame(0x123, {0xDE, 0xAD})));
  EXPECT_EQ(decode_line("", 0).kind, EventKind::kEmptyLine);
  EXPECT_EQ(decode_line("O", 1).kind, EventKind::kCommand);
  // Longer than a LineDecoder holds is no overflow here, only a line of the wrong length.
  const std::string long_line = "t1238" + std::string(40, '0');
  EXPECT_EQ(decode_line(long_line.data(), long_line.size()).kind, EventKind::kWrongLength);
}

TEST(Slcan, LowerCaseHexIsAccepted) {
  const Event e = only_event("t7ff8deadbeefcafebabe\r");
  ASSERT_EQ(e.kind, EventKind::kFrame);
  EXPECT_TRUE(same_frame(e.frame, make_frame(0x7FF, {0xDE, 0xAD, 0xBE, 0xEF, 0xCA, 0xFE, 0xBA, 0xBE})));
  const Event mixed = only_event("t0aB2aBc0\r");
  ASSERT_EQ(mixed.kind, EventKind::kFrame);
  EXPECT_TRUE(same_frame(mixed.frame, make_frame(0x0AB, {0xAB, 0xC0})));
  // And it re-encodes upper case.
  EXPECT_EQ(encoded(e.frame), "t7FF8DEADBEEFCAFEBABE\r");
}

struct BadLine {
  const char* line;  // without terminator
  EventKind error;
};

// Each error at an input that has that one fault (the order of the checks is slcan.hpp's).
constexpr BadLine kBadLines[] = {
    {"t12G2DEAD", EventKind::kBadHexDigit},    // identifier digit
    {"t1232DEAX", EventKind::kBadHexDigit},    // data digit
    {"t1232 EAD", EventKind::kBadHexDigit},    // a space is no digit
    {"T1234567G0", EventKind::kBadHexDigit},   // extended identifier digit
    {"s12G4", EventKind::kBadHexDigit},        // bit timing argument
    {"t1232DEA", EventKind::kWrongLength},     // one data digit short
    {"t1232DEADBE", EventKind::kWrongLength},  // one data byte too many
    {"t1230AA", EventKind::kWrongLength},      // data after DLC 0
    {"t123", EventKind::kWrongLength},         // no DLC
    {"t", EventKind::kWrongLength},
    {"T123456781", EventKind::kWrongLength},  // extended, its data byte missing
    {"r1231AA", EventKind::kWrongLength},     // a remote frame carries no data
    {"t1239", EventKind::kBadDlc},            // DLC above 8
    {"t123A", EventKind::kBadDlc},            // a hex DLC
    {"t123-", EventKind::kBadDlc},
    {"T123456789", EventKind::kBadDlc},
    {"t8000", EventKind::kIdOutOfRange},  // 0x800: an 11-bit bus
    {"tFFF1AA", EventKind::kIdOutOfRange},
    {"r8000", EventKind::kIdOutOfRange},
    {"T200000000", EventKind::kIdOutOfRange},  // above 29 bits
    {"S9", EventKind::kBadArgument},           // no such bit rate
    {"S", EventKind::kBadArgument},
    {"S66", EventKind::kBadArgument},
    {"O1", EventKind::kBadArgument},
    {"C ", EventKind::kBadArgument},
    {"Z2", EventKind::kBadArgument},
    {"s12", EventKind::kBadArgument},  // BTR0 BTR1 are 4 digits
    {"s031C00", EventKind::kBadArgument},
    {"q", EventKind::kUnknownType},
    {"z", EventKind::kUnknownType},
    {"#t1230", EventKind::kUnknownType},
    {" t1230", EventKind::kUnknownType},
    {"e1a", EventKind::kUnknownType},  // the kernel's error line: not an adapter's input
};

TEST(Slcan, EveryErrorAtAStatedInput) {
  for (const BadLine& bad : kBadLines) {
    const Event e = only_event(std::string(bad.line) + "\r");
    EXPECT_EQ(e.kind, bad.error) << "\"" << bad.line << "\": " << to_string(e.kind);
    EXPECT_TRUE(is_error(e.kind));
  }
  // A NUL byte is a character like any other: here it starts a line of no known type.
  EXPECT_EQ(only_event(std::string_view("\0t1230\r", 7)).kind, EventKind::kUnknownType);
}

TEST(Slcan, EveryEventKindIsCountedOnce) {
  LineDecoder decoder;
  std::string stream;
  for (const BadLine& bad : kBadLines) stream += std::string(bad.line) + "\r";
  stream += "t1230\rO\r\r\aT123456780\rr1230\r";
  stream += std::string(30, 'x') + "\r";
  decoder.feed(stream.data(), stream.size(), [](const Event&) {});
  DecoderCounters expected;
  for (const BadLine& bad : kBadLines) {
    switch (bad.error) {
      case EventKind::kBadHexDigit: ++expected.bad_hex_digits; break;
      case EventKind::kWrongLength: ++expected.wrong_lengths; break;
      case EventKind::kBadDlc: ++expected.bad_dlcs; break;
      case EventKind::kIdOutOfRange: ++expected.ids_out_of_range; break;
      case EventKind::kBadArgument: ++expected.bad_arguments; break;
      case EventKind::kUnknownType: ++expected.unknown_types; break;
      default: FAIL() << "not an error kind";
    }
  }
  expected.frames = 1;
  expected.commands = 1;
  expected.empty_lines = 1;
  expected.bells = 1;
  expected.extended_frames = 1;
  expected.remote_frames = 1;
  expected.overflows = 1;
  EXPECT_EQ(decoder.counters(), expected);
}

TEST(Slcan, OverflowIsReportedOnceOnTheFirstByteThatDoesNotFit) {
  LineDecoder decoder;
  for (std::size_t i = 0; i < LineDecoder::kLineCapacity; ++i) {
    ASSERT_EQ(decoder.push('x').kind, EventKind::kNone);
  }
  EXPECT_EQ(decoder.pending(), LineDecoder::kLineCapacity);
  EXPECT_EQ(decoder.push('x').kind, EventKind::kOverflow);  // byte 27
  EXPECT_TRUE(decoder.discarding());
  EXPECT_EQ(decoder.pending(), 0u);
  for (int i = 0; i < 500; ++i) ASSERT_EQ(decoder.push(static_cast<char>('0' + i % 10)).kind, EventKind::kNone);
  EXPECT_EQ(decoder.push('\r').kind, EventKind::kNone);  // the end of the discarded line
  EXPECT_FALSE(decoder.discarding());
  EXPECT_EQ(decoder.counters().overflows, 1u);
  EXPECT_EQ(decoder.counters().unknown_types, 0u);
}

TEST(Slcan, TheLongestLineFitsAndOneMoreByteOverflows) {
  const std::string longest = "T1FFFFFFF80123456789ABCDEF";  // 26 characters: the buffer's capacity
  ASSERT_EQ(longest.size() + 1, kMaxLineBytes);
  const Event e = only_event(longest + "\r");
  ASSERT_EQ(e.kind, EventKind::kExtendedFrame);
  EXPECT_EQ(e.frame.id, 0x1FFFFFFFu);
  EXPECT_EQ(e.frame.length, 8u);
  EXPECT_EQ(e.frame.data[7], 0xEFu);
  const std::vector<Event> events = events_of(longest + "0\r");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, EventKind::kOverflow);
}

TEST(Slcan, AfterAnOverflowTheNextLineDecodes) {
  // A garbage run far longer than the buffer (no terminator in it), then a valid line.
  std::string stream(200, 'G');
  stream += "\rt1232DEAD\r";
  std::vector<Event> events = events_of(stream);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, EventKind::kOverflow);
  ASSERT_EQ(events[1].kind, EventKind::kFrame);
  EXPECT_TRUE(same_frame(events[1].frame, make_frame(0x123, {0xDE, 0xAD})));

  // A run of valid-looking hex digits, ended by BEL: BEL ends the discarded line too.
  stream = "t1238" + std::string(100, 'A') + "\aO\r";
  events = events_of(stream);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, EventKind::kOverflow);
  ASSERT_EQ(events[1].kind, EventKind::kCommand);
  EXPECT_EQ(events[1].command.kind, CommandKind::kOpen);

  // Two overflowing lines in a row: one error each.
  stream = std::string(40, 'x') + "\r" + std::string(27, 'y') + "\rC\r";
  events = events_of(stream);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].kind, EventKind::kOverflow);
  EXPECT_EQ(events[1].kind, EventKind::kOverflow);
  EXPECT_EQ(events[2].kind, EventKind::kCommand);
}

TEST(Slcan, CrLfLineEndsAreTolerated) {
  LineDecoder decoder;
  std::vector<Event> events;
  const std::string stream = "t1230\r\nt1231AA\r\n\r\nO\r\n\n";
  decoder.feed(stream.data(), stream.size(), [&](const Event& e) { events.push_back(e); });
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].kind, EventKind::kFrame);
  EXPECT_EQ(events[1].kind, EventKind::kFrame);
  EXPECT_EQ(events[1].frame.data[0], 0xAAu);
  EXPECT_EQ(events[2].kind, EventKind::kEmptyLine);
  EXPECT_EQ(events[3].kind, EventKind::kCommand);
  EXPECT_EQ(decoder.pending(), 0u);
  // A leading LF too; a LF inside a line is part of it (so an error).
  EXPECT_EQ(only_event("\nt1230\r").kind, EventKind::kFrame);
  EXPECT_TRUE(is_error(only_event("t12\n30\r").kind));
  // A LF alone ends nothing.
  EXPECT_TRUE(events_of("t1230\n").empty());
}

TEST(Slcan, EmptyLinesAndBell) {
  EXPECT_EQ(only_event("\r").kind, EventKind::kEmptyLine);
  EXPECT_EQ(only_event("\a").kind, EventKind::kBell);
  const std::vector<Event> events = events_of("\a\r\a");
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].kind, EventKind::kBell);
  EXPECT_EQ(events[1].kind, EventKind::kEmptyLine);
  EXPECT_EQ(events[2].kind, EventKind::kBell);
  // BEL ends a non-empty line as '\r' does (the kernel's reading too).
  const Event frame = only_event("t1230\a");
  ASSERT_EQ(frame.kind, EventKind::kFrame);
  EXPECT_EQ(frame.frame.id, 0x123u);
  EXPECT_EQ(only_event("t12\a").kind, EventKind::kWrongLength);
}

TEST(Slcan, CommandsOpenCloseBitrate) {
  Event e = only_event("O\r");
  ASSERT_EQ(e.kind, EventKind::kCommand);
  EXPECT_EQ(e.command.kind, CommandKind::kOpen);
  EXPECT_EQ(e.command.letter, 'O');
  e = only_event("C\r");
  ASSERT_EQ(e.kind, EventKind::kCommand);
  EXPECT_EQ(e.command.kind, CommandKind::kClose);
  e = only_event("S6\r");
  ASSERT_EQ(e.kind, EventKind::kCommand);
  EXPECT_EQ(e.command.kind, CommandKind::kBitrate);
  EXPECT_EQ(e.command.argument, 6u);
  EXPECT_EQ(kBitrates[e.command.argument], 500000u);
  for (char n = '0'; n <= '8'; ++n) {
    e = only_event(std::string("S") + n + "\r");
    ASSERT_EQ(e.kind, EventKind::kCommand) << n;
    EXPECT_EQ(e.command.kind, CommandKind::kBitrate);
    EXPECT_EQ(e.command.argument, static_cast<std::uint32_t>(n - '0'));
  }
}

TEST(Slcan, TheOtherCommands) {
  struct Case {
    const char* line;
    CommandKind kind;
    std::uint32_t argument;
  };
  const Case cases[] = {
      {"L", CommandKind::kListenOnly, 0},
      {"s031C", CommandKind::kBitTiming, 0x031C},
      {"sabcd", CommandKind::kBitTiming, 0xABCD},
      {"V", CommandKind::kVersion, 0},
      {"v", CommandKind::kVersion, 0},
      {"N", CommandKind::kSerialNumber, 0},
      {"F", CommandKind::kStatusFlags, 0},
      {"Z0", CommandKind::kTimestamps, 0},
      {"Z1", CommandKind::kTimestamps, 1},
      {"M00000000", CommandKind::kOther, 0},
      {"mFFFFFFFF", CommandKind::kOther, 0},
      {"X1", CommandKind::kOther, 0},
      {"W0", CommandKind::kOther, 0},
      {"A", CommandKind::kOther, 0},
      {"P", CommandKind::kOther, 0},
      {"U1", CommandKind::kOther, 0},
      {"Q0", CommandKind::kOther, 0},
  };
  for (const Case& c : cases) {
    const Event e = only_event(std::string(c.line) + "\r");
    ASSERT_EQ(e.kind, EventKind::kCommand) << c.line;
    EXPECT_EQ(e.command.kind, c.kind) << c.line;
    EXPECT_EQ(e.command.letter, c.line[0]) << c.line;
    EXPECT_EQ(e.command.argument, c.argument) << c.line;
  }
}

TEST(Slcan, WhatTheKernelSendsWhenTheInterfaceGoesUpAndDown) {
  const std::vector<Event> events = events_of("C\rS6\rF\rO\rt07E50100000000\rC\r");
  ASSERT_EQ(events.size(), 6u);
  const CommandKind expected[] = {CommandKind::kClose, CommandKind::kBitrate, CommandKind::kStatusFlags,
                                  CommandKind::kOpen};
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_EQ(events[i].kind, EventKind::kCommand);
    EXPECT_EQ(events[i].command.kind, expected[i]);
  }
  ASSERT_EQ(events[4].kind, EventKind::kFrame);
  EXPECT_TRUE(same_frame(events[4].frame, make_frame(0x07E, {0x01, 0x00, 0x00, 0x00, 0x00})));
  EXPECT_EQ(events[5].command.kind, CommandKind::kClose);
}

TEST(Slcan, ExtendedAndRemoteFramesAreTheirOwnKinds) {
  Event e = only_event("T12ABCDEF2AA55\r");
  ASSERT_EQ(e.kind, EventKind::kExtendedFrame);
  EXPECT_EQ(e.frame.id, 0x12ABCDEFu);
  EXPECT_EQ(e.frame.length, 2u);
  EXPECT_EQ(e.frame.data[0], 0xAAu);
  EXPECT_EQ(e.frame.data[1], 0x55u);
  EXPECT_FALSE(e.extended);
  e = only_event("T000007FF0\r");  // an extended frame even when its identifier would fit in 11 bits
  EXPECT_EQ(e.kind, EventKind::kExtendedFrame);
  e = only_event("r1230\r");
  ASSERT_EQ(e.kind, EventKind::kRemoteFrame);
  EXPECT_FALSE(e.extended);
  EXPECT_EQ(e.frame.id, 0x123u);
  EXPECT_EQ(e.frame.length, 0u);
  e = only_event("r7ff8\r");
  ASSERT_EQ(e.kind, EventKind::kRemoteFrame);
  EXPECT_EQ(e.frame.id, 0x7FFu);
  EXPECT_EQ(e.frame.length, 8u);  // the DLC it asks for; no data
  EXPECT_EQ(e.frame.data[0], 0u);
  e = only_event("R1FFFFFFF4\r");
  ASSERT_EQ(e.kind, EventKind::kRemoteFrame);
  EXPECT_TRUE(e.extended);
  EXPECT_EQ(e.frame.id, 0x1FFFFFFFu);
  EXPECT_EQ(e.frame.length, 4u);
}

TEST(Slcan, ResetForgetsThePartialLine) {
  LineDecoder decoder;
  for (char c : std::string_view("t12")) decoder.push(c);
  EXPECT_EQ(decoder.pending(), 3u);
  decoder.reset();
  EXPECT_EQ(decoder.pending(), 0u);
  std::vector<Event> events;
  decoder.feed("O\r", 2, [&](const Event& e) { events.push_back(e); });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].command.kind, CommandKind::kOpen);
  for (int i = 0; i < 30; ++i) decoder.push('x');
  EXPECT_TRUE(decoder.discarding());
  decoder.reset();
  EXPECT_FALSE(decoder.discarding());
  EXPECT_EQ(decoder.counters().overflows, 1u);  // counters stay
}

TEST(Slcan, EveryKindHasItsOwnName) {
  std::vector<std::string> names;
  for (int k = 0; k <= static_cast<int>(EventKind::kOverflow); ++k) {
    const std::string name = to_string(static_cast<EventKind>(k));
    EXPECT_NE(name, "invalid event");
    for (const std::string& other : names) EXPECT_NE(name, other);
    names.push_back(name);
  }
  for (int k = 0; k <= static_cast<int>(CommandKind::kOther); ++k) {
    EXPECT_STRNE(to_string(static_cast<CommandKind>(k)), "invalid command");
  }
  EXPECT_FALSE(is_error(EventKind::kRemoteFrame));
  EXPECT_TRUE(is_error(EventKind::kBadHexDigit));
  EXPECT_TRUE(is_error(EventKind::kOverflow));
}

constexpr std::uint32_t kSeed = 20240917;

CanFrame random_frame(std::mt19937& rng) {
  CanFrame frame;
  frame.id = std::uniform_int_distribution<std::uint32_t>(0, kMaxStandardId)(rng);
  frame.length = static_cast<std::uint8_t>(std::uniform_int_distribution<int>(0, kMaxDataLength)(rng));
  for (std::uint8_t i = 0; i < frame.length; ++i) {
    frame.data[i] = static_cast<std::uint8_t>(std::uniform_int_distribution<int>(0, 255)(rng));
  }
  return frame;
}

// Random frames, each encoded, some lower-cased, some with CRLF, decode to themselves, in one stream.
TEST(Slcan, SeededRandomFramesRoundTrip) {
  std::mt19937 rng(kSeed);
  LineDecoder decoder;
  std::vector<CanFrame> sent;
  std::vector<CanFrame> heard;
  for (int n = 0; n < 20000; ++n) {
    const CanFrame frame = random_frame(rng);
    sent.push_back(frame);
    std::string line = encoded(frame);
    ASSERT_EQ(line.size(), line_length(frame.length));
    if (rng() % 4 == 0) {
      for (std::size_t i = 1; i < line.size(); ++i) {
        if (line[i] >= 'A' && line[i] <= 'F') line[i] = static_cast<char>(line[i] - 'A' + 'a');
      }
    }
    if (rng() % 4 == 0) line += '\n';
    for (char c : line) {
      const Event e = decoder.push(c);
      ASSERT_LE(decoder.pending(), LineDecoder::kLineCapacity);
      if (e.kind == EventKind::kNone) continue;
      ASSERT_EQ(e.kind, EventKind::kFrame) << line;
      heard.push_back(e.frame);
    }
  }
  ASSERT_EQ(heard.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) ASSERT_TRUE(same_frame(heard[i], sent[i])) << i;
  EXPECT_EQ(decoder.counters().frames, sent.size());
  EXPECT_EQ(decoder.counters().wrong_lengths + decoder.counters().bad_hex_digits + decoder.counters().overflows, 0u);
}

// A mixed stream: encoded frames, commands, replies, noise, over-long runs, in random order.
std::string random_stream(std::mt19937& rng, int pieces) {
  static const char* const kLines[] = {"O\r",     "C\r",          "S6\r", "\r",      "\a",  "\n",
                                       "r1230\r", "T12ABCDEF0\r", "S9\r", "t12G0\r", "x\r", "V\r"};
  std::string out;
  for (int p = 0; p < pieces; ++p) {
    switch (rng() % 4) {
      case 0: out += encoded(random_frame(rng)); break;
      case 1: out += kLines[rng() % (sizeof kLines / sizeof kLines[0])]; break;
      case 2: {
        const std::size_t n = rng() % 60;  // noise, sometimes longer than the buffer
        for (std::size_t i = 0; i < n; ++i) out += static_cast<char>(rng() % 256);
        break;
      }
      default: {
        std::string line = encoded(random_frame(rng));  // a frame with one byte changed
        line[rng() % line.size()] = static_cast<char>(rng() % 256);
        out += line;
        break;
      }
    }
  }
  return out;
}

TEST(Slcan, ByteByByteEqualsAllAtOnceEqualsRandomChunks) {
  std::mt19937 rng(kSeed + 1);
  const std::string stream = random_stream(rng, 4000);

  LineDecoder one;
  std::vector<Event> by_byte;
  for (char c : stream) {
    const Event e = one.push(c);
    ASSERT_LE(one.pending(), LineDecoder::kLineCapacity);
    if (e.kind != EventKind::kNone) by_byte.push_back(e);
  }

  LineDecoder all;
  std::vector<Event> at_once;
  all.feed(stream.data(), stream.size(), [&](const Event& e) { at_once.push_back(e); });

  LineDecoder chunked;
  std::vector<Event> in_chunks;
  for (std::size_t at = 0; at < stream.size();) {
    const std::size_t n = std::min<std::size_t>(rng() % 40, stream.size() - at);
    chunked.feed(stream.data() + at, n, [&](const Event& e) { in_chunks.push_back(e); });
    at += n;
  }

  ASSERT_EQ(by_byte.size(), at_once.size());
  ASSERT_EQ(by_byte.size(), in_chunks.size());
  for (std::size_t i = 0; i < by_byte.size(); ++i) {
    ASSERT_TRUE(same_event(by_byte[i], at_once[i])) << i;
    ASSERT_TRUE(same_event(by_byte[i], in_chunks[i])) << i;
  }
  EXPECT_EQ(one.counters(), all.counters());
  EXPECT_EQ(one.counters(), chunked.counters());
  // The stream exercised more than frames.
  EXPECT_GT(one.counters().frames, 0u);
  EXPECT_GT(one.counters().commands, 0u);
  EXPECT_GT(one.counters().overflows, 0u);
  EXPECT_GT(one.counters().bad_hex_digits + one.counters().wrong_lengths + one.counters().unknown_types, 0u);
}

// On random streams every frame the decoder gives is well-formed and re-encodes to a line that decodes to it,
// and the counters add up to the events.
TEST(Slcan, SeededRandomStreamsGiveOnlyWellFormedFrames) {
  std::mt19937 rng(kSeed + 2);
  for (int round = 0; round < 50; ++round) {
    const std::string stream = random_stream(rng, 200);
    LineDecoder decoder;
    std::uint32_t events = 0;
    for (char c : stream) {
      const Event e = decoder.push(c);
      ASSERT_LE(decoder.pending(), LineDecoder::kLineCapacity);
      if (e.kind == EventKind::kNone) continue;
      ++events;
      if (e.kind != EventKind::kFrame) continue;
      ASSERT_TRUE(is_well_formed(e.frame));
      const std::string line = encoded(e.frame);
      ASSERT_EQ(line.size(), line_length(e.frame.length));
      const Event again = decode_line(line.data(), line.size() - 1);
      ASSERT_EQ(again.kind, EventKind::kFrame);
      ASSERT_TRUE(same_frame(again.frame, e.frame));
    }
    const DecoderCounters& c = decoder.counters();
    EXPECT_EQ(c.frames + c.commands + c.empty_lines + c.bells + c.extended_frames + c.remote_frames + c.bad_hex_digits +
                  c.wrong_lengths + c.bad_dlcs + c.ids_out_of_range + c.bad_arguments + c.unknown_types + c.overflows,
              events);
  }
}

}  // namespace
}  // namespace vertebra::protocol::slcan
