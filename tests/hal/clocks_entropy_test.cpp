#include <gtest/gtest.h>

#include <set>

#include "hal/host/clocks.hpp"
#include "hal/host/entropy_sources.hpp"

namespace vertebra::hal {
namespace {

TEST(ManualClock, MovesOnlyForwardWhenTold) {
  ManualClock clock(100);
  EXPECT_EQ(clock.now_us(), 100u);
  clock.advance_us(25);
  EXPECT_EQ(clock.now_us(), 125u);
  EXPECT_FALSE(clock.set_us(50));
  EXPECT_EQ(clock.now_us(), 125u);
  EXPECT_TRUE(clock.set_us(1'000'000));
  EXPECT_EQ(clock.now_us(), 1'000'000u);
  EXPECT_EQ(elapsed_us(125, clock.now_us()), 999'875u);
  EXPECT_EQ(elapsed_us(200, 100), 0u);
}

TEST(SteadyClock, IsMonotonic) {
  SteadyClock clock;
  std::uint64_t previous = clock.now_us();
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t now = clock.now_us();
    EXPECT_GE(now, previous);
    previous = now;
  }
}

TEST(SeededEntropy, RepeatsPerSeedAndDiffersAcrossSeeds) {
  SeededEntropy a(42);
  SeededEntropy b(42);
  SeededEntropy c(43);
  std::set<std::uint64_t> values;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t va = a.seed();
    EXPECT_EQ(va, b.seed());
    values.insert(va);
    values.insert(c.seed());
  }
  EXPECT_EQ(values.size(), 200u);
  // splitmix64 from state 0: first output 0xE220A8397B1DCDAF (Vigna's reference implementation).
  SeededEntropy zero(0);
  EXPECT_EQ(zero.seed(), 0xE220A8397B1DCDAFull);
}

TEST(SystemEntropy, GivesValues) {
  SystemEntropy entropy;
  const std::uint64_t a = entropy.seed();
  const std::uint64_t b = entropy.seed();
  EXPECT_NE(a, b);  // equal 64-bit draws would be a broken source (chance 2^-64)
}

}  // namespace
}  // namespace vertebra::hal
