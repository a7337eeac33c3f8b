// Compiled in vertebra_core, without FMA contraction (CMakeLists.txt), so put_fixed() rounds the same on the host
// and on the Cortex-M4F.
#include "firmware/core/text_sink.hpp"

namespace vertebra::core {

TextSink::TextSink(char* buffer, std::size_t size) : buffer_(buffer), size_(buffer == nullptr ? 0 : size) {
  if (size_ > 0) buffer_[0] = '\0';
}

void TextSink::put(char c) {
  if (needed_ + 1 < size_) {
    buffer_[needed_] = c;
    buffer_[needed_ + 1] = '\0';
  }
  ++needed_;
}

void TextSink::put(const char* text) {
  if (text == nullptr) return;
  while (*text != '\0') put(*text++);
}

void TextSink::put_unsigned(std::uint64_t value, unsigned min_digits) {
  char digits[20];  // 2^64 - 1 has 20 digits
  unsigned count = 0;
  do {
    digits[count++] = static_cast<char>('0' + value % 10u);
    value /= 10u;
  } while (value != 0u);
  for (unsigned pad = count; pad < min_digits; ++pad) put('0');
  while (count > 0) put(digits[--count]);
}

void TextSink::put_signed(std::int64_t value) {
  // Negate in unsigned arithmetic, so that INT64_MIN has a magnitude.
  auto magnitude = static_cast<std::uint64_t>(value);
  if (value < 0) {
    put('-');
    magnitude = ~magnitude + 1u;
  }
  put_unsigned(magnitude);
}

void TextSink::put_hex(std::uint64_t value, unsigned digits) {
  if (digits == 0u) digits = 1u;
  if (digits > 16u) digits = 16u;
  for (unsigned i = digits; i != 0u; --i) {
    const auto nibble = static_cast<unsigned>((value >> (4u * (i - 1u))) & 0xFu);
    put(static_cast<char>(nibble < 10u ? '0' + nibble : 'a' + (nibble - 10u)));
  }
}

void TextSink::put_fixed(double value, int digits) {
  if (value != value) {
    put("nan");
    return;
  }
  if (digits < 0) digits = 0;
  if (digits > 9) digits = 9;
  const bool negative = value < 0.0;
  const double magnitude = negative ? -value : value;
  std::uint64_t scale = 1;
  for (int i = 0; i < digits; ++i) scale *= 10u;
  const double scaled = magnitude * static_cast<double>(scale) + 0.5;
  if (!(scaled < 1.8e19)) {
    put(negative ? "-inf" : "inf");
    return;
  }
  const auto units = static_cast<std::uint64_t>(scaled);
  if (negative && units != 0u) put('-');
  put_unsigned(units / scale);
  if (digits == 0) return;
  put('.');
  put_unsigned(units % scale, static_cast<unsigned>(digits));
}

}  // namespace vertebra::core
