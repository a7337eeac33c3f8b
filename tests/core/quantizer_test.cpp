#include <gtest/gtest.h>

#include <limits>

#include "firmware/core/quantizer.hpp"

namespace vertebra::core {
namespace {

using Q = Quantizer<8>;

TEST(Quantizer, UniformBinEdgesAreClosedBelow) {
  // [0, 5) in 5 bins of width 1: (x - lo) * levels / (hi - lo) is exact for these values.
  const Q q = Q::uniform(0.0f, 5.0f, 5);
  ASSERT_EQ(q.validate(), ConfigError::kOk);
  EXPECT_EQ(q.levels(), 5);
  EXPECT_EQ(q.quantize(0.0f), 0);
  EXPECT_EQ(q.quantize(0.999f), 0);
  EXPECT_EQ(q.quantize(1.0f), 1);
  EXPECT_EQ(q.quantize(2.5f), 2);
  EXPECT_EQ(q.quantize(4.0f), 4);
  EXPECT_EQ(q.quantize(4.999f), 4);
}

TEST(Quantizer, UniformClampsOutsideTheRange) {
  const Q q = Q::uniform(-1.0f, 1.0f, 4);
  EXPECT_EQ(q.quantize(-1.0f), 0);
  EXPECT_EQ(q.quantize(-0.5f), 1);  // (-0.5 + 1) * 4 / 2 = 1 exactly
  EXPECT_EQ(q.quantize(0.0f), 2);
  EXPECT_EQ(q.quantize(1.0f), 3);    // hi itself falls in the last bin
  EXPECT_EQ(q.quantize(-7.0f), 0);
  EXPECT_EQ(q.quantize(1e30f), 3);
  EXPECT_EQ(q.quantize(std::numeric_limits<float>::infinity()), 3);
  EXPECT_EQ(q.quantize(-std::numeric_limits<float>::infinity()), 0);
}

TEST(Quantizer, NanIsAbsent) {
  const Q q = Q::uniform(0.0f, 1.0f, 2);
  EXPECT_EQ(q.quantize(std::numeric_limits<float>::quiet_NaN()), kAbsent);
}

TEST(Quantizer, ExplicitThresholds) {
  const float t[] = {-0.5f, 0.0f, 0.25f};
  const Q q = Q::thresholds(t, 3);
  ASSERT_EQ(q.validate(), ConfigError::kOk);
  EXPECT_EQ(q.levels(), 4);
  EXPECT_EQ(q.quantize(-10.0f), 0);
  EXPECT_EQ(q.quantize(-0.5f), 1);  // a value on a threshold goes to the bin above
  EXPECT_EQ(q.quantize(-0.25f), 1);
  EXPECT_EQ(q.quantize(0.0f), 2);
  EXPECT_EQ(q.quantize(0.2f), 2);
  EXPECT_EQ(q.quantize(0.25f), 3);
  EXPECT_EQ(q.quantize(99.0f), 3);
}

TEST(Quantizer, ZeroThresholdsIsOneLevel) {
  const Q q = Q::thresholds(nullptr, 0);
  EXPECT_EQ(q.validate(), ConfigError::kOk);
  EXPECT_EQ(q.levels(), 1);
  EXPECT_EQ(Q::thresholds(nullptr, 2).validate(), ConfigError::kTooManyLevels);  // no values for 2 thresholds
  const float none[1] = {0.0f};
  const Q one = Q::thresholds(none, 0);
  ASSERT_EQ(one.validate(), ConfigError::kOk);
  EXPECT_EQ(one.levels(), 1);
  EXPECT_EQ(one.quantize(5.0f), 0);
}

TEST(Quantizer, AbsentInput) {
  const Q q = Q::absent();
  EXPECT_FALSE(q.present());
  EXPECT_EQ(q.levels(), 0);
  EXPECT_EQ(q.validate(), ConfigError::kOk);
  EXPECT_EQ(q.quantize(0.0f), kAbsent);
}

TEST(Quantizer, InvalidConfigurationsAreReportedNotQuantized) {
  EXPECT_EQ(Q::uniform(1.0f, 1.0f, 3).validate(), ConfigError::kBadRange);
  EXPECT_EQ(Q::uniform(2.0f, 1.0f, 3).validate(), ConfigError::kBadRange);
  EXPECT_EQ(Q::uniform(0.0f, std::numeric_limits<float>::infinity(), 3).validate(), ConfigError::kBadRange);
  EXPECT_EQ(Q::uniform(std::numeric_limits<float>::quiet_NaN(), 1.0f, 3).validate(), ConfigError::kBadRange);
  EXPECT_EQ(Q::uniform(0.0f, 1.0f, 0).validate(), ConfigError::kNoLevels);
  EXPECT_EQ(Q::uniform(0.0f, 1.0f, 9).validate(), ConfigError::kTooManyLevels);
  EXPECT_EQ(Q::uniform(0.0f, 1.0f, 9).quantize(0.5f), kAbsent);
  const float unsorted[] = {0.0f, 0.0f};
  EXPECT_EQ(Q::thresholds(unsorted, 2).validate(), ConfigError::kThresholdsNotSorted);
  const float descending[] = {1.0f, 0.0f};
  EXPECT_EQ(Q::thresholds(descending, 2).validate(), ConfigError::kThresholdsNotSorted);
  const float with_nan[] = {0.0f, std::numeric_limits<float>::quiet_NaN()};
  EXPECT_EQ(Q::thresholds(with_nan, 2).validate(), ConfigError::kThresholdsNotSorted);
  const float many[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(Q::thresholds(many, 8).validate(), ConfigError::kTooManyLevels);  // 9 levels > 8
  EXPECT_EQ(Q::thresholds(many, 7).validate(), ConfigError::kOk);
}

TEST(Quantizer, DescribesEveryError) {
  for (int e = 0; e <= static_cast<int>(ConfigError::kBadFirstRoot); ++e) {
    const char* text = describe(static_cast<ConfigError>(e));
    ASSERT_NE(text, nullptr);
    EXPECT_STRNE(text, "unknown error") << e;
  }
}

}  // namespace
}  // namespace vertebra::core
