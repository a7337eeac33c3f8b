// hal::CycleClock for the mps2-an386: microseconds from the 25 MHz tick counter, extended to 64 bits in software
// (a wrap is noticed on the next read, so reads must come less than 171.8 s of emulated time apart; a control
// loop reads it every cycle). Under -icount shift=0 this is emulated time: 1 us = 1,000 instructions.
#pragma once

#include <cstdint>

#include "hal/cycle_clock.hpp"

namespace vertebra::board {

class BoardClock {
 public:
  std::uint64_t now_us() const;
  // The extended tick count behind now_us() (25 per microsecond).
  static std::uint64_t now_ticks();
};

static_assert(hal::CycleClock<BoardClock>);

}  // namespace vertebra::board
