// Numbers and text into a caller's buffer, without printf or the heap (newlib's printf family pulls in stdio and
// malloc, which the firmware images do not link). The one freestanding number-to-text implementation: the rule
// formatter (format.hpp), the board's console (firmware/boards/mps2_an386/text_format.hpp) and the target test
// reports write through it.
//
// The buffer is always NUL-terminated (when its size is > 0); what does not fit is dropped and counted, as
// snprintf counts it: needed() > size - 1 means the text was truncated.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vertebra::core {

class TextSink {
 public:
  TextSink(char* buffer, std::size_t size);
  void put(char c);
  void put(const char* text);
  // Decimal, with leading zeros up to `min_digits` digits.
  void put_unsigned(std::uint64_t value, unsigned min_digits = 1u);
  void put_signed(std::int64_t value);
  // Exactly `digits` lower-case hexadecimal digits (1..16), no prefix.
  void put_hex(std::uint64_t value, unsigned digits);
  // value rounded half away from zero to `digits` decimals (0..9); "nan", "inf", "-inf" when not finite or when
  // value * 10^digits does not fit 64 bits.
  void put_fixed(double value, int digits);
  // Characters the whole text needs (excluding the NUL); > size - 1 means it was truncated.
  std::size_t needed() const { return needed_; }
  // Characters in the buffer (excluding the NUL).
  std::size_t written() const { return size_ == 0 ? 0 : (needed_ < size_ ? needed_ : size_ - 1); }

 private:
  char* buffer_;
  std::size_t size_;
  std::size_t needed_ = 0;
};

}  // namespace vertebra::core
