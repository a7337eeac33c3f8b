#include "firmware/boards/mps2_an386/console.hpp"

#include <cstddef>

#include "firmware/boards/mps2_an386/semihosting.hpp"
#include "firmware/boards/mps2_an386/text_format.hpp"
#include "firmware/boards/mps2_an386/uart.hpp"

namespace vertebra::board::console {
namespace {

// One semihosting call per line instead of per character: each call is a trap into the emulator.
constexpr std::size_t kLineCapacity = 128u;
char line[kLineCapacity + 1u];
std::size_t line_length = 0u;
Sink current_sink = Sink::kSemihosting;

void emit(const char* text) {
  if (current_sink == Sink::kUart0) {
    uart0::write(text);
  } else {
    semihosting::write(text);
  }
}

}  // namespace

void flush() {
  if (line_length == 0u) {
    return;
  }
  line[line_length] = '\0';
  emit(line);
  line_length = 0u;
}

void select(Sink sink) {
  flush();
  if (sink == Sink::kUart0) {
    uart0::init();
  }
  current_sink = sink;
}

void write_char(char c) {
  line[line_length] = c;
  ++line_length;
  if (c == '\n' || line_length == kLineCapacity) {
    flush();
  }
}

void write(const char* text) {
  for (; *text != '\0'; ++text) {
    write_char(*text);
  }
}

void write_unsigned(std::uint64_t value) {
  char digits[24];
  text::format_unsigned(digits, sizeof digits, value);
  write(digits);
}

void write_signed(std::int64_t value) {
  char digits[24];
  text::format_signed(digits, sizeof digits, value);
  write(digits);
}

void write_hex(std::uint64_t value, unsigned digits) {
  char text_buffer[24];
  text::format_hex(text_buffer, sizeof text_buffer, value, digits);
  write(text_buffer);
}

void write_double(double value, unsigned decimals) {
  char text_buffer[48];
  text::format_double(text_buffer, sizeof text_buffer, value, decimals);
  write(text_buffer);
}

}  // namespace vertebra::board::console
