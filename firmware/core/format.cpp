// Freestanding text output for the rule formatter: no printf, no heap.
#include "firmware/core/format.hpp"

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

void TextSink::put_unsigned(std::uint32_t value) {
  char digits[10];
  int count = 0;
  do {
    digits[count++] = static_cast<char>('0' + value % 10u);
    value /= 10u;
  } while (value != 0u);
  while (count > 0) put(digits[--count]);
}

void TextSink::put_fixed(double value, int digits) {
  if (value != value) {
    put("nan");
    return;
  }
  if (digits < 0) digits = 0;
  if (digits > 9) digits = 9;
  const bool negative = value < 0.0;
  double magnitude = negative ? -value : value;
  std::uint64_t scale = 1;
  for (int i = 0; i < digits; ++i) scale *= 10u;
  const double scaled = magnitude * static_cast<double>(scale) + 0.5;
  if (!(scaled < 1.8e19)) {
    put(negative ? "-inf" : "inf");
    return;
  }
  const auto units = static_cast<std::uint64_t>(scaled);
  const std::uint64_t whole = units / scale;
  std::uint64_t fraction = units % scale;
  if (negative && units != 0u) put('-');
  // The whole part may exceed 32 bits: print it through a small digit buffer.
  char buffer[20];
  int count = 0;
  std::uint64_t w = whole;
  do {
    buffer[count++] = static_cast<char>('0' + w % 10u);
    w /= 10u;
  } while (w != 0u);
  while (count > 0) put(buffer[--count]);
  if (digits == 0) return;
  put('.');
  for (std::uint64_t div = scale / 10u; div > 0u; div /= 10u) {
    put(static_cast<char>('0' + fraction / div));
    fraction %= div;
  }
}

}  // namespace vertebra::core
