// SLCAN line encoding and decoding (slcan.hpp).
#include "protocol/slcan.hpp"

namespace vertebra::protocol::slcan {

namespace {

constexpr char kHexDigits[] = "0123456789ABCDEF";
constexpr std::uint32_t kMaxExtendedId = 0x1FFFFFFFu;
constexpr std::size_t kStandardIdDigits = 3;
constexpr std::size_t kExtendedIdDigits = 8;

constexpr char hex_digit(std::uint32_t nibble) { return kHexDigits[nibble & 0xFu]; }

// The value of a hex digit of either case, or -1.
constexpr int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

constexpr Event event_of(EventKind kind) {
  Event event;
  event.kind = kind;
  return event;
}

// Reads `digits` hex digits at `text` into `out`; false on a character that is not one.
constexpr bool read_hex(const char* text, std::size_t digits, std::uint32_t& out) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < digits; ++i) {
    const int v = hex_value(text[i]);
    if (v < 0) return false;
    value = (value << 4) | static_cast<std::uint32_t>(v);
  }
  out = value;
  return true;
}

// A 't', 'T', 'r' or 'R' line (slcan.hpp gives the order of the checks).
Event decode_frame(const char* line, std::size_t size, bool extended, bool remote) {
  const std::size_t id_digits = extended ? kExtendedIdDigits : kStandardIdDigits;
  const std::size_t header = 1 + id_digits + 1;  // type, identifier, DLC
  if (size < header) return event_of(EventKind::kWrongLength);
  const char dlc = line[header - 1];
  if (dlc < '0' || dlc > static_cast<char>('0' + kMaxDataLength)) return event_of(EventKind::kBadDlc);
  const auto length = static_cast<std::uint8_t>(dlc - '0');
  if (size != (remote ? header : header + 2 * std::size_t{length})) return event_of(EventKind::kWrongLength);
  std::uint32_t id = 0;
  if (!read_hex(line + 1, id_digits, id)) return event_of(EventKind::kBadHexDigit);
  Event event;
  if (!remote) {
    for (std::uint8_t i = 0; i < length; ++i) {
      std::uint32_t byte = 0;
      if (!read_hex(line + header + 2 * std::size_t{i}, 2, byte)) return event_of(EventKind::kBadHexDigit);
      event.frame.data[i] = static_cast<std::uint8_t>(byte);
    }
  }
  if (id > (extended ? kMaxExtendedId : kMaxStandardId)) return event_of(EventKind::kIdOutOfRange);
  event.frame.id = id;
  event.frame.length = length;
  event.extended = remote && extended;
  event.kind = remote ? EventKind::kRemoteFrame : (extended ? EventKind::kExtendedFrame : EventKind::kFrame);
  return event;
}

constexpr Event command_event(CommandKind kind, char letter, std::uint32_t argument = 0) {
  Event event;
  event.kind = EventKind::kCommand;
  event.command.kind = kind;
  event.command.letter = letter;
  event.command.argument = argument;
  return event;
}

// A command of one letter and no argument.
constexpr Event bare_command(CommandKind kind, char letter, std::size_t size) {
  return size == 1 ? command_event(kind, letter) : event_of(EventKind::kBadArgument);
}

// A command of one letter and one decimal digit 0..max.
constexpr Event digit_command(CommandKind kind, const char* line, std::size_t size, char max) {
  if (size != 2 || line[1] < '0' || line[1] > max) return event_of(EventKind::kBadArgument);
  return command_event(kind, line[0], static_cast<std::uint32_t>(line[1] - '0'));
}

}  // namespace

std::size_t encode(const CanFrame& frame, char* out, std::size_t capacity) {
  if (!is_well_formed(frame) || out == nullptr) return 0;
  const std::size_t size = line_length(frame.length);
  if (capacity < size) return 0;
  out[0] = 't';
  out[1] = hex_digit(frame.id >> 8);
  out[2] = hex_digit(frame.id >> 4);
  out[3] = hex_digit(frame.id);
  out[4] = static_cast<char>('0' + frame.length);
  for (std::uint8_t i = 0; i < frame.length; ++i) {
    out[5 + 2 * std::size_t{i}] = hex_digit(std::uint32_t{frame.data[i]} >> 4);
    out[6 + 2 * std::size_t{i}] = hex_digit(frame.data[i]);
  }
  out[size - 1] = '\r';
  return size;
}

