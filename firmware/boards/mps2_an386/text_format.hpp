// Number-to-text conversion for the console, on core::TextSink (no printf: newlib's printf family pulls in stdio
// and malloc, which the firmware images do not link). Each function writes into a caller's buffer, always NUL-terminates it (when
// capacity > 0), truncates rather than overflows, and returns the number of characters written (without the NUL).
#pragma once

#include <cstddef>
#include <cstdint>

namespace vertebra::board::text {

std::size_t format_unsigned(char* out, std::size_t capacity, std::uint64_t value);
std::size_t format_signed(char* out, std::size_t capacity, std::int64_t value);
// "0x" followed by exactly `digits` hexadecimal digits (1..16), lower case.
std::size_t format_hex(char* out, std::size_t capacity, std::uint64_t value, unsigned digits = 8u);
// Fixed-point decimal with `decimals` digits after the point (0..9), rounded half away from zero;
// "nan", "inf", "-inf" for non-finite values, and exponent form ("1.5e+20") when |value| >= 1e18.
std::size_t format_double(char* out, std::size_t capacity, double value, unsigned decimals = 6u);

}  // namespace vertebra::board::text
