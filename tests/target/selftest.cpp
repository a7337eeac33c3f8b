// Self-test of the board and the harness: startup (FPU, .data, .bss, constructors), number formatting, the tick
// counter, the stack measurement and the check macros' passing paths. The failing paths are proven by
// expect_failures.cpp and fault_probe.cpp, whose exit statuses and reports CMake scripts check.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/semihosting.hpp"
#include "firmware/boards/mps2_an386/text_format.hpp"
#include "firmware/boards/mps2_an386/tick_counter.hpp"
#include "tests/target/harness/target_test.hpp"

namespace {

using namespace vertebra::board;

// .data: non-zero initialisers that the startup code must copy from flash.
std::uint32_t initialised_word = 0x5EEDC0DEu;
std::int16_t initialised_table[4] = {-3, 7, 11, -1000};
// .bss: must read as zero (QEMU's RAM starts zeroed too, so dirty it first in a test before relying on this:
// the check below only proves the layout, the zeroing loop is exercised by every image).
std::uint32_t zeroed_block[64];

int constructed_value = 0;
struct SetsValueWhenConstructed {
  SetsValueWhenConstructed() { constructed_value = 271828; }
};
const SetsValueWhenConstructed sets_value;

template <class Format, class... Args>
const char* formatted(char (&buffer)[64], Format format, Args... args) {
  format(buffer, sizeof buffer, args...);
  return buffer;
}

}  // namespace

VTEST(Startup, DataIsCopiedFromFlash) {
  VCHECK_EQ(initialised_word, 0x5EEDC0DEu);
  VCHECK_EQ(initialised_table[0], -3);
  VCHECK_EQ(initialised_table[3], -1000);
}

VTEST(Startup, BssIsZero) {
  std::uint32_t bits = 0u;
  for (std::uint32_t word : zeroed_block) {
    bits |= word;
  }
  VCHECK_EQ(bits, 0u);
}

VTEST(Startup, StaticConstructorsRan) {
  VCHECK_EQ(constructed_value, 271828);
  VCHECK_GE(vertebra::target_test::registered_count(), 10u);
}

VTEST(Startup, FpuIsEnabledAndComputes) {
  const std::uint32_t cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  VCHECK_EQ((cpacr >> 20u) & 0xFu, 0xFu);
  volatile float two = 2.0f;
  const float root = std::sqrt(two + 0.0f);
  VCHECK_NEAR(root * root, 2.0f, 1e-6f);
  volatile float third = 1.0f / 3.0f;
  VCHECK_NEAR(third * 3.0f, 1.0f, 1e-7f);
}

VTEST(Startup, SoftDoubleAndMathLibrary) {
  volatile double one = 1.0;
  VCHECK_NEAR(std::exp(one), 2.718281828459045, 1e-15);
  VCHECK_NEAR(std::lgamma(5.0 * one), std::log(24.0), 1e-13);
  VCHECK_NEAR(std::sqrt(2.0 * one), 1.4142135623730951, 1e-15);
}

VTEST(Startup, FaultHandlersEnabled) {
  const std::uint32_t shcsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED24u);
  VCHECK_EQ((shcsr >> 16u) & 0x7u, 0x7u);
}

VTEST(TextFormat, Unsigned) {
  char buffer[64];
  VCHECK_STREQ(formatted(buffer, text::format_unsigned, std::uint64_t{0}), "0");
  VCHECK_STREQ(formatted(buffer, text::format_unsigned, std::uint64_t{1234567890}), "1234567890");
  VCHECK_STREQ(formatted(buffer, text::format_unsigned, std::numeric_limits<std::uint64_t>::max()),
               "18446744073709551615");
}

VTEST(TextFormat, Signed) {
  char buffer[64];
  VCHECK_STREQ(formatted(buffer, text::format_signed, std::int64_t{-42}), "-42");
  VCHECK_STREQ(formatted(buffer, text::format_signed, std::numeric_limits<std::int64_t>::min()),
               "-9223372036854775808");
}

VTEST(TextFormat, Hex) {
  char buffer[64];
  VCHECK_STREQ(formatted(buffer, text::format_hex, std::uint64_t{0xBEEF}, 8u), "0x0000beef");
  VCHECK_STREQ(formatted(buffer, text::format_hex, std::uint64_t{0xABCDEF0123456789}, 16u), "0xabcdef0123456789");
}

VTEST(TextFormat, Double) {
  char buffer[64];
  VCHECK_STREQ(formatted(buffer, text::format_double, 3.14159, 3u), "3.142");
  VCHECK_STREQ(formatted(buffer, text::format_double, -0.25, 2u), "-0.25");
  VCHECK_STREQ(formatted(buffer, text::format_double, 9.9996, 3u), "10.000");
  VCHECK_STREQ(formatted(buffer, text::format_double, 2.5, 0u), "3");
  VCHECK_STREQ(formatted(buffer, text::format_double, 1.5e20, 2u), "1.50e+20");
  VCHECK_STREQ(formatted(buffer, text::format_double, std::numeric_limits<double>::infinity(), 2u), "inf");
  VCHECK_STREQ(formatted(buffer, text::format_double, -std::numeric_limits<double>::infinity(), 2u), "-inf");
  VCHECK_STREQ(formatted(buffer, text::format_double, std::numeric_limits<double>::quiet_NaN(), 2u), "nan");
}

VTEST(TextFormat, TruncatesToCapacity) {
  char small[4] = {'x', 'x', 'x', 'x'};
  VCHECK_EQ(text::format_unsigned(small, sizeof small, 123456u), 3u);
  VCHECK_STREQ(small, "123");
  char none[1] = {'x'};
  VCHECK_EQ(text::format_signed(none, sizeof none, -5), 0u);
  VCHECK_EQ(none[0], '\0');
}

VTEST(TickCounter, AdvancesWithWork) {
  const std::uint32_t before = TickCounter::now();
  volatile std::uint32_t sink = 0u;
  for (std::uint32_t i = 0u; i < 20000u; ++i) {
    sink = sink + i;
  }
  const std::uint32_t elapsed = TickCounter::now() - before;
  VCHECK_GT(elapsed, 0u);
  // 20,000 iterations are well under a second of emulated time even without -icount.
  VCHECK_LT(elapsed, TickCounter::kTicksPerSecond);
}

VTEST(StackUsage, MeasuredWithinReserve) {
  volatile std::uint8_t deep[2048];
  for (std::size_t i = 0u; i < sizeof deep; ++i) {
    deep[i] = static_cast<std::uint8_t>(i);
  }
  VCHECK_EQ(deep[100], 100u);
  VCHECK_GE(stack_high_water_bytes(), sizeof deep);
  VCHECK_LT(stack_high_water_bytes(), stack_reserve_bytes());
}

VTEST(Semihosting, CommandLineNamesTheImage) {
  char line[256];
  VREQUIRE(semihosting::command_line(line, sizeof line));
  VCHECK(std::strstr(line, ".elf") != nullptr);
}

VTEST(Harness, MixedSignComparisons) {
  const std::size_t size = 3u;
  const int minus_one = -1;
  VCHECK_EQ(size, 3);
  VCHECK_GT(size, minus_one);  // by value, not after conversion to unsigned
  VCHECK_NE(std::uint8_t{255}, std::int8_t{-1});
  VCHECK_NEAR(0.1 + 0.2, 0.3, 1e-12);
}
