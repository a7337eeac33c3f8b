#include <gtest/gtest.h>

#include <array>
#include <limits>

#include "firmware/core/rng.hpp"

namespace vertebra::core {
namespace {

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42);
  Rng b(42);
  Rng c(43);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint32_t x = a.next();
    ASSERT_EQ(x, b.next());
    differ += x != c.next() ? 1 : 0;
  }
  EXPECT_GT(differ, 990);
}

TEST(Rng, BelowIsInRangeAndRoughlyUniform) {
  Rng rng(5);
  std::array<int, 7> counts{};
  for (int i = 0; i < 70000; ++i) {
    const std::uint32_t v = rng.below(7);
    ASSERT_LT(v, 7u);
    ++counts[v];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // sd ~93
  EXPECT_EQ(rng.below(0), 0u);
  EXPECT_EQ(rng.below(1), 0u);
}

TEST(Rng, ProbabilityThreshold) {
  EXPECT_EQ(Rng::probability_threshold(0.0f), 0u);
  EXPECT_EQ(Rng::probability_threshold(-1.0f), 0u);
  EXPECT_EQ(Rng::probability_threshold(std::numeric_limits<float>::quiet_NaN()), 0u);
  EXPECT_EQ(Rng::probability_threshold(1.0f), 0xFFFFFFFFu);
  EXPECT_EQ(Rng::probability_threshold(0.5f), 0x80000000u);
  Rng rng(8);
  int hits = 0;
  const std::uint32_t t = Rng::probability_threshold(0.25f);
  for (int i = 0; i < 40000; ++i) hits += rng.chance(t) ? 1 : 0;
  EXPECT_NEAR(hits, 10000, 300);
}

}  // namespace
}  // namespace vertebra::core
