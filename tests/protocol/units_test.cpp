#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "protocol/units.hpp"

namespace vertebra::protocol {
namespace {

TEST(Units, AngleRoundsToNearestTenThousandth) {
  EXPECT_EQ(angle_to_raw(0.0f).raw, 0);
  EXPECT_EQ(angle_to_raw(0.12344f).raw, 1234);
  EXPECT_EQ(angle_to_raw(0.12346f).raw, 1235);
  EXPECT_EQ(angle_to_raw(-0.12346).raw, -1235);
  EXPECT_EQ(angle_to_raw(1.2).raw, 12000);
  EXPECT_FALSE(angle_to_raw(1.2).saturated());
}

TEST(Units, AngleSaturatesAtPi) {
  EXPECT_EQ(angle_to_raw(3.1416).raw, kMaxAngleRaw);
  EXPECT_FALSE(angle_to_raw(3.1416).saturated());
  const auto high = angle_to_raw(3.2);
  EXPECT_EQ(high.raw, kMaxAngleRaw);
  EXPECT_EQ(high.saturation, Saturation::kHigh);
  const auto low = angle_to_raw(-100.0f);
  EXPECT_EQ(low.raw, -kMaxAngleRaw);
  EXPECT_EQ(low.saturation, Saturation::kLow);
  EXPECT_EQ(angle_to_raw(std::numeric_limits<float>::infinity()).saturation, Saturation::kHigh);
  EXPECT_EQ(angle_to_raw(-std::numeric_limits<double>::infinity()).saturation, Saturation::kLow);
}

TEST(Units, NanIsReportedNotConverted) {
  const auto nan = angle_to_raw(std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(nan.raw, 0);
  EXPECT_EQ(nan.saturation, Saturation::kNotANumber);
  EXPECT_EQ(speed_to_raw(std::nan("")).saturation, Saturation::kNotANumber);
}

TEST(Units, SpeedRangeIsSymmetric) {
  EXPECT_EQ(speed_to_raw(3.2767).raw, 32767);
  EXPECT_FALSE(speed_to_raw(3.2767).saturated());
  EXPECT_EQ(speed_to_raw(-3.2767).raw, -32767);
  EXPECT_EQ(speed_to_raw(-3.3).raw, -32767);  // -32768 is never produced
  EXPECT_EQ(speed_to_raw(-3.3).saturation, Saturation::kLow);
  EXPECT_EQ(speed_to_raw(0.36f).raw, 3600);
  EXPECT_TRUE(speed_raw_in_range(-32767));
  EXPECT_FALSE(speed_raw_in_range(-32768));
}

TEST(Units, RawToRealIsTheInverse) {
  for (int raw = -kMaxAngleRaw; raw <= kMaxAngleRaw; raw += 97) {
    const auto r = static_cast<std::int16_t>(raw);
    EXPECT_EQ(angle_to_raw(raw_to_angle<double>(r)).raw, r);
    EXPECT_EQ(angle_to_raw(raw_to_angle(r)).raw, r);  // float
    EXPECT_EQ(speed_to_raw(raw_to_speed<double>(r)).raw, r);
  }
  EXPECT_DOUBLE_EQ(raw_to_angle<double>(12000), 1.2);
  EXPECT_FLOAT_EQ(raw_to_speed(-1), -0.0001f);
}

TEST(Units, Probability) {
  EXPECT_EQ(probability_to_raw(0.0).raw, 0);
  EXPECT_EQ(probability_to_raw(1.0).raw, 65535);
  EXPECT_EQ(probability_to_raw(0.05).raw, 3277);  // 0.05 * 65535 = 3276.75
  EXPECT_EQ(probability_to_raw(-0.1).saturation, Saturation::kLow);
  EXPECT_EQ(probability_to_raw(1.5).saturation, Saturation::kHigh);
  EXPECT_NEAR(raw_to_probability<double>(3277), 0.05, 1e-5);
}

TEST(Units, CountersStickAtTheTop) {
  EXPECT_EQ(saturate_counter(0).raw, 0);
  EXPECT_EQ(saturate_counter(65535).raw, 65535);
  EXPECT_FALSE(saturate_counter(65535).saturated());
  EXPECT_EQ(saturate_counter(65536).raw, 65535);
  EXPECT_TRUE(saturate_counter(65536).saturated());
  EXPECT_EQ(saturate_counter(0xFFFFFFFFu).raw, 65535);
}

TEST(Units, CycleLowBits) {
  EXPECT_EQ(cycle_low(0x12345678u), 0x5678);
  EXPECT_TRUE(is_cycle(0x5678, 0x12345678u));
  EXPECT_FALSE(is_cycle(0x5677, 0x12345678u));
  EXPECT_TRUE(is_cycle(0, 65536));
}

}  // namespace
}  // namespace vertebra::protocol
