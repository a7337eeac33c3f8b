#include "firmware/boards/mps2_an386/board_clock.hpp"

#include "firmware/boards/mps2_an386/tick_counter.hpp"

namespace vertebra::board {
namespace {

// One clock per image: the hardware counter is a single resource, so its 64-bit extension is too.
std::uint32_t last_reading = 0u;
std::uint32_t wraps = 0u;

}  // namespace

std::uint64_t BoardClock::now_ticks() {
  const std::uint32_t reading = TickCounter::now();
  if (reading < last_reading) {
    ++wraps;
  }
  last_reading = reading;
  return (static_cast<std::uint64_t>(wraps) << 32u) | reading;
}

std::uint64_t BoardClock::now_us() const {
  return now_ticks() / (TickCounter::kTicksPerSecond / 1'000'000u);
}

}  // namespace vertebra::board
