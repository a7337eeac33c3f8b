// The console's number formats on core::TextSink (the firmware's one number-to-text implementation). Only the
// wide-range decimal form of doubles is the console's own: the rule formatter's put_fixed() scales the whole value
// into 64 bits, which a test report's 9 decimals of a large value would overflow.
#include "firmware/boards/mps2_an386/text_format.hpp"

#include <cmath>

#include "firmware/core/text_sink.hpp"

namespace vertebra::board::text {
namespace {

using core::TextSink;

constexpr std::uint64_t kPowersOfTen[10] = {1u,      10u,      100u,      1000u,      10000u,
                                            100000u, 1000000u, 10000000u, 100000000u, 1000000000u};

}  // namespace

std::size_t format_unsigned(char* out, std::size_t capacity, std::uint64_t value) {
  TextSink sink(out, capacity);
  sink.put_unsigned(value);
  return sink.written();
}

std::size_t format_signed(char* out, std::size_t capacity, std::int64_t value) {
  TextSink sink(out, capacity);
  sink.put_signed(value);
  return sink.written();
}

std::size_t format_hex(char* out, std::size_t capacity, std::uint64_t value, unsigned digits) {
  TextSink sink(out, capacity);
  sink.put("0x");
  sink.put_hex(value, digits);
  return sink.written();
}

std::size_t format_double(char* out, std::size_t capacity, double value, unsigned decimals) {
  TextSink sink(out, capacity);
  if (decimals > 9u) {
    decimals = 9u;
  }
  if (std::isnan(value)) {
    sink.put("nan");
    return sink.written();
  }
  if (std::signbit(value)) {
    sink.put('-');
    value = -value;
  }
  if (std::isinf(value)) {
    sink.put("inf");
    return sink.written();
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
    sink.put_unsigned(scaled / kPowersOfTen[decimals]);
    if (decimals != 0u) {
      sink.put('.');
      sink.put_unsigned(scaled % kPowersOfTen[decimals], decimals);
    }
    sink.put("e+");
    sink.put_unsigned(static_cast<std::uint64_t>(exponent), 2u);
    return sink.written();
  }
  const double scale = static_cast<double>(kPowersOfTen[decimals]);
  auto whole = static_cast<std::uint64_t>(value);
  const double fraction = (value - static_cast<double>(whole)) * scale;
  auto fraction_digits = static_cast<std::uint64_t>(std::floor(fraction + 0.5));
  if (fraction_digits >= kPowersOfTen[decimals]) {  // rounding carried into the whole part
    fraction_digits -= kPowersOfTen[decimals];
    ++whole;
  }
  sink.put_unsigned(whole);
  if (decimals != 0u) {
    sink.put('.');
    sink.put_unsigned(fraction_digits, decimals);
  }
  return sink.written();
}

}  // namespace vertebra::board::text
