// SLCAN: CAN frames as lines of ASCII on a serial link (the Lawicel CANUSB protocol), for a node whose only link
// to a Linux host is a UART.
//
// Why SLCAN: it is what USB-CAN adapters (Lawicel CANUSB, CANable, USBtin and most cheap ones) speak, so Linux
// can already use it. can-utils' `slcand` attaches a serial line to the kernel's `slcan` line discipline, which
// makes it a SocketCAN interface (`slcanN`); `cangw` then routes frames between it and any other interface
// (vcan0 here). A module that speaks SLCAN on its UART plays the adapter, and needs no driver on the host.
//
// The lines (every one ends with '\r'; the identifier and data are hexadecimal, two digits a byte, the DLC one
// decimal digit):
//   tIIIL<data>\r        standard data frame: 3 identifier digits, DLC 0..8, 2 x DLC data digits  ("t1232DEAD\r")
//   TIIIIIIIIL<data>\r   extended data frame: 8 identifier digits (29 bits)
//   rIIIL\r  RIIIIIIIIL\r  remote frames (standard, extended): a DLC but no data
//   O\r  L\r  C\r        open the channel, open it listen-only, close it
//   Sn\r                 bit rate n = 0..8: 10k 20k 50k 100k 125k 250k 500k 800k 1M bit/s (kBitrates)
//   sXXYY\r              bit timing registers BTR0 BTR1 (SJA1000), 4 hex digits (other adapters' longer forms,
//                        such as USBtin's 6 digits, are kBadArgument)
//   V\r  v\r  N\r  F\r   version, detailed version, serial number, status flags (the adapter answers with a line)
//   Zn\r                 received frames without (0) or with (1) a timestamp
//   A P X W M m U Q      the other Lawicel commands (polling, auto-poll, filter mode, acceptance code and mask,
//                        UART rate, auto-start): recognised, not interpreted
// An adapter answers a command with '\r' (OK: reply_ok()) or '\a' (BEL, error: reply_error()).
//
// What Linux does (drivers/net/can/slcan, 6.1): it writes data and remote frames as above with upper-case hex
// digits; when the interface goes up with a bit rate it writes "C\r", "S<n>\r", "F\r" (if asked to reset errors)
// and "O\r", and "C\r" when it goes down; it reads lines ended by '\r' or '\a' (either case of hex digit), and
// discards a line longer than its buffer up to the next terminator.
//
// This codec:
// - encode() writes one standard data frame line exactly as the kernel writes it (upper-case hex). It never
//   writes a NUL; it writes nothing and returns 0 for a frame that is not well-formed or a buffer too small.
// - LineDecoder takes the received stream one byte at a time (from a UART interrupt or a ring buffer) and
//   returns an Event for each byte: kNone until a line ends, then what the line was. The line is held in a fixed
//   buffer of kMaxLineBytes - 1 characters (no heap, no exceptions). Lower-case hex digits are accepted. '\a'
//   ends a line as '\r' does; a bare '\r' is kEmptyLine (an OK reply) and a bare '\a' is kBell (an error reply).
//   A '\n' between lines (CRLF line ends) is skipped; anywhere else it is part of the line. Only standard data
//   frames are frames: this bus is 11-bit only, so a valid 'T', 'r' or 'R' line is reported as kExtendedFrame
//   or kRemoteFrame (for the node to count) and never as kFrame. Timestamps after the data (an adapter's output
//   with Z1) are not accepted: such a line has the wrong length for its DLC.
// - Errors name what is wrong with the line (EventKind from kBadHexDigit on); a frame line is checked in this
//   order: long enough to hold the DLC (kWrongLength), the DLC a digit 0..8 (kBadDlc), the length 2 x DLC data
//   digits (kWrongLength), every identifier and data digit hex (kBadHexDigit), the identifier in range
//   (kIdOutOfRange). A line that outgrows the buffer is reported once, as kOverflow, on the first byte that does
//   not fit; every byte after it up to the next '\r' or '\a' is discarded (that terminator returns kNone).
// - The decoder counts every event but kNone in DecoderCounters; the counters saturate at 2^32 - 1 (they never
//   wrap back), so a count that stopped moving means "at least that many".
// Freestanding: no heap, no exceptions, no OS header; builds for the Cortex-M4F with the rest of protocol/.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "protocol/can_frame.hpp"

