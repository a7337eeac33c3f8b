#include <gtest/gtest.h>

#include "hal/host/clocks.hpp"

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

}  // namespace
}  // namespace vertebra::hal
