#include "firmware/boards/mps2_an386/text_format.hpp"

#include <cmath>

namespace vertebra::board::text {
namespace {

// Appends characters while there is room for them and the terminating NUL.
class Writer {
 public:
  Writer(char* out, std::size_t capacity) : out_(out), capacity_(capacity) { terminate(); }

  void put(char c) {
    if (capacity_ != 0u && length_ + 1u < capacity_) {
      out_[length_] = c;
      ++length_;
      terminate();
    }
  }

  void put_digits(std::uint64_t value, unsigned minimum_digits) {
    char reversed[20];
    unsigned count = 0u;
    do {
      reversed[count] = static_cast<char>('0' + static_cast<int>(value % 10u));
      ++count;
      value /= 10u;
    } while (value != 0u);
    for (unsigned pad = count; pad < minimum_digits; ++pad) {
      put('0');
    }
    while (count != 0u) {
      --count;
      put(reversed[count]);
    }
  }

  void put_text(const char* text) {
    for (; *text != '\0'; ++text) {
      put(*text);
    }
  }

  std::size_t length() const { return length_; }

 private:
  void terminate() {
    if (capacity_ != 0u) {
      out_[length_] = '\0';
    }
  }

  char* out_;
  std::size_t capacity_;
  std::size_t length_ = 0u;
};

constexpr std::uint64_t kPowersOfTen[10] = {1u,      10u,      100u,      1000u,      10000u,
                                            100000u, 1000000u, 10000000u, 100000000u, 1000000000u};

}  // namespace

std::size_t format_unsigned(char* out, std::size_t capacity, std::uint64_t value) {
  Writer writer(out, capacity);
  writer.put_digits(value, 1u);
  return writer.length();
}

std::size_t format_signed(char* out, std::size_t capacity, std::int64_t value) {
  Writer writer(out, capacity);
  // Negate in unsigned arithmetic so INT64_MIN has a magnitude.
  std::uint64_t magnitude = static_cast<std::uint64_t>(value);
  if (value < 0) {
    writer.put('-');
    magnitude = ~magnitude + 1u;
  }
  writer.put_digits(magnitude, 1u);
  return writer.length();
}

std::size_t format_hex(char* out, std::size_t capacity, std::uint64_t value, unsigned digits) {
  Writer writer(out, capacity);
  if (digits == 0u) {
    digits = 1u;
  }
  if (digits > 16u) {
    digits = 16u;
  }
  writer.put('0');
  writer.put('x');
  for (unsigned i = digits; i != 0u; --i) {
    const unsigned nibble = static_cast<unsigned>((value >> (4u * (i - 1u))) & 0xFu);
    writer.put(static_cast<char>(nibble < 10u ? '0' + static_cast<int>(nibble) : 'a' + static_cast<int>(nibble - 10u)));
  }
  return writer.length();
}

std::size_t format_double(char* out, std::size_t capacity, double value, unsigned decimals) {
  Writer writer(out, capacity);
  if (decimals > 9u) {
    decimals = 9u;
  }
  if (std::isnan(value)) {
    writer.put_text("nan");
    return writer.length();
  }
  if (std::signbit(value)) {
    writer.put('-');
    value = -value;
  }
  if (std::isinf(value)) {
    writer.put_text("inf");
    return writer.length();
  }
  if (value >= 1e18) {
    // Too large for the 64-bit integer path: one digit, point, `decimals` digits, exponent.
    int exponent = 0;
    while (value >= 10.0) {
      value /= 10.0;
      ++exponent;
    }
    auto scaled = static_cast<std::uint64_t>(std::floor(value * static_cast<double>(kPowersOfTen[decimals]) + 0.5));
    if (scaled >= 10u * kPowersOfTen[decimals]) {  // 9.99.. rounded up to 10
      scaled /= 10u;
      ++exponent;
    }
    writer.put_digits(scaled / kPowersOfTen[decimals], 1u);
    if (decimals != 0u) {
      writer.put('.');
      writer.put_digits(scaled % kPowersOfTen[decimals], decimals);
    }
    writer.put_text("e+");
    writer.put_digits(static_cast<std::uint64_t>(exponent), 2u);
    return writer.length();
  }
  const double scale = static_cast<double>(kPowersOfTen[decimals]);
  auto whole = static_cast<std::uint64_t>(value);
  double fraction = (value - static_cast<double>(whole)) * scale;
  auto fraction_digits = static_cast<std::uint64_t>(std::floor(fraction + 0.5));
  if (fraction_digits >= kPowersOfTen[decimals]) {  // rounding carried into the whole part
    fraction_digits -= kPowersOfTen[decimals];
    ++whole;
  }
  writer.put_digits(whole, 1u);
  if (decimals != 0u) {
    writer.put('.');
    writer.put_digits(fraction_digits, decimals);
  }
  return writer.length();
}

}  // namespace vertebra::board::text