namespace vertebra::protocol::slcan {

// The longest line, terminator included: 'T', 8 identifier digits, the DLC, 16 data digits, '\r'.
inline constexpr std::size_t kMaxLineBytes = 1 + 8 + 1 + 2 * kMaxDataLength + 1;
static_assert(kMaxLineBytes == 27);

// The length of the line encode() writes for a standard data frame of `length` bytes, terminator included.
constexpr std::size_t line_length(std::uint8_t length) { return 1 + 3 + 1 + 2 * std::size_t{length} + 1; }
inline constexpr std::size_t kMaxStandardLineBytes = line_length(kMaxDataLength);  // 22

inline constexpr char kReplyOk = '\r';     // also the terminator of every line
inline constexpr char kReplyError = '\a';  // BEL

// The replies an adapter sends to a command, as NUL-terminated strings of one character.
constexpr const char* reply_ok() { return "\r"; }
constexpr const char* reply_error() { return "\a"; }

// The bit rates of the commands S0..S8, in bit/s.
inline constexpr std::array<std::uint32_t, 9> kBitrates = {10000,  20000,  50000,  100000, 125000,
                                                           250000, 500000, 800000, 1000000};

// Writes `frame` as one standard data frame line, "tIIIL<data>\r", upper-case hex, no NUL. Returns the bytes
// written (line_length(frame.length)); 0, with nothing written, when the frame is not well-formed, `out` is
// null or `capacity` is smaller than the line.
std::size_t encode(const CanFrame& frame, char* out, std::size_t capacity);

enum class CommandKind : std::uint8_t {
  kOpen,          // "O"
  kListenOnly,    // "L": open without sending or acknowledging
  kClose,         // "C"
  kBitrate,       // "Sn": Command::argument = n, 0..8 (kBitrates[n] bit/s)
  kBitTiming,     // "sXXYY": Command::argument = 0xXXYY (BTR0 << 8 | BTR1)
  kVersion,       // "V", or "v" (detailed version): Command::letter tells which
  kSerialNumber,  // "N"
  kStatusFlags,   // "F"
  kTimestamps,    // "Zn": Command::argument = n, 0 (off) or 1 (on)
  kOther,         // another Lawicel command (A P X W M m U Q), its arguments not checked: Command::letter
};

struct Command {
  CommandKind kind = CommandKind::kOpen;
  char letter = 'O';           // the line's first character
  std::uint32_t argument = 0;  // kBitrate, kBitTiming, kTimestamps; 0 for the others
};

enum class EventKind : std::uint8_t {
  kNone,           // nothing yet: a byte stored, a '\n' between lines skipped, or a byte of a discarded line
  kFrame,          // a standard data frame ('t'): Event::frame, well-formed
  kCommand,        // an adapter command: Event::command
  kEmptyLine,      // a bare '\r': an adapter's OK reply
  kBell,           // a bare '\a': an adapter's error reply
  kExtendedFrame,  // a valid 'T' line (not for this bus): Event::frame has its 29-bit identifier, DLC and data
  kRemoteFrame,    // a valid 'r' or 'R' line (not for this bus): Event::frame has its identifier and DLC, no
                   // data; Event::extended is true for 'R'
  // Errors (is_error): the line is dropped.
  kBadHexDigit,   // not 0-9, A-F or a-f where an identifier digit, a data digit or a hex argument goes
  kWrongLength,   // a frame line too short to hold its DLC, or not exactly 2 x DLC data digits after it
  kBadDlc,        // the DLC character is not '0'..'8' (a DLC above 8, or no digit)
  kIdOutOfRange,  // identifier above 0x7FF ('t', 'r') or above 0x1FFFFFFF ('T', 'R')
  kBadArgument,   // a known command with a missing, extra or out-of-range argument ("S9", "O1", "s12")
  kUnknownType,   // the line starts with a character that is neither a frame type nor a command
  kOverflow,      // the line outgrew the decoder's buffer (reported once; the rest of the line is discarded)
};

constexpr bool is_error(EventKind kind) { return kind >= EventKind::kBadHexDigit; }

struct Event {
  EventKind kind = EventKind::kNone;
  bool extended = false;  // kRemoteFrame: an 'R' line (29-bit identifier)
  Command command{};      // kCommand
  CanFrame frame{};       // kFrame, kExtendedFrame, kRemoteFrame; bytes beyond the length are zero
};

// Decodes one line without its terminator (`size` characters at `line`; any size). An empty line is
// kEmptyLine. This is what LineDecoder does when a line ends by '\r' (with no counting and no overflow: it is
// given whole lines).
Event decode_line(const char* line, std::size_t size);

// Events seen, one counter per EventKind but kNone; each saturates at 2^32 - 1.
struct DecoderCounters {
  std::uint32_t frames = 0;
  std::uint32_t commands = 0;
  std::uint32_t empty_lines = 0;
  std::uint32_t bells = 0;
  std::uint32_t extended_frames = 0;
  std::uint32_t remote_frames = 0;
  std::uint32_t bad_hex_digits = 0;
  std::uint32_t wrong_lengths = 0;
  std::uint32_t bad_dlcs = 0;
  std::uint32_t ids_out_of_range = 0;
  std::uint32_t bad_arguments = 0;
  std::uint32_t unknown_types = 0;
  std::uint32_t overflows = 0;
  friend constexpr bool operator==(const DecoderCounters&, const DecoderCounters&) = default;
};

// The streaming decoder. Not thread-safe: one producer (feed it from one interrupt handler, or from the main
// loop that drains the UART's ring buffer).
class LineDecoder {
 public:
  // Takes one received byte. Returns kNone mid-line; at a terminator ('\r' or '\a'), or at the first byte that
  // overflows the buffer, what the line was.
  Event push(char c);

