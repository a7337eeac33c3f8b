// The SLCAN line decoder on arbitrary bytes, as a UART would deliver them. Checked for every byte: the decoder
// never holds more than its buffer; it reports an event only at a terminator ('\r', '\a') or at the one byte that
// overflows a line, and nothing while it discards the rest of that line; the event it reports at a terminator is
// decode_line() of the bytes since the previous line end (less a '\n' between lines). Every frame it gives is
// well-formed and re-encodes to a line that a fresh decoder decodes to the same frame; extended and remote frames
// and commands have their fields in range; the counters add up to the events; and the whole input fed at once
// (feed()) gives the same events as byte by byte.
// Input: the bytes of the stream, as they are.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "protocol/slcan.hpp"

namespace {

using namespace vertebra::protocol;
using namespace vertebra::protocol::slcan;

void check(bool ok) {
  if (!ok) std::abort();
}

bool same_frame(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.length != b.length) return false;
  for (std::uint8_t i = 0; i < kMaxDataLength; ++i) {
    if (a.data[i] != b.data[i]) return false;
  }
  return true;
}

bool same_event(const Event& a, const Event& b) {
  if (a.kind != b.kind || a.extended != b.extended || !same_frame(a.frame, b.frame)) return false;
  return a.command.kind == b.command.kind && a.command.letter == b.command.letter &&
         a.command.argument == b.command.argument;
}

bool zero_beyond(const CanFrame& frame, std::uint8_t from) {
  for (std::uint8_t i = from; i < kMaxDataLength; ++i) {
    if (frame.data[i] != 0) return false;
  }
  return true;
}

void check_event(const Event& e) {
  switch (e.kind) {
    case EventKind::kFrame: {
      check(is_well_formed(e.frame) && !e.extended && zero_beyond(e.frame, e.frame.length));
      char line[kMaxLineBytes];
      const std::size_t n = encode(e.frame, line, sizeof line);
      check(n == line_length(e.frame.length) && line[0] == 't' && line[n - 1] == '\r');
      LineDecoder fresh;
      for (std::size_t i = 0; i + 1 < n; ++i) check(fresh.push(line[i]).kind == EventKind::kNone);
      const Event again = fresh.push(line[n - 1]);
      check(again.kind == EventKind::kFrame && same_frame(again.frame, e.frame));
      check(fresh.counters().frames == 1 && fresh.pending() == 0);
      // Upper-case hex only, as the kernel writes it.
      for (std::size_t i = 1; i + 1 < n; ++i) check(line[i] < 'a' || line[i] > 'f');
      break;
    }
    case EventKind::kExtendedFrame:
      check(e.frame.id <= 0x1FFFFFFFu && e.frame.length <= kMaxDataLength && !e.extended &&
            zero_beyond(e.frame, e.frame.length));
      break;
    case EventKind::kRemoteFrame:
      check(e.frame.id <= (e.extended ? 0x1FFFFFFFu : kMaxStandardId) && e.frame.length <= kMaxDataLength &&
            zero_beyond(e.frame, 0));
      break;
    case EventKind::kCommand:
      switch (e.command.kind) {
        case CommandKind::kBitrate: check(e.command.argument < kBitrates.size()); break;
        case CommandKind::kTimestamps: check(e.command.argument <= 1); break;
        case CommandKind::kBitTiming: check(e.command.argument <= 0xFFFFu); break;
        case CommandKind::kOpen:
        case CommandKind::kListenOnly:
        case CommandKind::kClose:
        case CommandKind::kVersion:
        case CommandKind::kSerialNumber:
        case CommandKind::kStatusFlags:
        case CommandKind::kOther: check(e.command.argument == 0); break;
      }
      break;
    case EventKind::kNone:
    case EventKind::kEmptyLine:
    case EventKind::kBell:
    case EventKind::kBadHexDigit:
    case EventKind::kWrongLength:
    case EventKind::kBadDlc:
    case EventKind::kIdOutOfRange:
    case EventKind::kBadArgument:
    case EventKind::kUnknownType:
    case EventKind::kOverflow: break;
  }
}

std::uint64_t counted(const DecoderCounters& c) {
  return std::uint64_t{c.frames} + c.commands + c.empty_lines + c.bells + c.extended_frames + c.remote_frames +
         c.bad_hex_digits + c.wrong_lengths + c.bad_dlcs + c.ids_out_of_range + c.bad_arguments + c.unknown_types +
         c.overflows;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto* text = reinterpret_cast<const char*>(data);
  LineDecoder decoder;
  std::string line;  // the model: the current line's bytes, as decode_line() is to see them
  bool discarding = false;
  std::uint64_t events = 0;
  std::uint64_t digest = 0;  // of the events, compared with feed()'s below
  const auto mix = [&digest](const Event& e) {
    digest = digest * 1000003u + static_cast<std::uint64_t>(e.kind);
    digest = digest * 1000003u + e.frame.id + (std::uint64_t{e.frame.length} << 32) + (e.extended ? 1u : 0u);
    for (std::uint8_t b : e.frame.data) digest = digest * 31u + b;
    digest = digest * 1000003u + static_cast<std::uint64_t>(e.command.kind) +
             (static_cast<std::uint64_t>(static_cast<unsigned char>(e.command.letter)) << 8) +
             (std::uint64_t{e.command.argument} << 16);
  };

  for (std::size_t i = 0; i < size; ++i) {
    const char c = text[i];
    const Event e = decoder.push(c);
    check(decoder.pending() <= LineDecoder::kLineCapacity);
    if (c == kReplyOk || c == kReplyError) {
      if (discarding) {
        check(e.kind == EventKind::kNone);
      } else {
        const Event expected =
            line.empty() && c == kReplyError ? Event{EventKind::kBell} : decode_line(line.data(), line.size());
        check(expected.kind != EventKind::kNone && same_event(e, expected));
      }
      line.clear();
      discarding = false;
    } else if (discarding || (c == '\n' && line.empty())) {
      check(e.kind == EventKind::kNone);
    } else if (line.size() == LineDecoder::kLineCapacity) {
      check(e.kind == EventKind::kOverflow);
      line.clear();
      discarding = true;
    } else {
      line += c;
      check(e.kind == EventKind::kNone);
    }
    check(decoder.pending() == line.size() && decoder.discarding() == discarding);
    if (e.kind == EventKind::kNone) continue;
    ++events;
    mix(e);
    check_event(e);
  }
  check(counted(decoder.counters()) == events);

  // All at once: the same events, the same counters.
  LineDecoder all;
  const std::uint64_t by_byte = digest;
  digest = 0;
  std::uint64_t all_events = 0;
  all.feed(text, size, [&](const Event& e) {
    ++all_events;
    mix(e);
  });
  check(all_events == events && digest == by_byte && all.counters() == decoder.counters());
  return 0;
}