Event decode_line(const char* line, std::size_t size) {
  if (size == 0) return event_of(EventKind::kEmptyLine);
  const char type = line[0];
  switch (type) {
    case 't': return decode_frame(line, size, false, false);
    case 'T': return decode_frame(line, size, true, false);
    case 'r': return decode_frame(line, size, false, true);
    case 'R': return decode_frame(line, size, true, true);
    case 'O': return bare_command(CommandKind::kOpen, type, size);
    case 'L': return bare_command(CommandKind::kListenOnly, type, size);
    case 'C': return bare_command(CommandKind::kClose, type, size);
    case 'V':
    case 'v': return bare_command(CommandKind::kVersion, type, size);
    case 'N': return bare_command(CommandKind::kSerialNumber, type, size);
    case 'F': return bare_command(CommandKind::kStatusFlags, type, size);
    case 'S': return digit_command(CommandKind::kBitrate, line, size, static_cast<char>('0' + kBitrates.size() - 1));
    case 'Z': return digit_command(CommandKind::kTimestamps, line, size, '1');
    case 's': {
      constexpr std::size_t kBtrDigits = 4;
      if (size != 1 + kBtrDigits) return event_of(EventKind::kBadArgument);
      std::uint32_t btr = 0;
      if (!read_hex(line + 1, kBtrDigits, btr)) return event_of(EventKind::kBadHexDigit);
      return command_event(CommandKind::kBitTiming, type, btr);
    }
    case 'A':
    case 'P':
    case 'X':
    case 'W':
    case 'M':
    case 'm':
    case 'U':
    case 'Q': return command_event(CommandKind::kOther, type);
    default: break;
  }
  return event_of(EventKind::kUnknownType);
}

Event LineDecoder::push(char c) {
  if (c == kReplyOk || c == kReplyError) {
    const std::size_t size = size_;
    const bool discarded = discarding_;
    reset();
    if (discarded) return {};  // the end of a line already reported as kOverflow
    const Event event = size == 0 && c == kReplyError ? event_of(EventKind::kBell) : decode_line(line_.data(), size);
    count(event.kind);
    return event;
  }
  if (discarding_) return {};
  if (c == '\n' && size_ == 0) return {};  // between lines: the LF of a CRLF
  if (size_ == line_.size()) {
    size_ = 0;
    discarding_ = true;
    count(EventKind::kOverflow);
    return event_of(EventKind::kOverflow);
  }
  line_[size_++] = c;
  return {};
}

void LineDecoder::count(EventKind kind) {
  std::uint32_t* counter = nullptr;
  switch (kind) {
    case EventKind::kNone: return;
    case EventKind::kFrame: counter = &counters_.frames; break;
    case EventKind::kCommand: counter = &counters_.commands; break;
    case EventKind::kEmptyLine: counter = &counters_.empty_lines; break;
    case EventKind::kBell: counter = &counters_.bells; break;
    case EventKind::kExtendedFrame: counter = &counters_.extended_frames; break;
    case EventKind::kRemoteFrame: counter = &counters_.remote_frames; break;
    case EventKind::kBadHexDigit: counter = &counters_.bad_hex_digits; break;
    case EventKind::kWrongLength: counter = &counters_.wrong_lengths; break;
    case EventKind::kBadDlc: counter = &counters_.bad_dlcs; break;
    case EventKind::kIdOutOfRange: counter = &counters_.ids_out_of_range; break;
    case EventKind::kBadArgument: counter = &counters_.bad_arguments; break;
    case EventKind::kUnknownType: counter = &counters_.unknown_types; break;
    case EventKind::kOverflow: counter = &counters_.overflows; break;
  }
  if (counter != nullptr && *counter != UINT32_MAX) ++*counter;
}

}  // namespace vertebra::protocol::slcan