  // Calls handler(const Event&) for every event but kNone of `size` bytes at `data`, in order: the same events
  // as pushing them one by one.
  template <class Handler>
  void feed(const char* data, std::size_t size, Handler&& handler) {
    for (std::size_t i = 0; i < size; ++i) {
      const Event event = push(data[i]);
      if (event.kind != EventKind::kNone) handler(event);
    }
  }

  // Forgets the partial line (for a link that was reset); the counters stay.
  constexpr void reset() {
    size_ = 0;
    discarding_ = false;
  }
  constexpr const DecoderCounters& counters() const { return counters_; }
  // Characters of the current line held (at most kLineCapacity); 0 between lines and while discarding.
  constexpr std::size_t pending() const { return size_; }
  // True after a kOverflow until the terminator of the line that overflowed.
  constexpr bool discarding() const { return discarding_; }

  static constexpr std::size_t kLineCapacity = kMaxLineBytes - 1;  // the longest line, without terminator

 private:
  void count(EventKind kind);

  std::array<char, kLineCapacity> line_ = {};
  std::uint8_t size_ = 0;
  bool discarding_ = false;
  DecoderCounters counters_ = {};
};

constexpr const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::kNone: return "none";
    case EventKind::kFrame: return "frame";
    case EventKind::kCommand: return "command";
    case EventKind::kEmptyLine: return "empty line (OK)";
    case EventKind::kBell: return "bell (error reply)";
    case EventKind::kExtendedFrame: return "extended frame (29-bit identifier)";
    case EventKind::kRemoteFrame: return "remote frame";
    case EventKind::kBadHexDigit: return "bad hex digit";
    case EventKind::kWrongLength: return "wrong length for the DLC";
    case EventKind::kBadDlc: return "DLC not 0..8";
    case EventKind::kIdOutOfRange: return "identifier out of range";
    case EventKind::kBadArgument: return "bad command argument";
    case EventKind::kUnknownType: return "unknown line type";
    case EventKind::kOverflow: return "line too long";
  }
  return "invalid event";
}

constexpr const char* to_string(CommandKind kind) {
  switch (kind) {
    case CommandKind::kOpen: return "open";
    case CommandKind::kListenOnly: return "listen only";
    case CommandKind::kClose: return "close";
    case CommandKind::kBitrate: return "bit rate";
    case CommandKind::kBitTiming: return "bit timing";
    case CommandKind::kVersion: return "version";
    case CommandKind::kSerialNumber: return "serial number";
    case CommandKind::kStatusFlags: return "status flags";
    case CommandKind::kTimestamps: return "timestamps";
    case CommandKind::kOther: return "other command";
  }
  return "invalid command";
}

}  // namespace vertebra::protocol::slcan
