// The board's text console: line-buffered, no printf, no heap. Output goes to semihosting (QEMU's standard error;
// the default, and the channel ctest captures) or to UART 0 (QEMU's standard output under -nographic; the channel
// a real module would use).
#pragma once

#include <cstdint>

namespace vertebra::board::console {

enum class Sink : std::uint8_t { kSemihosting, kUart0 };

void select(Sink sink);  // flushes what is buffered for the previous sink first
void write(const char* text);
void write_char(char c);
void write_unsigned(std::uint64_t value);
void write_signed(std::int64_t value);
void write_hex(std::uint64_t value, unsigned digits = 8u);
void write_double(double value, unsigned decimals = 6u);
void flush();  // also flushed at every '\n' and when the line buffer fills

}  // namespace vertebra::board::console
