#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>

#include "firmware/core/fnv1a.hpp"
#include "firmware/core/format.hpp"
#include "firmware/core/text_sink.hpp"
#include "helpers.hpp"

namespace vertebra::core {
namespace {

using Cap = test::TestCap;

TEST(TextSink, Numbers) {
  char text[32];
  auto written = [&text](auto put) {
    TextSink sink(text, sizeof text);
    put(sink);
    return std::string(text);
  };
  EXPECT_EQ(written([](TextSink& t) { t.put_unsigned(0); }), "0");
  EXPECT_EQ(written([](TextSink& t) { t.put_unsigned(18446744073709551615ull); }), "18446744073709551615");
  EXPECT_EQ(written([](TextSink& t) { t.put_unsigned(7, 3); }), "007");
  EXPECT_EQ(written([](TextSink& t) { t.put_signed(std::numeric_limits<std::int64_t>::min()); }),
            "-9223372036854775808");
  EXPECT_EQ(written([](TextSink& t) { t.put_hex(0xBEEF, 6); }), "00beef");
  EXPECT_EQ(written([](TextSink& t) { t.put_fixed(-0.0004, 3); }), "0.000");
  EXPECT_EQ(written([](TextSink& t) { t.put_fixed(-0.0005, 3); }), "-0.001");
  char small[4];
  TextSink sink(small, sizeof small);
  sink.put_unsigned(12345);
  EXPECT_STREQ(small, "123");
  EXPECT_EQ(sink.written(), 3u);
  EXPECT_EQ(sink.needed(), 5u);
}

// The reference values of 32-bit FNV-1a.
TEST(Fnv1a, ReferenceValues) {
  Fnv1a empty;
  EXPECT_EQ(empty.value(), 0x811c9dc5u);
  Fnv1a a;
  a.add("a");
  EXPECT_EQ(a.value(), 0xe40c292cu);
  Fnv1a foobar;
  foobar.add("foobar");
  EXPECT_EQ(foobar.value(), 0xbf9cf968u);
  Fnv1a bytes;
  bytes.add_le(0x61u, 1);  // 'a' as an integer byte
  EXPECT_EQ(bytes.value(), a.value());
}

TEST(Format, TheDocumentedRuleForm) {
  Premise<Cap> p;
  p.neuron = 2;      // printed from 1
  p.levels[0] = 2;   // x1, levels from 0
  p.output = 4;
  Stats s;
  s.n = 57;
  s.sum = 1730 * 57;  // mean 1730 raw * 1e-4 = 0.173
  char text[96];
  const std::size_t n = format_rule(p, s, 1e-4f, text, sizeof text);
  EXPECT_STREQ(text, "forall i: (i=3) & (x1=2) & (y=4) -> r=0.173 (n=57)");
  EXPECT_EQ(n, std::strlen(text));
}

TEST(Format, CommonRulesAndSeveralInputs) {
  Premise<Cap> p;
  p.levels[0] = 1;
  p.levels[2] = 0;
  p.output = 0;
  Stats s;
  s.n = 3;
  s.sum = -1500;  // mean -500 * 1e-4 = -0.05
  char text[96];
  format_rule(p, s, 1e-4f, text, sizeof text);
  EXPECT_STREQ(text, "forall i: (x1=1) & (x3=0) & (y=0) -> r=-0.050 (n=3)");
  Premise<Cap> root;
  root.output = 7;
  Stats one;
  one.n = 1;
  one.sum = 12345;
  format_rule(root, one, 1.0f, text, sizeof text, FormatOptions{1, false});
  EXPECT_STREQ(text, "forall i: (y=7) -> r=12345.0");
}

TEST(Format, Rounding) {
  char text[32];
  auto fixed = [&text](double v, int digits) {
    TextSink sink(text, sizeof text);
    sink.put_fixed(v, digits);
    return std::string(text);
  };
  EXPECT_EQ(fixed(1.23456, 2), "1.23");
  EXPECT_EQ(fixed(1.235001, 2), "1.24");
  EXPECT_EQ(fixed(-0.0001, 3), "0.000");
  EXPECT_EQ(fixed(-2.5, 0), "-3");
  EXPECT_EQ(fixed(0.0, 3), "0.000");
  EXPECT_EQ(fixed(1e300, 3), "inf");
  EXPECT_EQ(fixed(-1e300, 3), "-inf");
  EXPECT_EQ(fixed(std::numeric_limits<double>::quiet_NaN(), 3), "nan");
  EXPECT_EQ(fixed(4294967296.5, 1), "4294967296.5");
}

TEST(Format, TruncatesSafelyAndReportsTheNeededLength) {
  Premise<Cap> p;
  p.output = 1;
  Stats s;
  s.n = 10;
  s.sum = 100;
  char full[64];
  const std::size_t needed = format_rule(p, s, 1.0f, full, sizeof full);
  char small[11];
  std::memset(small, 'x', sizeof small);
  EXPECT_EQ(format_rule(p, s, 1.0f, small, sizeof small), needed);
  EXPECT_EQ(std::strlen(small), sizeof small - 1);
  EXPECT_EQ(std::string(small), std::string(full).substr(0, sizeof small - 1));
  EXPECT_EQ(format_rule(p, s, 1.0f, nullptr, 0), needed);
}

}  // namespace
}  // namespace vertebra::core
